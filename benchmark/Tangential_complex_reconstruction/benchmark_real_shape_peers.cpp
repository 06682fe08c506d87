// The peers on one real-shape sample, for benchmark/real_shapes/run_real_shapes.py:
// GUDHI's tangential complex (stars, then its random moves for at most
// --gudhi-time-limit seconds; built with GUDHI_USE_TBB, k = 2 static) and
// CGAL's Advancing Front surface reconstruction (default parameters). Prints
// one JSON object a line per peer: its Betti numbers, manifoldness, boundary
// components, inconsistent simplices left (GUDHI) and seconds.
// Usage: benchmark_real_shape_peers POINTS.xyz [--gudhi-time-limit S] [--no-gudhi] [--no-afsr]
#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>
#include <CGAL/Simplicial_complex_d/Manifold_report.h>
#include <CGAL/Simplicial_complex_d/Sparse_sample.h>

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#ifdef MR_WITH_GUDHI
#include <gudhi/Simplex_tree.h>
#include <gudhi/Tangential_complex.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace SC = CGAL::Simplicial_complex_d;

namespace {

double since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void print(const char* peer, const SC::Abstract_simplicial_complex& c, double seconds, long long inconsistent)
{
  const SC::Manifold_report m = SC::manifold_report<CGAL::Parallel_tag>(c, 2);
  std::printf("{\"peer\": \"%s\", \"seconds\": %.3f, \"betti_numbers_z2\": [", peer, seconds);
  for(std::size_t i = 0; i < 3; ++i) std::printf("%s%zu", i ? ", " : "", i < m.betti_numbers.size() ? m.betti_numbers[i] : 0);
  std::printf("], \"is_manifold\": %s, \"boundary_components\": %zu, \"inconsistent_simplices\": %lld, \"triangles\": %zu}\n",
              m.is_manifold() ? "true" : "false", m.boundary_components, inconsistent, c.number_of_simplices(2));
  std::fflush(stdout);
}

#ifdef MR_WITH_GUDHI
void gudhi(const SC::Point_cloud_d& cloud, double limit)
{
  using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;
  using GTC = Gudhi::tangential_complex::Tangential_complex<Kernel, CGAL::Dimension_tag<2>, CGAL::Parallel_tag>;
  std::vector<Kernel::Point_d> points;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    points.emplace_back(int(cloud.dimension()), cloud.point(i), cloud.point(i) + cloud.dimension());
  const auto t = std::chrono::steady_clock::now();
  GTC tc(points, 2, Kernel());
  tc.compute_tangential_complex();
  tc.fix_inconsistencies_using_perturbation(0.45 * SC::median_nearest_neighbor_distance(cloud), limit);
  Gudhi::Simplex_tree<> tree;
  tc.create_complex(tree);
  const double seconds = since(t);
  SC::Abstract_simplicial_complex c;
  std::vector<SC::Vertex_id> simplex;
  for(auto sh : tree.skeleton_simplex_range(2)) {
    if(tree.dimension(sh) != 2) continue;
    simplex.clear();
    for(auto v : tree.simplex_vertex_range(sh)) simplex.push_back(SC::Vertex_id(v));
    std::sort(simplex.begin(), simplex.end());
    c.insert(simplex);
  }
  print("GUDHI tangential complex", c, seconds,
        (long long)tc.number_of_inconsistent_simplices().num_inconsistent_simplices);
}
#endif

void advancing_front(const SC::Point_cloud_d& cloud)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_3> points;
  for(std::size_t i = 0; i < cloud.size(); ++i) points.emplace_back(cloud.point(i)[0], cloud.point(i)[1], cloud.point(i)[2]);
  std::vector<std::array<std::size_t, 3>> facets;
  const auto t = std::chrono::steady_clock::now();
  CGAL::advancing_front_surface_reconstruction(points.begin(), points.end(), std::back_inserter(facets));
  const double seconds = since(t);
  SC::Abstract_simplicial_complex c;
  for(const auto& f : facets) c.insert({SC::Vertex_id(f[0]), SC::Vertex_id(f[1]), SC::Vertex_id(f[2])});
  print("CGAL Advancing Front", c, seconds, -1);
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::fprintf(stderr, "usage: benchmark_real_shape_peers POINTS [--gudhi-time-limit S] [--no-gudhi] [--no-afsr]\n");
    return 2;
  }
  double limit = 30;
  bool with_gudhi = true, with_afsr = true;
  for(int a = 2; a < argc; ++a) {
    if(!std::strcmp(argv[a], "--gudhi-time-limit") && a + 1 < argc) limit = std::strtod(argv[++a], nullptr);
    else if(!std::strcmp(argv[a], "--no-gudhi")) with_gudhi = false;
    else if(!std::strcmp(argv[a], "--no-afsr")) with_afsr = false;
  }
  try {
    const SC::Point_cloud_d points = SC::IO::read_point_file(argv[1]).points;
    if(points.dimension() != 3) throw std::invalid_argument("the peers take points in R^3");
    if(with_afsr) advancing_front(points);
#ifdef MR_WITH_GUDHI
    if(with_gudhi) gudhi(points, limit);
#else
    (void)with_gudhi;
    (void)limit;
#endif
  } catch(const std::exception& e) {
    std::fprintf(stderr, "benchmark_real_shape_peers: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
