// Witness complexes, ours and GUDHI's (choose_n_farthest_points and
// Euclidean_witness_complex, built with GUDHI_USE_TBB), on the same points,
// each side in its own forked child so that peak memory is its own.
//
// Single scale: furthest-point landmarks, then the relaxed witness complex
// at alpha^2 (GUDHI's create_complex; ours witness_filtration, the same
// definition). Multi-scale (ours only, GUDHI has none): landmarks inserted
// one at a time with the complex updated and its Betti numbers recorded at
// every 1% growth of the landmark count, then at every insertion; each
// sequential, then (with TBB) with the redone witnesses shared between the
// machine's threads.
//
// Each side runs --repeat times, in interleaved rounds (every side once, then
// again), and its fastest run is reported: this machine's noise comes in
// bursts of seconds that slow one run of a side by up to 2x, and the rounds
// give every side the same chances.
//
// Usage: benchmark_witness_complex [--witnesses N] [--landmarks L] [--alpha2 A] [--dimension D] [--repeat R]
//   defaults: 10^5 witnesses on the flat torus in R^4 (product of two unit
//   circles), 2000 landmarks, alpha^2 = 0.02, complexes up to dimension 2,
//   3 rounds.
#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>

#ifdef MR_WITH_GUDHI
#include <CGAL/Epick_d.h>
#include <gudhi/Debug_utils.h>  // GUDHI_CHECK, which Active_witness uses without including it
#include <gudhi/Euclidean_witness_complex.h>
#include <gudhi/Simplex_tree.h>
#include <gudhi/choose_n_farthest_points.h>
#endif

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "../common/run_in_child.h"
#include "../../examples/common/seconds_since.h"

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;

namespace {

struct Measure
{
  bool ran = false;
  double landmarks = 0, complex = 0, total = 0;
  std::size_t simplices = 0, steps = 0;
  std::size_t betti[4] = {0, 0, 0, 0};
  long peak_kb = 0;
  WC::Multiscale_timings phases;  // of the multi-scale runs
};

using manifold_tools::since;

Measure ours(const SC::Point_cloud_d& points, std::size_t L, double alpha2, int dimension)
{
  Measure r;
  auto t = std::chrono::steady_clock::now();
  const WC::Euclidean_metric metric(points);
  const WC::Landmark_sequence landmarks = WC::furthest_point_sampling(metric, L);
  r.landmarks = since(t);
  auto c = std::chrono::steady_clock::now();
  const SC::Filtration f = WC::witness_filtration(metric, landmarks.landmarks, dimension, alpha2);
  r.complex = since(c);
  r.total = since(t);
  r.simplices = f.complex().number_of_simplices();
  const std::vector<std::size_t> b = SC::betti_numbers(f.complex());
  for(std::size_t i = 0; i < b.size() && i < 4; ++i) r.betti[i] = b[i];
  return r;
}

Measure ours_multiscale(const SC::Point_cloud_d& points, std::size_t L, int dimension, double growth, bool parallel)
{
  Measure r;
  auto t = std::chrono::steady_clock::now();
  const auto o = WC::parameters::growth(growth).relaxation(0.1);
  const WC::Euclidean_metric metric(points);
  const WC::Multiscale_result m = parallel ? WC::multiscale_witness_reconstruction<CGAL::Parallel_tag>(metric, L, dimension + 1, o)
                                           : WC::multiscale_witness_reconstruction(metric, L, dimension + 1, o);
  r.total = since(t);
  r.phases = m.timings;
  r.steps = m.steps.size();
  r.simplices = m.complex.number_of_simplices();
  for(std::size_t i = 0; i < m.plateau.betti_numbers.size() && i < 4; ++i) r.betti[i] = m.plateau.betti_numbers[i];
  return r;
}

#ifdef MR_WITH_GUDHI
Measure gudhi(const SC::Point_cloud_d& cloud, std::size_t L, double alpha2, int dimension)
{
  using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;
  using Point = Kernel::Point_d;
  std::vector<Point> points;
  points.reserve(cloud.size());
  for(std::size_t i = 0; i < cloud.size(); ++i)
    points.emplace_back(int(cloud.dimension()), cloud.point(i), cloud.point(i) + cloud.dimension());
  Measure r;
  auto t = std::chrono::steady_clock::now();
  std::vector<Point> landmarks;
  Gudhi::subsampling::choose_n_farthest_points(Kernel().squared_distance_d_object(), points, L, 0,
                                               std::back_inserter(landmarks));
  r.landmarks = since(t);
  auto c = std::chrono::steady_clock::now();
  Gudhi::witness_complex::Euclidean_witness_complex<Kernel> witness(landmarks, points);
  Gudhi::Simplex_tree<> tree;
  witness.create_complex(tree, alpha2, std::size_t(dimension));
  r.complex = since(c);
  r.total = since(t);
  r.simplices = tree.num_simplices();
  return r;
}
#endif

void print(const char* side, const Measure& m)
{
  std::printf("  %-22s total %7.3f s (landmarks %6.3f s, complex %6.3f s)  peak %5.0f MB  %zu simplices", side, m.total,
              m.landmarks, m.complex, m.peak_kb / 1024., m.simplices);
  if(m.steps) std::printf(", %zu steps, plateau Betti %zu %zu %zu", m.steps, m.betti[0], m.betti[1], m.betti[2]);
  else if(m.betti[0]) std::printf(", Betti %zu %zu %zu", m.betti[0], m.betti[1], m.betti[2]);
  std::printf("\n");
  if(m.steps)
    std::printf("  %-22s phases: landmark selection %.3f s, nearest-landmark lists %.3f s, complex updates %.3f s, "
                "Betti numbers %.3f s, plateau %.3f s\n", "", m.phases.landmark_selection, m.phases.nearest_landmark_lists,
                m.phases.complex_updates, m.phases.betti_numbers, m.phases.plateau);
}

// Keeps the faster of two runs of one side (a failed run counts as none).
void keep_fastest(Measure& best, const Measure& m)
{
  if(m.ran && (!best.ran || m.total < best.total)) best = m;
}

} // namespace

