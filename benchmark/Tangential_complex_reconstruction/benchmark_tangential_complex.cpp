// The tangential complex, ours and GUDHI's (Gudhi::tangential_complex::
// Tangential_complex, built with GUDHI_USE_TBB), on the same inputs, each run
// in its own forked child so that peak memory is its own; both in parallel
// with all cores (TBB's default).
//
// Usage: benchmark_tangential_complex [--quick] [--removal|--boundary|--density [--time-limit S] [--gudhi-time-limit S]]
//                                     [--high-k] [--gudhi-max-points N] [DATA_DIR]
//   --removal             the whole pipeline, stars and inconsistency removal (ours: at most 30 s,
//                         GUDHI's perturbation: at most 60 s), with Betti numbers and manifoldness
//   --boundary            the whole pipeline on samples of manifolds with boundary, with the
//                         Betti numbers of the boundary
//   --density             the whole pipeline on the flat 3-torus rotated into R^12 at 5000 to
//                         30000 points, with the sample's spacing against its reach (1)
//   --quick               skips the 10^6-point torus and D = 256
//   --high-k              the stars only of the flat 4-torus in R^8 and the flat 3-torus in R^12
//                         (5000 points each)
//   --gudhi-max-points N  runs GUDHI only on inputs of at most N points (default 10^6)
//   DATA_DIR              folder of GUDHI's point files (default: ../shared/data/gudhi beside the sources)
#include <CGAL/Tangential_complex_reconstruction.h>

#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>
#include <CGAL/Simplicial_complex_d/Local_pca_smoothing.h>
#include <CGAL/Simplicial_complex_d/Manifold_report.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples_with_boundary.h>
#include <CGAL/Simplicial_complex_d/Sparse_sample.h>

#ifdef MR_WITH_GUDHI
#include <gudhi/Simplex_tree.h>
#include <gudhi/Tangential_complex.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "../common/run_in_child.h"
#include "../../examples/common/seconds_since.h"

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;
using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;

