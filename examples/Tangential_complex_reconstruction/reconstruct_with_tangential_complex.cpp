// Command-line tool: reconstructs a manifold from a point file with the
// tangential complex, prints a summary and optionally writes the complex and
// a JSON report. Exit 0 when a complex was produced (the report says whether
// it is a manifold); 2 with one line `reconstruct_with_tangential_complex:
// error: ...` on stderr for bad arguments or a bad file.
#include <CGAL/Tangential_complex_reconstruction.h>

#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>
#include <CGAL/Simplicial_complex_d/Intrinsic_dimension.h>
#include <CGAL/Simplicial_complex_d/Manifold_report.h>

#include "../common/manifold_report_json.h"
#include "../common/peak_memory.h"
#include "../common/progress_bar.h"
#include "../common/write_complex_file.h"

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;
namespace po = boost::program_options;

namespace {

const char* tool = "reconstruct_with_tangential_complex";

struct Options
{
  std::string input, output, report, dimension;
  int threads = 0;
  unsigned long long seed = 0;
  bool quiet = false;
};

double since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

template <class Concurrency>
std::unique_ptr<TC::Tangential_complex<CGAL::Epick_d<CGAL::Dynamic_dimension_tag>, Concurrency>>
compute(const SC::Point_cloud_d& points, int k, const SC::Progress_callback& callback)
{
  auto tc = std::make_unique<TC::Tangential_complex<CGAL::Epick_d<CGAL::Dynamic_dimension_tag>, Concurrency>>(
    points, k, TC::parameters::callback(callback));
  tc->compute_tangential_complex();
  return tc;
}

template <class Complex>
int run(const Options& o, const SC::Point_cloud_d& points, int k, nlohmann::json& report, manifold_tools::Progress_bar& bar,
        std::unique_ptr<Complex> tc, double read_seconds, std::chrono::steady_clock::time_point start)
{
  auto t = std::chrono::steady_clock::now();
  SC::Abstract_simplicial_complex complex = tc->complex();
  SC::Manifold_report m = SC::manifold_report(complex, k);
  double homology_seconds = since(t);
  bar.done();
  if(!o.output.empty()) manifold_tools::write_complex_file(o.output, points, complex);
  const TC::Statistics& s = tc->statistics();
  report["inconsistent_simplices_before"] = tc->number_of_inconsistent_simplices();
  report["inconsistent_simplices"] = tc->number_of_inconsistent_simplices();
  report["f_vector"] = m.f_vector;
  report["euler_characteristic"] = m.euler_characteristic;
  report["betti_numbers_z2"] = m.betti_numbers;
  report["is_pseudomanifold"] = m.pseudomanifold.passed;
  report["is_manifold"] = m.is_manifold();
  report["manifold_checks"] = manifold_tools::report_to_json(m)["checks"];
  report["stars"] = {{"neighbor_search_dimension", s.neighbor_search_dimension},
                     {"mean_neighbors", s.mean_star_neighbors},
                     {"max_neighbors", s.max_star_neighbors},
                     {"neighborhood_enlargements", s.neighborhood_enlargements},
                     {"incomplete_stars", s.incomplete_stars},
                     {"empty_stars", s.empty_stars}};
  report["timings_seconds"] = {{"total", since(start)},
                               {"read", read_seconds},
                               {"neighbors", s.neighbors_seconds},
                               {"tangent_spaces", s.tangent_spaces_seconds},
                               {"stars", s.stars_seconds},
                               {"inconsistency_detection", s.inconsistencies_seconds},
                               {"inconsistency_removal", 0.},
                               {"homology_and_checks", homology_seconds}};
  report["peak_memory_bytes"] = manifold_tools::peak_memory_bytes();
  if(!o.report.empty()) manifold_tools::write_json_report(o.report, report);
  if(!o.quiet) {
    const auto& d = report["intrinsic_dimension"];
    std::cout << o.input << ": " << points.size() << " points in R^" << points.dimension() << "\n"
              << "intrinsic dimension: " << k
              << (d["source"] == "estimated"
                    ? " (estimated: " + std::to_string(int(100 * d["agreement"].get<double>() + 0.5)) +
                        "% of the points examined agree)"
                    : " (given)")
              << "\n"
              << "inconsistent simplices: " << tc->number_of_inconsistent_simplices() << "\n";
    manifold_tools::print_report(std::cout, m);
    std::cout << "manifold: " << (m.is_manifold() ? "yes" : "no") << "\n"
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
    "Usage: reconstruct_with_tangential_complex --input FILE --intrinsic-dimension K|auto [options]");
  options.add_options()("help,h", "show this help")
    ("input,i", po::value(&o.input), "points: .off, nOFF, .ply, or text/CSV with one point a row")
    ("intrinsic-dimension,k", po::value(&o.dimension), "dimension k of the manifold, or 'auto' to estimate it")
    ("output,o", po::value(&o.output), "write the complex: .off or .ply (k <= 2), .txt or .sc (any k)")
    ("report,r", po::value(&o.report), "write a JSON report")
    ("threads,t", po::value(&o.threads), "worker threads (default: all cores)")
    ("seed,s", po::value(&o.seed), "seed, recorded in the report (no step is random yet)")
    ("quiet,q", po::bool_switch(&o.quiet), "print nothing but errors");
  int k = 0;
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    po::notify(vm);
    if(vm.count("help")) { std::cout << options; return 0; }
    if(o.input.empty()) throw po::error("the option '--input' is required");
    if(o.dimension.empty()) throw po::error("the option '--intrinsic-dimension' is required");
    if(o.dimension != "auto") {
      std::size_t used = 0;
      try { k = std::stoi(o.dimension, &used); } catch(const std::exception&) { used = 0; }
      if(used != o.dimension.size() || k < 1)
        throw po::error("--intrinsic-dimension must be a whole number of at least 1, or 'auto', got '" + o.dimension + "'");
    }
    if(vm.count("threads") && o.threads < 1) throw po::error("--threads must be at least 1");
    if(!o.output.empty()) manifold_tools::check_output_extension(o.output, k > 0 ? k : -1);
  } catch(const std::exception& e) {
    std::cerr << tool << ": error: " << e.what() << " (see --help)\n";
    return 2;
  }

