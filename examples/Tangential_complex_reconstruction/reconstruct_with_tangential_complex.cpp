// Command-line tool: reconstructs a manifold from a point file with the
// tangential complex, prints a summary and optionally writes the complex and
// a JSON report. Exit 0 when a complex was produced (the report says whether
// it is a manifold); 2 with one line `reconstruct_with_tangential_complex:
// error: ...` on stderr for bad arguments or a bad file.
#include <CGAL/Tangential_complex_reconstruction.h>

#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>
#include <CGAL/Simplicial_complex_d/Intrinsic_dimension.h>
#include <CGAL/Simplicial_complex_d/Local_pca_smoothing.h>
#include <CGAL/Simplicial_complex_d/Manifold_report.h>
#include <CGAL/Simplicial_complex_d/Sparse_sample.h>

#include "../common/boundary_evidence.h"
#include "../common/estimated_dimension.h"
#include "../common/intrinsic_dimension_option.h"
#include "../common/cut_out_json.h"
#include "../common/manifold_report_json.h"
#include "../common/peak_memory.h"
#include "../common/progress_bar.h"
#include "../common/write_complex_file.h"
#include "../common/seconds_since.h"
#include "../common/sparsification_radius.h"
#include "../common/thread_limit.h"
#include "../common/normals_option.h"
#include "smoothing_option.h"

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;
namespace po = boost::program_options;

