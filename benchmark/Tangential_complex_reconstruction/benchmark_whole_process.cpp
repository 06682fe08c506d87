// The whole process a user runs, side by side: our tool
// `reconstruct_with_tangential_complex` with its defaults on a point file
// (reading, dimension estimate, reconstruction, removal, homology, manifold
// checks, quality, JSON report) against GUDHI's reading of the same file,
// `compute_tangential_complex()`, `fix_inconsistencies_using_perturbation()`
// (at most 60 s), `create_complex()` and Z/2 persistence. Each side runs in
// its own child process (ours is the tool itself), so that wall time and peak
// memory are its own.
//
// Usage: benchmark_whole_process [--quick] [--ten-million] [--gudhi-max-points N]
//   --quick               the 10^5 torus only (default: 10^5 and 10^6)
//   --ten-million         also 10^7 points, ours only
//   --gudhi-max-points N  runs GUDHI only on inputs of at most N points (default 10^6)
#include <CGAL/Epick_d.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>
#include <CGAL/Simplicial_complex_d/Sparse_sample.h>

#ifdef MR_WITH_GUDHI
#include <gudhi/Persistent_cohomology.h>
#include <gudhi/Points_off_io.h>
#include <gudhi/Simplex_tree.h>
#include <gudhi/Tangential_complex.h>
#endif

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "../common/run_in_child.h"
#include "../../examples/common/seconds_since.h"

namespace SC = CGAL::Simplicial_complex_d;
using manifold_tools::since;

namespace {

struct Measure
{
  bool ran = false;
  double total = 0, fix = 0;
  std::size_t left = 0;
  std::size_t betti[3] = {0, 0, 0};
  bool manifold = false;
  long peak_kb = 0;
};

// nOFF in dimension 4: both readers take it.
void write_noff(const SC::Point_cloud_d& p, const std::string& path)
{
  std::FILE* f = std::fopen(path.c_str(), "w");
  if(!f) { std::fprintf(stderr, "cannot write %s\n", path.c_str()); std::exit(1); }
  std::fprintf(f, "nOFF\n%zu %zu 0 0\n", p.dimension(), p.size());
  for(std::size_t i = 0; i < p.size(); ++i) {
    const double* q = p.point(i);
    for(std::size_t j = 0; j < p.dimension(); ++j) std::fprintf(f, j ? " %.17g" : "%.17g", q[j]);
    std::fputc('\n', f);
  }
  std::fclose(f);
}

// Runs the tool on `file` with its defaults; peak memory from wait4.
Measure ours(const std::string& file, const std::string& report)
{
  Measure r;
  auto t = std::chrono::steady_clock::now();
  pid_t pid = fork();
  if(pid == 0) {
    execl(MR_TANGENTIAL_TOOL, MR_TANGENTIAL_TOOL, "-i", file.c_str(), "-r", report.c_str(), "-q", (char*)nullptr);
    _exit(127);
  }
  int status = 0;
  rusage usage;
  wait4(pid, &status, 0, &usage);
  r.total = since(t);
  r.peak_kb = usage.ru_maxrss;
  if(!WIFEXITED(status) || WEXITSTATUS(status) != 0) return r;
  nlohmann::json j;
  std::ifstream(report) >> j;
  for(std::size_t i = 0; i < 3 && i < j["betti_numbers_z2"].size(); ++i) r.betti[i] = j["betti_numbers_z2"][i];
  r.manifold = j["is_manifold"];
  r.left = j["inconsistent_simplices"];
  r.fix = j["timings_seconds"]["inconsistency_removal"];
  r.ran = true;
  return r;
}

#ifdef MR_WITH_GUDHI
Measure gudhi(const std::string& file, double amplitude, double limit)
{
  using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;
  using GTC = Gudhi::tangential_complex::Tangential_complex<Kernel, CGAL::Dimension_tag<2>, CGAL::Parallel_tag>;
  using ST = Gudhi::Simplex_tree<Gudhi::Simplex_tree_options_fast_persistence>;
  Measure r;
  auto t = std::chrono::steady_clock::now();
  Gudhi::Points_off_reader<Kernel::Point_d> reader(file);
  if(!reader.is_valid()) return r;
  GTC tc(reader.get_point_cloud(), 2, Kernel());
  tc.compute_tangential_complex();
  auto s = std::chrono::steady_clock::now();
  tc.fix_inconsistencies_using_perturbation(amplitude, limit);
  r.fix = since(s);
  r.left = tc.number_of_inconsistent_simplices().num_inconsistent_simplices;
  ST tree;
  tc.create_complex(tree);
  Gudhi::persistent_cohomology::Persistent_cohomology<ST, Gudhi::persistent_cohomology::Field_Zp> pcoh(tree, true);
  pcoh.init_coefficients(2);
  pcoh.compute_persistent_cohomology();
  std::vector<int> b = pcoh.betti_numbers();
  r.total = since(t);
  for(std::size_t i = 0; i < 3 && i < b.size(); ++i) r.betti[i] = b[i];
  r.ran = true;
  return r;
}
#endif

void print(const char* side, const Measure& m)
{
  if(!m.ran) { std::printf("  %-6s failed\n", side); return; }
  std::printf("  %-6s total %8.3f s (removal %.3f s)  peak %7.0f MB  inconsistent left %zu  betti %zu %zu %zu%s\n", side,
              m.total, m.fix, m.peak_kb / 1024., m.left, m.betti[0], m.betti[1], m.betti[2],
              side[0] == 'o' ? (m.manifold ? "  manifold yes" : "  manifold no") : "");
}

} // namespace

int main(int argc, char** argv)
{
  bool quick = false, ten_million = false;
  std::size_t gudhi_max = 1000000;
  for(int a = 1; a < argc; ++a) {
    std::string arg = argv[a];
    if(arg == "--quick") quick = true;
    else if(arg == "--ten-million") ten_million = true;
    else if(arg == "--gudhi-max-points" && a + 1 < argc) gudhi_max = std::strtoul(argv[++a], nullptr, 10);
    else { std::fprintf(stderr, "benchmark_whole_process: unknown argument %s\n", arg.c_str()); return 2; }
  }
  std::vector<std::size_t> sizes{100000};
  if(!quick) sizes.push_back(1000000);
  if(ten_million) sizes.push_back(10000000);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("whole_process_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  for(std::size_t n : sizes) {
    const std::string file = (dir / "torus.off").string(), report = (dir / "report.json").string();
    double amplitude = 0;
    {
      const SC::Point_cloud_d points = SC::sample_flat_torus(n, 2, 1., 1);
      write_noff(points, file);
      if(n <= gudhi_max) amplitude = 0.45 * SC::median_nearest_neighbor_distance(points);
    }
    std::printf("flat torus in R^4, %zu random points, nOFF file (%.0f MB)\n", n,
                std::filesystem::file_size(file) / 1048576.);
    std::fflush(stdout);
    const Measure a = ours(file, report);
    print("ours", a);
#ifdef MR_WITH_GUDHI
    if(n > gudhi_max) { std::printf("  GUDHI  skipped (more than %zu points)\n", gudhi_max); continue; }
    std::fflush(stdout);
    const Measure g = run_in_child<Measure>([&] { return gudhi(file, amplitude, 60); });
    print("GUDHI", g);
    if(a.ran && g.ran)
      std::printf("  ratio ours / GUDHI: total %.3f  peak memory %.3f\n", a.total / g.total, double(a.peak_kb) / g.peak_kb);
#endif
    std::fflush(stdout);
  }
  std::filesystem::remove_all(dir);
  return 0;
}