  try {
    auto start = std::chrono::steady_clock::now();
    SC::IO::Point_file_content content = SC::IO::read_point_file(o.input);
    double read_seconds = since(start);
    for(const std::string& w : content.warnings) std::cerr << tool << ": warning: " << o.input << ": " << w << '\n';
    const SC::Point_cloud_d& points = content.points;

    nlohmann::json report;
    report["input"] = {{"file", o.input}, {"format", content.format}, {"points", points.size()},
                       {"ambient_dimension", points.dimension()}};
    report["seed"] = o.seed;
    if(o.dimension == "auto") {
      SC::Neighbor_search_d search(points);
      SC::Intrinsic_dimension_estimate e = SC::estimate_intrinsic_dimension(points, search);
      k = e.dimension;
      report["intrinsic_dimension"] = {{"value", k},
                                       {"source", "estimated"},
                                       {"mean_local_dimension", e.mean_local_dimension},
                                       {"agreement", e.agreement},
                                       {"method", "local PCA, 90% of the variance of 20 neighbours, majority vote"}};
      if(!o.output.empty()) manifold_tools::check_output_extension(o.output, k);
    } else {
      report["intrinsic_dimension"] = {{"value", k}, {"source", "given"}};
    }

    manifold_tools::Progress_bar bar(!o.quiet);
#ifdef CGAL_LINKED_WITH_TBB
    int threads = o.threads ? o.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    report["threads"] = threads;
    if(threads > 1)
      return run(o, points, k, report, bar, compute<CGAL::Parallel_tag>(points, k, bar.callback()), read_seconds, start);
#else
    report["threads"] = 1;
#endif
    return run(o, points, k, report, bar, compute<CGAL::Sequential_tag>(points, k, bar.callback()), read_seconds, start);
  } catch(const std::exception& e) {
    std::cerr << tool << ": error: " << e.what() << '\n';
    return 2;
  }
}