int main(int argc, char** argv)
{
  std::size_t n = 100000, L = 2000;
  double alpha2 = 0.02;
  int dimension = 2, rounds = 3;
  for(int i = 1; i + 1 < argc; i += 2) {
    if(!std::strcmp(argv[i], "--witnesses")) n = std::strtoul(argv[i + 1], nullptr, 10);
    else if(!std::strcmp(argv[i], "--landmarks")) L = std::strtoul(argv[i + 1], nullptr, 10);
    else if(!std::strcmp(argv[i], "--alpha2")) alpha2 = std::strtod(argv[i + 1], nullptr);
    else if(!std::strcmp(argv[i], "--dimension")) dimension = std::atoi(argv[i + 1]);
    else if(!std::strcmp(argv[i], "--repeat")) rounds = std::atoi(argv[i + 1]);
    else { std::fprintf(stderr, "benchmark_witness_complex: unknown option %s\n", argv[i]); return 2; }
  }
  if(rounds < 1) { std::fprintf(stderr, "benchmark_witness_complex: --repeat needs at least 1, got %d\n", rounds); return 2; }
  const SC::Point_cloud_d points = SC::sample_flat_torus(n, 2, 1., 1);
  std::printf("flat torus in R^4: %zu witnesses, %zu landmarks, alpha^2 = %g, dimension <= %d\n", n, L, alpha2, dimension);
  Measure a, m1, m0, p1, p0, g;
  for(int round = 0; round < rounds; ++round) {
    keep_fastest(a, run_in_child<Measure>([&] { return ours(points, L, alpha2, dimension); }));
    keep_fastest(m1, run_in_child<Measure>([&] { return ours_multiscale(points, L, dimension, 0.01, false); }));
    keep_fastest(m0, run_in_child<Measure>([&] { return ours_multiscale(points, L, dimension, 0., false); }));
#ifdef CGAL_LINKED_WITH_TBB
    // The redone witnesses shared between the machine's threads.
    keep_fastest(p1, run_in_child<Measure>([&] { return ours_multiscale(points, L, dimension, 0.01, true); }));
    keep_fastest(p0, run_in_child<Measure>([&] { return ours_multiscale(points, L, dimension, 0., true); }));
#endif
#ifdef MR_WITH_GUDHI
    keep_fastest(g, run_in_child<Measure>([&] { return gudhi(points, L, alpha2, dimension); }));
#endif
  }
  std::printf("  fastest of %d interleaved rounds for each side\n", rounds);
  if(a.ran) print("ours, single scale", a);
  if(m1.ran) print("ours, multi-scale 1%", m1);
  if(m0.ran) print("ours, multi-scale every", m0);
  if(p1.ran) print("ours, multi-scale 1% par", p1);
  if(p0.ran) print("ours, multi-scale ev. par", p0);
#ifdef MR_WITH_GUDHI
  if(g.ran) {
    print("GUDHI, single scale", g);
    if(a.ran)
      std::printf("  ratio ours / GUDHI, single scale: total %.2f (landmarks %.2f, complex %.2f), peak memory %.2f\n",
                  a.total / g.total, a.landmarks / g.landmarks, a.complex / g.complex, double(a.peak_kb) / double(g.peak_kb));
    if(m1.ran) std::printf("  ratio ours multi-scale at 1%% / GUDHI single scale: %.2f\n", m1.total / g.total);
    if(m0.ran) std::printf("  ratio ours multi-scale at every insertion / GUDHI single scale: %.2f\n", m0.total / g.total);
#ifdef CGAL_LINKED_WITH_TBB
    if(p1.ran) std::printf("  ratio ours multi-scale at 1%%, parallel / GUDHI single scale: %.2f\n", p1.total / g.total);
    if(p0.ran) std::printf("  ratio ours multi-scale at every insertion, parallel / GUDHI single scale: %.2f\n", p0.total / g.total);
#endif
  }
#else
  std::printf("  GUDHI not found: ours only\n");
#endif
  return 0;
}