namespace {

const char* tool = "reconstruct_with_tangential_complex";

struct Options
{
  std::string input, output, report, dimension, strategy = "automatic", sparsify, smooth = "auto", normals = "auto";
  int threads = 0;
  unsigned seed = 0;
  double time_limit = 60;
  double star_reach = TC::Tangential_complex<>::default_reach_factor;
  std::size_t max_rounds = 1000;
  bool quiet = false, no_repair = false, closed = false;
};

using manifold_tools::sparsification_radius;

// The phases of the run, the reconstruction split into the library's own
// (neighbors, tangent spaces, stars, detection; `reconstruction_setup` is the
// rest: copies, sparsification), and `unaccounted`, the total less their sum
// (0 unless the library's phases add up to more than the reconstruction took).
// The total ends before the report file is written.
nlohmann::json timings_to_json(const manifold_tools::Phase_clock& clock, const TC::Statistics& s)
{
  nlohmann::json t = nlohmann::json::object();
  double total = 0, sum = 0;
  auto put = [&](const std::string& name, double seconds) {
    t[name] = seconds;
    sum += seconds;
  };
  for(const auto& [name, seconds] : clock.phases()) {
    total += seconds;
    if(name != "reconstruction") { put(name, seconds); continue; }
    const double library = s.neighbors_seconds + s.tangent_spaces_seconds + s.stars_seconds + s.inconsistencies_seconds;
    put("neighbors", s.neighbors_seconds);
    put("tangent_spaces", s.tangent_spaces_seconds);
    put("stars", s.stars_seconds);
    put("inconsistency_detection", s.inconsistencies_seconds);
    put("reconstruction_setup", (std::max)(0., seconds - library));  // below 0: the library's phases overlap
  }
  t["total"] = total;
  t["unaccounted"] = total - sum;
  return t;
}

using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;

// The stars from the points, with their given normals as tangent spaces as
// `normals_choice` says, and the removal (tried with the other tangent spaces
// too when the first leaves inconsistencies and both were compared).
template <class Concurrency>
std::unique_ptr<TC::Tangential_complex<Kernel, Concurrency>>
compute(const Options& o, const SC::Point_cloud_d& points, const SC::Point_cloud_d& normals, int k,
        const SC::Progress_callback& callback, std::size_t& before, manifold_tools::Normals_choice& normals_choice,
        manifold_tools::Phase_clock& clock)
{
  using Complex = TC::Tangential_complex<Kernel, Concurrency>;
  const auto np = TC::parameters::callback(callback).star_reach(o.star_reach);
  auto tc = manifold_tools::compute_stars<Complex>(points, normals, k, np, normals_choice);
  before = tc->number_of_inconsistent_simplices();
  clock.lap("reconstruction");
  auto remove = [&](Complex& c) {
    c.remove_inconsistencies(TC::parameters::inconsistency_removal_strategy(TC::strategy_from_name(o.strategy))
                               .random_seed(o.seed)
                               .maximum_running_time(o.time_limit)
                               .number_of_iterations(o.max_rounds)
                               .repair_inconsistencies(!o.no_repair)
                               .closed_manifold(o.closed));
  };
  remove(*tc);
  clock.lap("inconsistency_removal");
  manifold_tools::retry_with_the_other_tangent_spaces(tc, before, points, normals, k, np, normals_choice, remove);
  clock.lap("tangent_space_retry");
  return tc;
}

template <class Concurrency>
int run(const Options& o, const SC::Point_cloud_d& input, const SC::Point_cloud_d& normals,
        manifold_tools::Normals_choice normals_choice, int k, nlohmann::json& report, manifold_tools::Progress_bar& bar, manifold_tools::Phase_clock& clock)
{
  const int passes = manifold_tools::parse_smoothing(o.smooth);
  TC::Smoothing_choice smoothing = manifold_tools::smooth<Concurrency>(input, k, passes, o.star_reach);
  clock.lap("smoothing");
  report["smoothing"] = manifold_tools::smoothing_to_json(smoothing, passes < 0);
  report["smoothing_passes"] = smoothing.passes;
  const double radius = sparsification_radius(o.sparsify, smoothing.points);
  std::size_t before = 0;
  // Sparsified, the reconstruction takes the net (and its points' normals),
  // and its quality is measured against all the points.
  SC::Point_cloud_d net, net_normals;
  if(radius > 0) {
    const std::vector<std::uint32_t> kept = manifold_tools::sparsified(smoothing.points, radius, k);
    net = SC::subset_of(smoothing.points, kept);
    if(!normals.empty()) net_normals = SC::subset_of(normals, kept);
  }
  auto tc = compute<Concurrency>(o, radius > 0 ? net : smoothing.points, radius > 0 ? net_normals : normals, k,
                                 bar.callback(), before, normals_choice, clock);
  report["tangent_spaces"] = manifold_tools::normals_to_json(normals_choice, o.normals);
  net = SC::Point_cloud_d();  // the reconstruction has its copy
  if(radius == 0) smoothing.points = SC::Point_cloud_d();  // the reconstruction has its copy
  // Where inconsistencies are left, the part the stars agree on, said partial.
  TC::Consistent_part part = tc->consistent_part(o.closed);
  SC::Abstract_simplicial_complex complex = std::move(part.complex);
  clock.lap("complex");
  const TC::Reconstruction_quality quality = radius > 0 ? tc->quality(smoothing.points) : tc->quality();
  smoothing.points = SC::Point_cloud_d();
  clock.lap("quality");
  manifold_tools::throw_if_interrupted("reconstruction");
  // The kept points, as the removal left them.
  if(!o.output.empty()) manifold_tools::write_complex_file(o.output, tc->points(), complex);
  clock.lap("write_complex");
  // What the report needs of the reconstruction, which is then let go: the
  // checks below are the run's largest working memory.
  const TC::Statistics s = tc->statistics();
  const std::size_t points_used = tc->points().size(), left = tc->number_of_inconsistent_simplices(),
                    configurations = tc->number_of_inconsistent_configurations();
  tc.reset();
#ifdef __GLIBC__
  malloc_trim(0);  // the stars' many small blocks back to the system, not kept beside the checks' arrays
#endif
  SC::Manifold_report m = SC::manifold_report<Concurrency>(complex, k);
  // A closed surface from a sample whose points show the rims of holes (unless --closed).
  report["sample_boundary"] = nullptr;
  std::vector<std::string> hole_warnings;
  if(k == 2 && !o.closed && m.is_manifold() && !m.has_boundary()) {
    const SC::Boundary_point_chains rims = SC::boundary_point_chains(input, SC::Neighbor_search_d(input));
    report["sample_boundary"] = manifold_tools::boundary_chains_json(rims);
    if(rims.chains.size() >= manifold_tools::chains_that_say_holes)
      hole_warnings.push_back(manifold_tools::closed_over_holes_warning(
          rims, m.betti_numbers, "holes a few spacings across may have been filled (a denser sample may resolve them)"));
  }
  bar.done();
  clock.lap("homology_and_checks");
  report["strategy"] = o.strategy;
  report["star_reach"] = std::isfinite(o.star_reach) ? nlohmann::json(o.star_reach) : nlohmann::json("inf");
  report["points_used"] = points_used;
  report["sparsification_radius"] = radius;
  report["inconsistent_simplices_before"] = before;
  report["inconsistent_simplices"] = left;
  report["inconsistent_configurations"] = configurations;
  report["inconsistent_regions"] = {{"left", s.inconsistent_regions_left},
                                    {"largest_vertices", s.largest_inconsistent_region_vertices}};
  report["removal"] = {{"rounds", s.removal_rounds},
                       {"changed_points", s.removal_changed_points},
                       {"recomputed_stars", s.removal_recomputed_stars},
                       {"time_limit_reached", s.removal_time_limit_reached},
                       {"round_undone", s.removal_round_undone},
                       {"moves_stalled", s.removal_moves_stalled},
                       {"seconds", s.removal_seconds}};
  report["repair"] = {{"enabled", !o.no_repair},
                      {"inconsistent_simplices_before", s.inconsistent_simplices_before_repair},
                      {"regions", s.repair_regions},
                      {"repaired_regions", s.repaired_regions},
                      {"added_simplices", s.repair_added_simplices},
                      {"removed_simplices", s.repair_removed_simplices},
                      {"closed_manifold", o.closed},
                      {"trimmed_rim_simplices", s.trimmed_rim_simplices},
                      {"added_rim_simplices", s.added_rim_simplices},
                      {"boundary_regions_left", s.repair_boundary_regions},
                      {"refused_fillings", s.repair_refused_fillings},
                      {"untried_regions", s.repair_untried_regions},
                      {"retriangulated_regions", s.repair_retriangulated_regions},
                      {"chart_fillings", s.repair_chart_fillings},
                      {"reinserted_vertices", s.repair_reinserted_vertices},
                      {"left_out_vertices", s.repair_left_out_vertices},
                      {"seconds", s.repair_seconds}};
  report["quality"] = {{"simplices", quality.simplices},
                       {"min_thickness", quality.min_thickness},
                       {"mean_thickness", quality.mean_thickness},
                       {"max_radius_edge_ratio", quality.max_radius_edge_ratio},
                       {"mean_radius_edge_ratio", quality.mean_radius_edge_ratio},
                       {"max_distance_to_complex", quality.max_distance_to_complex}};
  report["complete"] = part.complete;
  report["cut_out"] = manifold_tools::cut_out_to_json(part);
  report["f_vector"] = m.f_vector;
  report["euler_characteristic"] = m.euler_characteristic;
  report["betti_numbers_z2"] = m.betti_numbers;
  report["is_pseudomanifold"] = m.pseudomanifold.passed;
  report["is_manifold"] = m.is_manifold();
  report["has_boundary"] = m.has_boundary();
  report["boundary"] = manifold_tools::boundary_to_json(m);
  report["manifold_checks"] = manifold_tools::report_to_json(m)["checks"];
  report["stars"] = {{"neighbor_search_dimension", s.neighbor_search_dimension},
                     {"mean_neighbors", s.mean_star_neighbors},
                     {"max_neighbors", s.max_star_neighbors},
                     {"neighborhood_enlargements", s.neighborhood_enlargements},
                     {"incomplete_stars", s.incomplete_stars},
                     {"truncated_stars", s.truncated_stars},
                     {"empty_stars", s.empty_stars}};
  report["normal_spread"] = s.normal_spread;
  report["long_simplices"] = s.long_simplices;
  std::vector<std::string> warnings = s.warnings;
  manifold_tools::add_smoothing_warnings(smoothing, warnings);
  manifold_tools::add_dimension_warning(report, warnings);
  if(part.long_simplices_cut > 0) warnings.push_back(manifold_tools::long_cut_warning(part));
  warnings.insert(warnings.end(), hole_warnings.begin(), hole_warnings.end());
  if(!part.complete) warnings.insert(warnings.begin(), manifold_tools::partial_warning(part));
  else if(left > 0)  // complete all the same: each one left spans a hole or gap (cut_as_span)
    warnings.push_back(manifold_tools::spans_only_warning(left));
  report["warnings"] = warnings;
  report["peak_memory_bytes"] = manifold_tools::peak_memory_bytes();
  clock.lap("report");
  report["timings_seconds"] = timings_to_json(clock, s);
  if(!o.report.empty()) manifold_tools::write_json_report(o.report, report);
  if(!o.quiet) {
    const auto& d = report["intrinsic_dimension"];
    std::cout << o.input << ": " << input.size() << " points in R^" << input.dimension();
    if(points_used != input.size()) std::cout << ", " << points_used << " kept by sparsification";
    std::cout << "\n"
              << "intrinsic dimension: " << k
              << (d["source"] == "estimated"
                    ? " (estimated: " + std::to_string(int(100 * d["agreement"].get<double>() + 0.5)) +
                        "% of the points examined agree)"
                    : " (given)")
              << "\n"
              << "smoothing: " << smoothing.passes << (smoothing.passes == 1 ? " pass (" : " passes (") << (passes < 0 ? "auto" : "given")
              << (smoothing.normal_spreads.empty() ? std::string()
                                                   : ", normal spread " + std::to_string(smoothing.normal_spreads.front()))
              << ")\n"
              << "tangent spaces: " << (normals_choice.use ? "the file's normals" : "local PCA") << " ("
              << normals_choice.why << ")\n"
              << "inconsistent simplices: " << before << " before removal, " << left
              << " after (" << o.strategy << ", " << s.removal_rounds << " rounds"
              << (s.removal_time_limit_reached ? ", time limit reached" : "")
              << (s.removal_round_undone ? ", the round it cut short undone" : "")
              << (s.removal_moves_stalled ? ", stopped as moves no longer helped" : "") << ")\n";
    if(s.repair_regions > 0)
      std::cout << "repair: " << s.repaired_regions << " of " << s.repair_regions << " inconsistent regions filled ("
                << s.inconsistent_simplices_before_repair << " inconsistent simplices before, "
                << s.repair_removed_simplices << " simplices removed, " << s.repair_added_simplices << " added)\n";
    if(s.trimmed_rim_simplices + s.added_rim_simplices > 0)
      std::cout << "boundary stars: " << s.truncated_stars << " partial, " << s.trimmed_rim_simplices
                << " inconsistent rim simplices taken out, " << s.added_rim_simplices << " put in\n";
    manifold_tools::print_report(std::cout, m);
    std::cout << "manifold: " << (m.is_manifold() ? (m.has_boundary() ? "yes, with boundary" : "yes, closed") : "no")
              << "\n"
              << "complete: " << (part.complete ? "yes" : "no, " + std::to_string(part.regions.size()) +
                                                      " regions cut out where the stars disagree") << "\n";
    for(const std::string& w : warnings) std::cout << "warning: " << w << "\n";
    std::cout
              << "time: " << report["timings_seconds"]["total"].get<double>() << " s (stars "
              << s.stars_seconds << " s), peak memory " << report["peak_memory_bytes"].get<std::size_t>() / (1 << 20)
              << " MB\n";
    if(!o.output.empty()) std::cout << "complex written to " << o.output << "\n";
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  Options o;
  po::options_description options(
    "Usage: reconstruct_with_tangential_complex --input FILE [--intrinsic-dimension K|auto] [options]");
  options.add_options()("help,h", "show this help")
    ("input,i", po::value(&o.input), "points: .off, nOFF, .ply, .xyz or .pwn (CGAL's: x y z [nx ny nz]), or text/CSV "
                                     "with one point of any dimension a row")
    ("intrinsic-dimension,k", po::value(&o.dimension), "dimension k of the manifold, or 'auto' (the default) to estimate it")
    ("output,o", po::value(&o.output), "write the complex: .off or .ply (k <= 2), .txt or .sc (any k)")
    ("report,r", po::value(&o.report), "write a JSON report")
    ("threads,t", po::value(&o.threads), "worker threads (default: all cores)")
    ("strategy", po::value(&o.strategy),
     "inconsistency removal: automatic (default), skyline-weights, perturb-weights, perturb-positions")
    ("sparsify", po::value(&o.sparsify), "first thin the points to an epsilon-net of this radius, or 'auto'")
    ("time-limit", po::value(&o.time_limit), "seconds for the inconsistency removal (default 60, 0: none)")
    ("smooth", po::value(&o.smooth),
     "first denoise by passes of projection onto local PCA planes: 'auto' (default: when the sample looks noisy, "
     "passes that remove most of the inconsistencies, at most 3), or a number of passes (0: none)")
    ("max-rounds", po::value(&o.max_rounds), "rounds of the inconsistency removal at most (default 1000)")
    ("no-repair", po::bool_switch(&o.no_repair), "leave the regions that weights and moves cannot make consistent as they are")
    ("closed", po::bool_switch(&o.closed), "the manifold has no boundary: close holes (the repair may close the sample's boundary and retriangulate regions)")
    ("star-reach", po::value(&o.star_reach),
     "reach of a star in local spacings (distance to the max(2k, 6)-th neighbor; default 5): farther cells are left out, "
     "so that stars at the sample's boundary stay local; 'inf' keeps whole stars")
    ("normals", po::value(&o.normals),
     "tangent spaces from the file's normals (.xyz, .pwn or PLY, for k = D - 1): 'auto' (default: when every point has "
     "one, the stars are computed from them and by local PCA, those that disagree less are kept, and when their removal "
     "leaves inconsistencies the other ones are removed too and the better kept), 'use' (an error when they cannot be "
     "used) or 'ignore' (local PCA)")
    ("seed,s", po::value(&o.seed), "seed of the random weights and moves (default 0)")
    ("quiet,q", po::bool_switch(&o.quiet), "print nothing but errors");
  int k = 0;
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    po::notify(vm);
    if(vm.count("help")) { std::cout << options; return 0; }
    if(o.input.empty()) throw po::error("the option '--input' is required");
    k = manifold_tools::parse_intrinsic_dimension(o.dimension);
    if(vm.count("threads") && o.threads < 1) throw po::error("--threads must be at least 1");
    if(!(o.time_limit >= 0) || !std::isfinite(o.time_limit)) throw po::error("--time-limit must be a number of seconds, at least 0");
    TC::strategy_from_name(o.strategy);
    manifold_tools::parse_smoothing(o.smooth);
    manifold_tools::check_normals_mode(o.normals);
    if(!(o.star_reach > 0)) throw po::error("--star-reach must be positive");
    if(!o.output.empty()) manifold_tools::check_output_extension(o.output, k > 0 ? k : -1);
  } catch(const std::exception& e) {
    std::cerr << tool << ": error: " << e.what() << " (see --help)\n";
    return 2;
  }

  manifold_tools::catch_interrupts();
  try {
    manifold_tools::Phase_clock clock;
    SC::IO::Point_file_content content = SC::IO::read_point_file(o.input);
    clock.lap("read");
    for(const std::string& w : content.warnings) std::cerr << tool << ": warning: " << o.input << ": " << w << '\n';
    const SC::Point_cloud_d& points = content.points;

    nlohmann::json report;
    report["input"] = {{"file", o.input}, {"format", content.format}, {"points", points.size()},
                       {"ambient_dimension", points.dimension()}, {"normals", !content.normals.empty()}};
    report["seed"] = o.seed;
    if(k == 0) {
      k = manifold_tools::estimate_dimension_into(points, report, int(points.dimension()) - 1);  // k < D
      if(!o.output.empty()) manifold_tools::check_output_extension(o.output, k);
    } else {
      report["intrinsic_dimension"] = {{"value", k}, {"source", "given"}};
    }
    clock.lap("dimension_estimate");
    const manifold_tools::Normals_choice normals = manifold_tools::choose_normals(o.normals, content.normals, k, points.dimension());
    const SC::Point_cloud_d none;
    const SC::Point_cloud_d& given = normals.use ? content.normals : none;

    manifold_tools::Progress_bar bar(!o.quiet);
    const manifold_tools::Thread_limit limit(o.threads);
    report["threads"] = limit.threads();
#ifdef CGAL_LINKED_WITH_TBB
    if(limit.threads() > 1) return run<CGAL::Parallel_tag>(o, points, given, normals, k, report, bar, clock);
#endif
    return run<CGAL::Sequential_tag>(o, points, given, normals, k, report, bar, clock);
  } catch(const SC::Cancelled& e) {
    std::cerr << tool << ": interrupted (" << e.what() << "): nothing written\n";
    return manifold_tools::interrupted_exit_code;
  } catch(const std::exception& e) {
    std::cerr << tool << ": error: " << e.what() << '\n';
    return 2;
  }
}
