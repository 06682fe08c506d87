// The tangential complex, ours and GUDHI's (Gudhi::tangential_complex::
// Tangential_complex, built with GUDHI_USE_TBB), on the same inputs, each run
// in its own forked child so that peak memory is its own; both in parallel
// with all cores (TBB's default).
//
// Usage: benchmark_tangential_complex [--quick] [--gudhi-max-points N] [DATA_DIR]
//   --quick               skips the 10^6-point torus and D = 256
//   --gudhi-max-points N  runs GUDHI only on inputs of at most N points (default 10^6)
//   DATA_DIR              folder of GUDHI's point files (default: ../shared/data/gudhi beside the sources)
#include <CGAL/Tangential_complex_reconstruction.h>

#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>

#ifdef MR_WITH_GUDHI
#include <gudhi/Tangential_complex.h>
#endif

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "../common/run_in_child.h"

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;
using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;

namespace {

struct Measure
{
  bool ran = false;
  double total = 0, stars = 0, neighbors = 0, tangents = 0;
  std::size_t inconsistent = 0;
  long peak_kb = 0;
};

double since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

Measure ours(const SC::Point_cloud_d& points, int k)
{
  Measure r;
  auto t = std::chrono::steady_clock::now();
  TC::Tangential_complex<Kernel, CGAL::Parallel_tag> tc(points, k);
  tc.compute_tangential_complex();
  r.total = since(t);
  r.stars = tc.statistics().stars_seconds;
  r.neighbors = tc.statistics().neighbors_seconds;
  r.tangents = tc.statistics().tangent_spaces_seconds;
  r.inconsistent = tc.number_of_inconsistent_simplices();
  return r;
}

#ifdef MR_WITH_GUDHI
template <int K>
Measure gudhi(const SC::Point_cloud_d& cloud)
{
  using GTC = Gudhi::tangential_complex::Tangential_complex<Kernel, CGAL::Dimension_tag<K>, CGAL::Parallel_tag>;
  std::vector<Kernel::Point_d> points;
  points.reserve(cloud.size());
  for(std::size_t i = 0; i < cloud.size(); ++i)
    points.emplace_back(int(cloud.dimension()), cloud.point(i), cloud.point(i) + cloud.dimension());
  Measure r;
  auto t = std::chrono::steady_clock::now();
  GTC tc(points, K, Kernel());  // builds its kd-tree
  r.neighbors = since(t);
  auto s = std::chrono::steady_clock::now();
  tc.compute_tangential_complex();  // tangent spaces and stars
  r.stars = since(s);
  r.total = since(t);
  r.inconsistent = tc.number_of_inconsistent_simplices().num_inconsistent_simplices;
  return r;
}
#endif

// Inputs are made one at a time, so that the children inherit only the current one.
struct Case
{
  std::string name;
  std::function<SC::Point_cloud_d()> points;
  int k;
};

void print(const char* side, const Measure& m)
{
  std::printf("  %-6s total %8.3f s  stars %8.3f s  peak %7.0f MB  inconsistent %zu\n", side, m.total, m.stars,
              m.peak_kb / 1024., m.inconsistent);
}

} // namespace

int main(int argc, char** argv)
{
  bool quick = false;
  std::size_t gudhi_max = 1000000;
  std::string data = MR_SHARED_DATA_DIR "/gudhi";
  for(int a = 1; a < argc; ++a) {
    std::string arg = argv[a];
    if(arg == "--quick") quick = true;
    else if(arg == "--gudhi-max-points" && a + 1 < argc) gudhi_max = std::strtoul(argv[++a], nullptr, 10);
    else data = arg;
  }
  std::vector<Case> cases;
  for(std::size_t n : {10000u, 100000u, 1000000u})
    if(!(quick && n == 1000000u))
      cases.push_back({"flat torus, R^4, " + std::to_string(n) + " points",
                       [n] { return SC::sample_flat_torus(n, 2, 1., 1); }, 2});
  for(std::size_t D : {16u, 64u, 256u})
    if(!(quick && D == 256u))
      cases.push_back({"flat torus rotated into R^" + std::to_string(D) + ", 10000 points",
                       [D] { return SC::random_isometric_embedding(SC::sample_flat_torus(10000, 2, 1., 1), D, 2); }, 2});
  for(auto [file, k] : {std::pair<const char*, int>{"SO3_10000.off", 3}, {"bunny_5000.off", 2}, {"KleinBottle5D.off", 2}}) {
    std::string path = data + "/" + file;
    if(!std::filesystem::exists(path)) {
      std::printf("(skipping %s: not found)\n", path.c_str());
      continue;
    }
    cases.push_back({file, [path] { return SC::IO::read_point_file(path).points; }, k});
  }

  for(const Case& c : cases) {
    const SC::Point_cloud_d points = c.points();
    std::printf("%s (k = %d)\n", c.name.c_str(), c.k);
    std::fflush(stdout);
    Measure a = run_in_child<Measure>([&] { return ours(points, c.k); });
    if(!a.ran) {
      std::printf("  ours   failed\n");
      continue;
    }
    print("ours", a);
    std::printf("         phases: neighbours %.3f s, tangent spaces %.3f s, stars %.3f s\n", a.neighbors, a.tangents, a.stars);
#ifdef MR_WITH_GUDHI
    if(points.size() > gudhi_max) {
      std::printf("  GUDHI  skipped (more than %zu points)\n", gudhi_max);
      continue;
    }
    Measure g = run_in_child<Measure>([&] { return c.k == 2 ? gudhi<2>(points) : gudhi<3>(points); });
    if(!g.ran) {
      std::printf("  GUDHI  failed\n");
      continue;
    }
    print("GUDHI", g);
    std::fflush(stdout);
    std::printf("  ratio ours / GUDHI: stars %.2f  total %.2f  peak memory %.2f\n", a.stars / g.stars, a.total / g.total,
                double(a.peak_kb) / double(g.peak_kb));
#endif
  }
  return 0;
}
