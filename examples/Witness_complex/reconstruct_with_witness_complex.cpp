// Command-line tool: multi-scale reconstruction with witness complexes.
// Landmarks by furthest-point sampling, Betti numbers at each recorded step,
// the longest plateau; writes a JSON report, the Betti diagram (CSV, SVG)
// and the plateau's complex. Exit 0 when it ran; 2 with one line
// `reconstruct_with_witness_complex: error: ...` on stderr otherwise.
#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>
#include <CGAL/Simplicial_complex_d/Intrinsic_dimension.h>
#include <CGAL/Simplicial_complex_d/Skeleton.h>

#include "../common/estimated_dimension.h"
#include "../common/intrinsic_dimension_option.h"
#include "../common/manifold_report_json.h"
#include "../common/peak_memory.h"
#include "../common/progress_bar.h"
#include "../common/write_complex_file.h"
#include "betti_diagram.h"
#include "../common/plateau_surface.h"
#include "../common/seconds_since.h"
#include "../common/thread_limit.h"
#include "../common/whole_number.h"

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <iostream>

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;
namespace po = boost::program_options;

namespace {

const char* tool = "reconstruct_with_witness_complex";

using manifold_tools::since;

} // namespace

int main(int argc, char** argv)
{
  std::string input, dimension, complex_kind = "weak", report_path, plot, csv, output, plateau_choice = "finest",
              added_witnesses = "auto";
  std::size_t max_landmarks = 1000;
  double relaxation = -1, growth = 0, time_limit = 0;
  int threads = 0;
  unsigned seed = 0;
  bool weighted = false, closed = false, quiet = false, landmarks_given = false;
  po::options_description options("Usage: reconstruct_with_witness_complex --input FILE [--intrinsic-dimension K|auto] [options]");
  options.add_options()("help,h", "show this help")
    ("input,i", po::value(&input), "points: .off, nOFF, .ply, .xyz or .pwn (CGAL's: x y z [nx ny nz]; normals are not "
                                   "needed, the witness complex compares distances), or text/CSV with one point of any "
                                   "dimension a row")
    ("intrinsic-dimension,k", po::value(&dimension), "dimension k of the manifold, or 'auto' (the default) to estimate it")
    ("max-landmarks,m", po::value(&max_landmarks), "landmarks inserted at most (default 1000)")
    ("complex", po::value(&complex_kind), "weak (default), strong or lazy (nu = 2)")
    ("relaxation", po::value(&relaxation), "relaxation as a fraction of the scale (default 0.1 for weak and strong with k >= 2, else 0)")
    ("growth", po::value(&growth), "record the Betti numbers each time the landmarks grow by this fraction (default 0: every insertion)")
    ("closed", po::bool_switch(&closed), "a hint, not needed for a right answer: the manifold has no boundary, so the plateau is chosen among the runs whose Betti numbers satisfy Z/2 Poincare duality (b_i = b_(k-i), b_0 >= 1)")
    ("plateau", po::value(&plateau_choice), "finest (default: the finest run at least 40% as long as the longest, the manifold's own homology; coarser runs are its offsets') or longest")
    ("added-witnesses", po::value(&added_witnesses), "witnesses added per point on its local tangent plane, landmarks staying sample points: 'auto' (default: enough for 100 witnesses per landmark, at most 9) or a number (0: the sample alone)")
    ("time-limit", po::value(&time_limit), "stop inserting landmarks (and weighting them) after this many seconds, checked at each percent of the work; the steps so far give the plateau (default 0: none)")
    ("weighted", po::bool_switch(&weighted), "reconstruct with sliver-removing weights at the plateau's landmarks: for k = 2 the surface from the weighted witness filtration, otherwise the weighted witness complex (--complex weak only)")
    ("report,r", po::value(&report_path), "write a JSON report")
    ("betti-plot", po::value(&plot), "write the Betti diagram as SVG")
    ("betti-csv", po::value(&csv), "write the Betti diagram as CSV")
    ("output,o", po::value(&output), "write the plateau's complex: .off or .ply (k <= 2), .txt or .sc")
    ("threads,t", po::value(&threads), "worker threads (default: all cores); the result does not depend on them")
    ("seed,s", po::value(&seed), "recorded in the report (no step is random: sampling starts at point 0)")
    ("quiet,q", po::bool_switch(&quiet), "print nothing but errors");
  int k = 0;
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    po::notify(vm);
    if(vm.count("help")) { std::cout << options; return 0; }
    landmarks_given = vm.count("max-landmarks") > 0;
    if(input.empty()) throw po::error("the option '--input' is required");
    k = manifold_tools::parse_intrinsic_dimension(dimension);
    if(complex_kind != "weak" && complex_kind != "strong" && complex_kind != "lazy")
      throw po::error("unknown --complex '" + complex_kind + "' (expected weak, strong or lazy)");
    if(complex_kind == "strong" && vm.count("relaxation") && !(relaxation > 0))
      throw po::error("--complex strong needs --relaxation above 0 (without one it has only vertices)");
    if(weighted && complex_kind != "weak")
      throw po::error("--weighted goes with --complex weak (the weighted witness complex is a relaxed weak one)");
    if(plateau_choice != "finest" && plateau_choice != "longest")
      throw po::error("unknown --plateau '" + plateau_choice + "' (expected finest or longest)");
    if(max_landmarks < 2) throw po::error("--max-landmarks must be at least 2");
    if(vm.count("relaxation") && !(relaxation >= 0)) throw po::error("--relaxation must be at least 0");
    if(!(growth >= 0)) throw po::error("--growth must be at least 0");
    if(vm.count("threads") && threads < 1) throw po::error("--threads must be at least 1");
    if(!(time_limit >= 0) || !std::isfinite(time_limit)) throw po::error("--time-limit must be a number of seconds, at least 0");
    if(added_witnesses != "auto" && !(manifold_tools::whole_number(added_witnesses).value_or(-1) >= 0))
      throw po::error("--added-witnesses must be 'auto' or a whole number at least 0, got '" + added_witnesses + "'");
  } catch(const std::exception& e) {
    std::cerr << tool << ": error: " << e.what() << " (see --help)\n";
    return 2;
  }
  manifold_tools::catch_interrupts();
  try {
    const auto start = std::chrono::steady_clock::now();
    SC::IO::Point_file_content content = SC::IO::read_point_file(input);
    const double read_seconds = since(start);
    for(const std::string& w : content.warnings) std::cerr << tool << ": warning: " << input << ": " << w << '\n';
    const SC::Point_cloud_d& points = content.points;
    if(points.size() < 2) throw std::invalid_argument("a reconstruction needs at least 2 points, got " + std::to_string(points.size()));
    nlohmann::json report;
    report["input"] = {{"file", input}, {"format", content.format}, {"points", points.size()}, {"ambient_dimension", points.dimension()},
                       {"normals", !content.normals.empty()}};
    if(k == 0) {
      k = manifold_tools::estimate_dimension_into(points, report, int(points.dimension()) - 1);  // k < D
    } else {
      report["intrinsic_dimension"] = {{"value", k}, {"source", "given"}};
    }
    if(std::size_t(k) >= points.dimension())
      throw std::invalid_argument("the intrinsic dimension k = " + std::to_string(k) +
                                  " must be smaller than the ambient dimension D = " + std::to_string(points.dimension()));
    if(!output.empty()) manifold_tools::check_output_extension(output, k);
    if(max_landmarks > points.size()) {
      if(landmarks_given)
        std::cerr << tool << ": warning: --max-landmarks " << max_landmarks << " is more than the " << points.size()
                << " points: at most " << points.size() << " landmarks\n";
      max_landmarks = points.size();
    }
    auto t = std::chrono::steady_clock::now();
    const manifold_tools::Thread_limit limit(threads);
    report["threads"] = limit.threads();
    // More witnesses than the sample's points, near the manifold: finer landmark sets are witnessed.
    const std::size_t per_point = added_witnesses == "auto"
                                    ? WC::default_tangent_plane_witnesses_per_point(points.size(), max_landmarks)
                                    : std::size_t(*manifold_tools::whole_number(added_witnesses));
    const SC::Point_cloud_d witnesses = [&] {
#ifdef CGAL_LINKED_WITH_TBB
      if(limit.threads() > 1) return WC::tangent_plane_witnesses<CGAL::Parallel_tag>(points, k, per_point);
#endif
      return WC::tangent_plane_witnesses(points, k, per_point);
    }();
    report["witnesses"] = {{"sample", points.size()}, {"added_per_point", per_point}, {"total", witnesses.size()},
                           {"added", added_witnesses == "auto" ? "auto" : "given"}};
    const WC::Euclidean_metric metric(witnesses), sample_metric(points);
    const WC::Multiscale_complex kind = complex_kind == "strong" ? WC::Multiscale_complex::strong
                                        : complex_kind == "lazy" ? WC::Multiscale_complex::lazy
                                                                 : WC::Multiscale_complex::weak;
    if(relaxation < 0) relaxation = WC::default_relaxation(kind, k + 1);
    const int lazy_nu = 2;
    const double coarse_cone_fraction = 0.5;  // the package's default, said in the report
    manifold_tools::Progress_bar bar(!quiet);
    // The bar, and the time limit: a phase stopped by it keeps what it did.
    bool time_limit_reached = false;
    const SC::Progress_callback limited = [&, draw = bar.callback()](const SC::Progress& p) {
      if(!draw(p)) return false;  // interrupted
      if(time_limit > 0 && since(start) > time_limit) time_limit_reached = true;
      return !time_limit_reached;
    };
    const auto settings = WC::parameters::witness_complex_kind(kind)
                            .growth(growth)
                            .relaxation(relaxation)
                            .closed_manifold(closed)
                            .lazy_nu(lazy_nu)
                            .coarse_cone_fraction(coarse_cone_fraction)
                            .finest_plateau_fraction(plateau_choice == "finest" ? WC::Plateau_rule().finest_fraction : 1.)
                            .landmark_candidates(points.size())
                            .callback(limited);
    WC::Multiscale_result r = [&] {
#ifdef CGAL_LINKED_WITH_TBB
      if(limit.threads() > 1)
        return WC::multiscale_witness_reconstruction<CGAL::Parallel_tag>(metric, max_landmarks, k + 1, settings);
#endif
      return WC::multiscale_witness_reconstruction(metric, max_landmarks, k + 1, settings);
    }();
    if(closed && !r.plateau.closed_manifold_betti && !r.steps.empty())
      std::cerr << tool << ": warning: --closed: no step has Betti numbers satisfying Z/2 Poincare duality; "
                << "the plateau is chosen among the runs of any Betti numbers\n";
    // The weighted complex at the plateau's end, relaxed on power distances
    // as much as the plateau's complex is on distances.
    WC::Weighted_witness_result w;
    manifold_tools::Plateau_weighting weighting;
    std::size_t weighted_landmarks = 0;
    const auto weights_at = [&](const std::vector<std::size_t>& landmarks, double radius) -> const std::vector<double>& {
      if(weighted_landmarks != landmarks.size()) {  // landmarks are a prefix: their number tells them
        weighting = manifold_tools::plateau_weighting(relaxation, radius, limited);
        // The sample's points witness the weights: the added ones make the search ten times longer (and
        // on the 3-sphere of GUDHI's S3_in_R4_2k_uniform.off, at 93 landmarks, no better).
        w = WC::weighted_witness_complex(sample_metric, landmarks, k, weighting.parameters());
        weighted_landmarks = landmarks.size();
      }
      return w.weights;
    };
    // For a surface, the one extracted from the witness filtration at the
    // plateau's landmarks, or else from the weighted one: handed out when it
    // is a manifold with the plateau's Betti numbers (or, confirmed by two
    // surfaces, the runner-up's).
    std::optional<manifold_tools::Plateau_surface> surface;
    std::string runner_up_warning;
    const auto surface_start = std::chrono::steady_clock::now();
    if(k == 2 && manifold_tools::surface_possible(r.plateau)) {
      manifold_tools::Surface_choice c = manifold_tools::choose_surface(metric, r, weighted, weights_at);
      if(c.runner_up_taken) {
        runner_up_warning = manifold_tools::runner_up_taken_warning(r.plateau, r.runner_up);
        std::swap(r.plateau, r.runner_up);
        r.complex = SC::Abstract_simplicial_complex();  // the longest plateau's; the surface is handed out
      }
      surface = std::move(c.surface);
    }
    const std::vector<std::size_t> at_plateau(r.landmarks.begin(), r.landmarks.begin() + std::ptrdiff_t(r.plateau.landmarks_to));
    if(weighted) weights_at(at_plateau, r.plateau.radius_to);
    const double surface_seconds = since(surface_start);
    const bool use_surface = surface && surface->found;
    const bool weighted_complex_out = weighted && !surface;  // k != 2
    const double reconstruction_seconds = since(t);
    bar.done();
    // OFF and PLY hold at most triangles: they get the k-skeleton, the dD text format all of it.
    const std::string e = output.empty() ? "" : manifold_tools::extension_of(output);
    const SC::Abstract_simplicial_complex& complex = use_surface ? surface->tried.back().surface.complex
                                                     : weighted_complex_out ? w.complex : r.complex;
    // Whether the complex handed out is a k-manifold (and why not), and its
    // Betti numbers 0 to k: the (k+1)-simplices are there to bound k-cycles,
    // and nothing bounds their own cycles, so b_{k+1} would mean nothing.
    const SC::Manifold_report checks = use_surface ? surface->tried.back().checks : SC::manifold_report(complex, k);
    std::vector<std::size_t> betti = checks.betti_numbers;
    if(betti.size() > std::size_t(k) + 1) betti.resize(std::size_t(k) + 1);
    report["complex"] = {{"kind", complex_kind}, {"relaxed", relaxation > 0}, {"relaxation", relaxation}, {"max_dimension", k + 1}, {"closed", closed}};
    if(complex_kind == "lazy") report["complex"]["nu"] = lazy_nu;
    report["complex"]["weighted"] = weighted;
    const double witnesses_per_landmark = weighted_landmarks > 0 ? double(points.size()) / double(weighted_landmarks) : 0.;
    if(weighted_landmarks > 0)
      report["weighted"] = {{"landmarks", weighted_landmarks}, {"relaxation_squared", weighting.relaxation},
                            {"max_relative_weight", weighting.max_relative_weight}, {"sliver_bound", weighting.sliver_bound},
                            {"passes", weighting.passes}, {"slivers_without_weights", w.slivers_without_weights},
                            {"slivers", w.slivers}, {"landmarks_left_with_slivers", w.landmarks_left_with_slivers},
                            {"largest_weight", w.weights.empty() ? 0. : *std::max_element(w.weights.begin(), w.weights.end())},
                            {"witnesses_per_landmark", witnesses_per_landmark}};
    report["seed"] = seed;
    report["landmarks"] = r.landmarks.size();
    nlohmann::json scales = nlohmann::json::array();
    const WC::Plateau_rule rule = WC::plateau_rule(settings);
    for(const auto& s : r.steps)
      scales.push_back({{"landmarks", s.landmarks}, {"radius", s.radius}, {"simplices", s.simplices}, {"betti_numbers_z2", s.betti_numbers},
                        {"cone_fraction", s.cone_fraction}, {"coarse", WC::coarse_step(s, rule)}});
    report["scales"] = scales;
    const auto plateau_json = [](const WC::Betti_plateau& p) {
      return nlohmann::json{{"betti_numbers_z2", p.betti_numbers}, {"landmarks_from", p.landmarks_from},
                            {"landmarks_to", p.landmarks_to}, {"radius_from", p.radius_from}, {"radius_to", p.radius_to},
                            {"length", p.length}, {"length_log_scale", p.length}, {"closed_manifold_betti", p.closed_manifold_betti}};
    };
    report["plateau"] = plateau_json(r.plateau);
    report["plateau"]["coarse_cone_fraction"] = coarse_cone_fraction;
    report["plateau"]["rule"] = plateau_choice;
    report["plateau"]["taken_by_surfaces"] = !runner_up_warning.empty();
    report["runner_up"] = r.runner_up.found ? plateau_json(r.runner_up) : nlohmann::json(nullptr);
    const std::size_t filling = complex.number_of_simplices(k + 1);
    std::vector<std::string> warnings = r.warnings;
    manifold_tools::add_dimension_warning(report, warnings);
    if(!runner_up_warning.empty()) warnings.push_back(runner_up_warning);
    if(surface) {
      report["surface"] = manifold_tools::plateau_surface_json(*surface);
      if(!use_surface) warnings.push_back(manifold_tools::plateau_surface_warning(*surface, r.plateau.betti_numbers));
    } else {
      report["surface"] = nullptr;
    }
    const bool weighted_surface_out = use_surface && surface->tried.back().weighted;
    report["reconstruction"] = {{"complex", weighted_surface_out ? "surface from the weighted witness filtration at the plateau's landmarks"
                                            : use_surface          ? "surface from the witness filtration at the plateau's landmarks"
                                            : weighted_complex_out ? "weighted witness complex at the plateau's landmarks"
                                                                   : "the plateau's witness complex"},
                                {"f_vector", complex.f_vector()}, {"betti_numbers_z2", betti}, {"is_manifold", checks.is_manifold()},
                                {"manifold_report", manifold_tools::report_to_json(checks)}};
    if(!checks.is_manifold())
      report["reconstruction"]["not_a_manifold_because"] =
          filling > 0 ? "it holds " + std::to_string(filling) + " simplices of dimension " + std::to_string(k + 1) + ", there to fill " +
                            std::to_string(k) + "-cycles" + (weighted_complex_out ? "" : ": its homology is the reconstruction's")
          : !checks.pure.passed          ? checks.pure.reason
          : !checks.pseudomanifold.passed ? checks.pseudomanifold.reason
                                          : checks.combinatorial_manifold.reason;
    if(weighted_complex_out && w.slivers > 0)
      warnings.push_back("the weighted witness complex keeps " + std::to_string(w.slivers) + " of the " +
                         std::to_string(w.slivers_without_weights) + " slivers there are without weights: the guarantee of " +
                         "Boissonnat, Guibas and Oudot needs witnesses much denser than the " +
                         std::to_string(std::size_t(witnesses_per_landmark)) + " per landmark here");
    if(weighted_complex_out && betti != r.plateau.betti_numbers)
      warnings.push_back("the weighted witness complex has the Betti numbers " + WC::internal::betti_text(betti) +
                         ", not the plateau's " + WC::internal::betti_text(r.plateau.betti_numbers) +
                         ": it does not reconstruct this sample (the plateau's complex does, without --weighted)");
    // A closed surface from a sample whose points show the rims of holes.
    const auto evidence_start = std::chrono::steady_clock::now();
    report["sample_boundary"] = nullptr;
    if(k == 2 && WC::closed_manifold_betti_numbers(betti)) {
      const SC::Boundary_point_chains chains = SC::boundary_point_chains(points, SC::Neighbor_search_d(points));
      report["sample_boundary"] = manifold_tools::boundary_chains_json(chains);
      if(chains.chains.size() >= manifold_tools::chains_that_say_holes)
        warnings.push_back(manifold_tools::closed_over_holes_warning(chains, betti, manifold_tools::witness_closed_holes));
    }
    const double evidence_seconds = since(evidence_start);
    report["warnings"] = warnings;
    report["time_limit"] = {{"seconds", time_limit}, {"reached", time_limit_reached}};
    report["timings_seconds"] = {{"read", read_seconds},
                                 {"landmark_selection", r.timings.landmark_selection},
                                 {"nearest_landmark_lists", r.timings.nearest_landmark_lists},
                                 {"complex_updates", r.timings.complex_updates},
                                 {"betti_numbers", r.timings.betti_numbers},
                                 {"plateau", r.timings.plateau},
                                 {"surface_and_weights", surface_seconds},
                                 {"boundary_evidence", evidence_seconds},
                                 {"reconstruction", reconstruction_seconds},
                                 {"total", since(start)}};
    report["peak_memory_bytes"] = manifold_tools::peak_memory_bytes();
    manifold_tools::throw_if_interrupted("reconstruction");  // a stopped computation returned what it did
    if(!csv.empty()) manifold_tools::write_betti_csv(csv, r);
    if(!plot.empty()) manifold_tools::write_betti_svg(plot, r, rule);
    if(!output.empty())
      manifold_tools::write_complex_file(output, points, e == ".off" || e == ".ply" ? SC::skeleton(complex, k) : complex);
    if(!report_path.empty()) manifold_tools::write_json_report(report_path, report);
    if(!quiet) {
      std::cout << input << ": " << points.size() << " points in R^" << points.dimension() << ", k = " << k << " (" << report["intrinsic_dimension"]["source"].get<std::string>() << ")\n"
                << "landmarks: " << report["landmarks"].get<std::size_t>() << ", " << r.steps.size() << " steps recorded"
                << (time_limit_reached ? " (time limit reached)" : "") << "\n"
                << "plateau: Betti numbers (Z/2)";
      for(std::size_t b : r.plateau.betti_numbers) std::cout << ' ' << b;
      std::cout << ", landmarks " << r.plateau.landmarks_from << " to " << r.plateau.landmarks_to << ", length "
                << r.plateau.length << "\n";
      if(r.runner_up.found) {
        std::cout << "runner-up: Betti numbers (Z/2)";
        for(std::size_t b : r.runner_up.betti_numbers) std::cout << ' ' << b;
        std::cout << ", landmarks " << r.runner_up.landmarks_from << " to " << r.runner_up.landmarks_to << ", length "
                  << r.runner_up.length << "\n";
      }
      if(weighted_landmarks > 0)
        std::cout << "weights: slivers " << w.slivers_without_weights << " without, " << w.slivers << " with\n";
      std::cout << (weighted_surface_out ? "weighted surface at the plateau's landmarks"
                    : use_surface        ? "surface at the plateau's landmarks"
                    : weighted_complex_out ? "weighted complex of the plateau"
                                           : "complex of the plateau")
                << ": " << complex.number_of_simplices()
                << " simplices, Betti numbers (Z/2)";
      for(std::size_t b : betti) std::cout << ' ' << b;
      std::cout << (checks.is_manifold() ? ", a combinatorial " + std::to_string(k) + "-manifold"
                                         : ", not a " + std::to_string(k) + "-manifold: " +
                                               report["reconstruction"]["not_a_manifold_because"].get<std::string>())
                << "\n";
      if(use_surface && surface->tried.size() > 1)
        std::cout << "(the surface without weights: Betti numbers (Z/2) " << manifold_tools::surface_betti_text(surface->tried[0]) << ")\n";
      std::cout << "time: " << since(start) << " s" << std::endl;
    }
    for(const std::string& warning : warnings) std::cerr << tool << ": warning: " << warning << '\n';
    return 0;
  } catch(const SC::Cancelled& e) {
    std::cerr << tool << ": interrupted (" << e.what() << "): nothing written\n";
    return manifold_tools::interrupted_exit_code;
  } catch(const std::exception& e) {
    std::cerr << tool << ": error: " << e.what() << '\n';
    return 2;
  }
}