namespace {

struct Measure
{
  bool ran = false;
  double total = 0, stars = 0, neighbors = 0, tangents = 0, removal = 0;
  std::size_t inconsistent = 0, left = 0;
  std::size_t betti[5] = {0, 0, 0, 0, 0};
  std::size_t boundary_betti[4] = {0, 0, 0, 0};  // of the boundary complex, when there is one
  bool manifold = false, has_boundary = false;
  long peak_kb = 0;
};

using manifold_tools::since;

// Betti numbers and manifoldness of a complex, into the measure (fixed size: it crosses a pipe).
void describe(const SC::Abstract_simplicial_complex& c, int k, Measure& r)
{
  SC::Manifold_report m = SC::manifold_report(c, k);
  for(std::size_t i = 0; i < m.betti_numbers.size() && i < 5; ++i) r.betti[i] = m.betti_numbers[i];
  r.manifold = m.is_manifold();
  r.has_boundary = m.has_boundary();
  for(std::size_t i = 0; i < m.boundary_betti_numbers.size() && i < 4; ++i) r.boundary_betti[i] = m.boundary_betti_numbers[i];
}

// The whole pipeline: stars, then inconsistency removal for at most `limit` seconds.
Measure ours_pipeline(const SC::Point_cloud_d& points, int k, double limit)
{
  Measure r;
  auto t = std::chrono::steady_clock::now();
  TC::Tangential_complex<Kernel, CGAL::Parallel_tag> tc(points, k);
  tc.compute_tangential_complex();
  r.stars = since(t);
  r.inconsistent = tc.number_of_inconsistent_simplices();
  auto s = std::chrono::steady_clock::now();
  tc.remove_inconsistencies(TC::parameters::maximum_running_time(limit));
  r.removal = since(s);
  r.total = since(t);
  r.left = tc.number_of_inconsistent_simplices();
  describe(tc.complex(), k, r);
  return r;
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

// GUDHI's pipeline: stars, then its random moves (fix_inconsistencies_using_perturbation)
// of at most omega times the median nearest-neighbor distance, as ours, for at most `limit` seconds.
template <int K>
Measure gudhi_pipeline(const SC::Point_cloud_d& cloud, double limit)
{
  using GTC = Gudhi::tangential_complex::Tangential_complex<Kernel, CGAL::Dimension_tag<K>, CGAL::Parallel_tag>;
  std::vector<Kernel::Point_d> points;
  points.reserve(cloud.size());
  for(std::size_t i = 0; i < cloud.size(); ++i)
    points.emplace_back(int(cloud.dimension()), cloud.point(i), cloud.point(i) + cloud.dimension());
  const double amplitude = 0.45 * SC::median_nearest_neighbor_distance(cloud);
  Measure r;
  auto t = std::chrono::steady_clock::now();
  GTC tc(points, K, Kernel());
  tc.compute_tangential_complex();
  r.stars = since(t);
  r.inconsistent = tc.number_of_inconsistent_simplices().num_inconsistent_simplices;
  auto s = std::chrono::steady_clock::now();
  tc.fix_inconsistencies_using_perturbation(amplitude, limit);
  r.removal = since(s);
  r.total = since(t);
  r.left = tc.number_of_inconsistent_simplices().num_inconsistent_simplices;
  Gudhi::Simplex_tree<> tree;
  tc.create_complex(tree);
  SC::Abstract_simplicial_complex c;
  std::vector<SC::Vertex_id> simplex;
  for(auto sh : tree.skeleton_simplex_range(K)) {
    if(tree.dimension(sh) != K) continue;
    simplex.clear();
    for(auto v : tree.simplex_vertex_range(sh)) simplex.push_back(SC::Vertex_id(v));
    std::sort(simplex.begin(), simplex.end());
    c.insert(simplex);
  }
  describe(c, K, r);
  return r;
}
#endif

void print_pipeline(const char* side, const Measure& m, int k)
{
  std::printf("  %-6s total %8.3f s (stars %7.3f s, removal %7.3f s)  peak %6.0f MB  inconsistent %zu -> %zu  betti",
              side, m.total, m.stars, m.removal, m.peak_kb / 1024., m.inconsistent, m.left);
  for(int i = 0; i <= k; ++i) std::printf(" %zu", m.betti[i]);
  std::printf("  manifold %s", m.manifold ? "yes" : "no");
  if(m.has_boundary) {
    std::printf(", boundary betti");
    for(int i = 0; i < k; ++i) std::printf(" %zu", m.boundary_betti[i]);
  }
  std::printf("\n");
}

// --removal: the whole pipeline on the inputs of the inconsistency removal issue.
int run_pipelines(bool quick, bool boundary, bool density, std::size_t gudhi_max, const std::string& data, double limit,
                  double gudhi_limit)
{
  struct Input { std::string name; std::function<SC::Point_cloud_d()> points; int k; };
  std::vector<Input> inputs;
  if(density)  // the product of three unit circles: reach 1
    for(std::size_t n : {5000u, 10000u, 15000u, 20000u, 30000u})
      inputs.push_back({"flat 3-torus rotated into R^12, " + std::to_string(n) + " points",
                        [n] { return SC::random_isometric_embedding(SC::sample_flat_torus(n, 3, 1., 1), 12, 2); }, 3});
  if(boundary) {  // --boundary: manifolds with boundary only (5000 points, as in the issue)
    inputs.push_back({"hemisphere (disk; boundary a circle)", [] { return SC::sample_hemisphere(5000, 2, 1., 1); }, 2});
    inputs.push_back({"cylinder (boundary two circles)", [] { return SC::sample_cylinder(5000, 1., 1., 2); }, 2});
    inputs.push_back({"Moebius band (boundary a circle)", [] { return SC::sample_moebius_band(5000, 1., 0.4, 3); }, 2});
    inputs.push_back({"annulus in R^3 (boundary two circles)", [] { return SC::random_isometric_embedding(SC::sample_annulus(5000, 0.5, 1., 4), 3, 8); }, 2});
    inputs.push_back({"half flat torus in R^4 (annulus)", [] { return SC::sample_half_flat_torus(5000, 5); }, 2});
    inputs.push_back({"sphere with three holes", [] { return SC::sample_sphere_with_three_holes(5000, 0.5, 6); }, 2});
    inputs.push_back({"half 3-sphere in R^4 (3-ball; boundary a 2-sphere)", [] { return SC::sample_hemisphere(5000, 3, 1., 7); }, 3});
  }
  auto file = [&](const char* name, int k) {
    std::string path = data + "/" + name;
    if(std::filesystem::exists(path)) inputs.push_back({name, [path] { return SC::IO::read_point_file(path).points; }, k});
    else std::printf("(skipping %s: not found)\n", path.c_str());
  };
  if(!boundary && !density) {
    inputs.push_back({"flat torus R^4, 10^4 random points", [] { return SC::sample_flat_torus(10000, 2, 1., 1); }, 2});
    inputs.push_back({"flat torus R^4, 10^5 random points", [] { return SC::sample_flat_torus(100000, 2, 1., 1); }, 2});
    if(!quick)
      inputs.push_back({"flat torus R^4, 10^6 random points", [] { return SC::sample_flat_torus(1000000, 2, 1., 1); }, 2});
    for(auto [name, k] : {std::pair<const char*, int>{"tore3D_1307.off", 2}, {"sphere3D_2646.off", 2}, {"Kl.off", 2},
                          {"KleinBottle5D.off", 2}, {"S3_in_R4_2k_uniform.off", 3}, {"SO3_10000.off", 3}, {"bunny_5000.off", 2}})
      file(name, k);
    inputs.push_back({"flat 3-torus R^6, 2x10^4 random points", [] { return SC::sample_flat_torus(20000, 3, 1., 2); }, 3});
    auto noisy_sphere = [] { return SC::add_gaussian_noise(SC::sample_sphere(10000, 2, 1., 3), 0.01, 4); };
    auto noisy_torus = [] { return SC::add_gaussian_noise(SC::sample_flat_torus(10000, 2, 1., 5), 0.01, 6); };
    inputs.push_back({"sphere, 10^4 points, noise 0.01", noisy_sphere, 2});
    inputs.push_back({"flat torus R^4, 10^4 points, noise 0.01", noisy_torus, 2});
    // The same, smoothed first (two passes of projection onto local PCA planes, 30 neighbors), for both sides.
    inputs.push_back({"sphere, noise 0.01, smoothed", [=] { return SC::smooth_by_local_pca(noisy_sphere(), 2); }, 2});
    inputs.push_back({"flat torus R^4, noise 0.01, smoothed", [=] { return SC::smooth_by_local_pca(noisy_torus(), 2); }, 2});
  }
  for(const Input& in : inputs) {
    const SC::Point_cloud_d points = in.points();
    std::printf("%s (k = %d, %zu points, median spacing %.3f)\n", in.name.c_str(), in.k, points.size(),
                SC::median_nearest_neighbor_distance(points));
    std::fflush(stdout);
    Measure a = run_in_child<Measure>([&] { return ours_pipeline(points, in.k, limit); });
    if(a.ran) print_pipeline("ours", a, in.k);
    else std::printf("  ours   failed\n");
#ifdef MR_WITH_GUDHI
    if(points.size() > gudhi_max) { std::printf("  GUDHI  skipped (more than %zu points)\n", gudhi_max); continue; }
    std::fflush(stdout);
    Measure g = run_in_child<Measure>([&] { return in.k == 2 ? gudhi_pipeline<2>(points, gudhi_limit) : gudhi_pipeline<3>(points, gudhi_limit); });
    if(!g.ran) { std::printf("  GUDHI  failed\n"); continue; }
    print_pipeline("GUDHI", g, in.k);
    // A side that stops with inconsistencies left ran until its time limit
    // or gave up: its time says nothing about speed, so no ratio then.
    if(a.ran && a.left == 0 && g.left == 0)
      std::printf("  ratio ours / GUDHI: total %.2f  peak memory %.2f\n", a.total / g.total, double(a.peak_kb) / double(g.peak_kb));
    else if(a.ran)
      std::printf("  ratio ours / GUDHI: not compared (inconsistencies left: ours %zu, GUDHI %zu; a time set by the limit)\n",
                  a.left, g.left);
#endif
    std::fflush(stdout);
  }
  return 0;
}

// The flat torus's angles (u, v) curved into R^D: the pairs of coordinates
// c (cos(a u + b v), sin(a u + b v)) for the D / 2 smallest integer
// frequencies (a, b) (by |a| + |b|, one of each +-pair), c = 1 / (a^2 + b^2)^1.5
// so that no mode bends the surface much; then rotated at random. Unlike a
// rotated flat torus (in a 4-dimensional subspace), the points span all D
// axes, which is the honest test of a cost linear in D.
SC::Point_cloud_d curved_torus(std::size_t n, std::size_t D, std::uint64_t seed)
{
  std::vector<std::pair<int, int>> modes;
  for(int l1 = 1; modes.size() < D / 2; ++l1)
    for(int a = 0; a <= l1 && modes.size() < D / 2; ++a) {
      const int b = l1 - a;
      modes.push_back({a, b});
      if(a != 0 && b != 0 && modes.size() < D / 2) modes.push_back({a, -b});
    }
  const SC::Point_cloud_d flat = SC::sample_flat_torus(n, 2, 1., seed);
  SC::Point_cloud_d curved(D);
  curved.reserve(n);
  std::vector<double> p(D);
  for(std::size_t i = 0; i < n; ++i) {
    const double* q = flat.point(i);
    const double u = std::atan2(q[1], q[0]), v = std::atan2(q[3], q[2]);
    for(std::size_t j = 0; j < modes.size(); ++j) {
      const double a = modes[j].first, b = modes[j].second, c = 1. / std::pow(a * a + b * b, 1.5);
      p[2 * j] = c * std::cos(a * u + b * v);
      p[2 * j + 1] = c * std::sin(a * u + b * v);
    }
    curved.push_back(p);
  }
  return SC::random_isometric_embedding(curved, D, seed + 1);
}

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
  bool quick = false, removal = false, boundary = false, density = false, high_k = false;
  double limit = 30, gudhi_limit = 60;
  std::size_t gudhi_max = 1000000;
  std::string data = MR_SHARED_DATA_DIR "/gudhi";
  for(int a = 1; a < argc; ++a) {
    std::string arg = argv[a];
    if(arg == "--quick") quick = true;
    else if(arg == "--removal") removal = true;
    else if(arg == "--boundary") boundary = true;
    else if(arg == "--density") density = true;
    else if(arg == "--high-k") high_k = true;
    else if(arg == "--time-limit" && a + 1 < argc) limit = std::strtod(argv[++a], nullptr);
    else if(arg == "--gudhi-time-limit" && a + 1 < argc) gudhi_limit = std::strtod(argv[++a], nullptr);
    else if(arg == "--gudhi-max-points" && a + 1 < argc) gudhi_max = std::strtoul(argv[++a], nullptr, 10);
    else data = arg;
  }
  if(removal || boundary || density) return run_pipelines(quick, boundary, density, gudhi_max, data, limit, gudhi_limit);
  std::vector<Case> cases;
  if(high_k) {  // intrinsic dimension 3 and 4 (the stars only: several minutes a side)
    cases.push_back({"flat 4-torus in R^8, 5000 points", [] { return SC::sample_flat_torus(5000, 4, 1., 1); }, 4});
    cases.push_back({"flat 3-torus rotated into R^12, 5000 points",
                     [] { return SC::random_isometric_embedding(SC::sample_flat_torus(5000, 3, 1., 1), 12, 2); }, 3});
  }
  for(std::size_t n : {10000u, 100000u, 1000000u})
    if(!high_k && !(quick && n == 1000000u))
      cases.push_back({"flat torus, R^4, " + std::to_string(n) + " points",
                       [n] { return SC::sample_flat_torus(n, 2, 1., 1); }, 2});
  for(std::size_t D : {16u, 64u, 256u})
    if(!high_k && !(quick && D == 256u))
      cases.push_back({"flat torus rotated into R^" + std::to_string(D) + ", 10000 points",
                       [D] { return SC::random_isometric_embedding(SC::sample_flat_torus(10000, 2, 1., 1), D, 2); }, 2});
  for(std::size_t D : {4u, 16u, 64u, 256u})
    if(!high_k && !(quick && D == 256u))
      cases.push_back({"torus curved into R^" + std::to_string(D) + " (spans all axes), 10000 points",
                       [D] { return curved_torus(10000, D, 3); }, 2});
  for(auto [file, k] : {std::pair<const char*, int>{"SO3_10000.off", 3}, {"bunny_5000.off", 2}, {"KleinBottle5D.off", 2}}) {
    if(high_k) break;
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
    std::printf("         phases: neighbors %.3f s, tangent spaces %.3f s, stars %.3f s\n", a.neighbors, a.tangents, a.stars);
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
    // Totals only: GUDHI's star phase holds its neighbor queries and
    // tangent spaces, which ours times apart, so the phases do not compare.
    std::printf("  ratio ours / GUDHI: total %.2f  peak memory %.2f\n", a.total / g.total,
                double(a.peak_kb) / double(g.peak_kb));
#endif
  }
  return 0;
}
