// The multi-scale reconstruction of Guibas and Oudot: the plateau's Betti
// numbers on samples of known topology, the incremental complex against the
// definition and a rebuilt one, parallel against sequential, the class step
// by step, the named parameters, the callback and degenerate input (the
// plateau's choice on hand-made steps is in test_plateau.cpp).
#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples_with_boundary.h>
#include <CGAL/Simplicial_complex_d/Skeleton.h>

#include <gtest/gtest.h>

#include <chrono>

#include "../common/sanitizers.h"

#include <cmath>
#include <functional>
#include <set>
#include <string>

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;
using Betti = std::vector<std::size_t>;

namespace {

auto settings(double growth, double relaxation = 0, WC::Multiscale_complex complex = WC::Multiscale_complex::weak)
{
  return WC::parameters::growth(growth).relaxation(relaxation).witness_complex_kind(complex);
}

} // namespace

TEST(Multiscale, DefaultsOnManifoldsOfKnownTopology)
{
  MR_SKIP_UNDER_SANITIZERS("a minute of work there");
  struct Case
  {
    const char* name;
    std::function<SC::Point_cloud_d()> points;
    int k;
    Betti betti;
  };
  const std::uint64_t s = 101;
  const std::vector<Case> cases{
      {"circle in R^50", [&] { return SC::random_isometric_embedding(SC::sample_circle(2000, 1., s), 50, s + 1); }, 1, {1, 1}},
      {"sphere in R^20", [&] { return SC::random_isometric_embedding(SC::sample_sphere(5000, 2, 1., s), 20, s + 1); }, 2, {1, 0, 1}},
      {"torus", [&] { return SC::sample_torus_of_revolution(8000, 2., 0.8, s); }, 2, {1, 2, 1}},
      {"flat torus in R^4", [&] { return SC::sample_flat_torus(8000, 2, 1., s); }, 2, {1, 2, 1}},
      {"Klein bottle in R^4", [&] { return SC::sample_klein_bottle(8000, 2., 1., s); }, 2, {1, 2, 1}},
      {"SO(3) in R^9", [&] { return SC::sample_SO3(10000, s); }, 3, {1, 1, 1, 1}},
      {"3-sphere", [&] { return SC::sample_sphere(8000, 3, 1., s); }, 3, {1, 0, 0, 1}},
      {"noisy torus", [&] { return SC::add_gaussian_noise(SC::sample_torus_of_revolution(8000, 2., 0.8, s), 0.02, s + 2); }, 2, {1, 2, 1}},
      {"double torus", [&] { return SC::sample_double_torus(15000, s); }, 2, {1, 4, 1}},
      {"flat torus with a 19x density gradient", [&] { return SC::sample_flat_torus_with_density_gradient(8000, 19., s); }, 2, {1, 2, 1}},
      {"hemisphere", [&] { return SC::sample_hemisphere(5000, 2, 1., s); }, 2, {1, 0, 0}},
      {"cylinder", [&] { return SC::sample_cylinder(5000, 1., 1., s); }, 2, {1, 1, 0}},
      {"Moebius band", [&] { return SC::sample_moebius_band(5000, 1., 0.4, s); }, 2, {1, 1, 0}},
      {"disk in R^10", [&] { return SC::random_isometric_embedding(SC::sample_annulus(5000, 0., 1., s), 10, s + 1); }, 2, {1, 0, 0}},
      {"annulus", [&] { return SC::sample_annulus(5000, 0.5, 1., s); }, 2, {1, 1, 0}},
      {"sphere with three holes", [&] { return SC::sample_sphere_with_three_holes(5000, 0.5, s); }, 2, {1, 2, 0}},
      {"half 3-sphere", [&] { return SC::sample_hemisphere(8000, 3, 1., s); }, 3, {1, 0, 0, 0}}};
  const auto o = WC::parameters::growth(0.02);  // a step each 2% more landmarks: the same plateaus, fewer Betti numbers to find
  for(const Case& c : cases) {
    const SC::Point_cloud_d points = c.points();
    const WC::Euclidean_metric metric(points);
    const WC::Multiscale_result r = WC::multiscale_reconstruction_of_manifold(metric, c.k, 1000, o);
    EXPECT_EQ(r.plateau.betti_numbers, c.betti) << c.name;
    EXPECT_EQ(SC::skeleton(r.complex, c.k).dimension(), c.k) << c.name;
    EXPECT_GE(r.plateau.length, 0.15) << c.name;
    EXPECT_FALSE(WC::coarse_step(r.steps[r.plateau.first_step], WC::plateau_rule(o))) << c.name;
    Betti b = SC::betti_numbers(r.complex);
    b.resize(std::size_t(c.k) + 1, 0);
    EXPECT_EQ(b, c.betti) << c.name << ": the complex of the plateau";
    if(std::string(c.name).find("torus") != std::string::npos && c.k == 2 && points.dimension() == 3) {
      // With every step on a plateau, the longest run is the coarse cones' 1 0 0; on the torus of
      // revolution the finest long one is the torus (on the double torus the cones' run is longer still).
      const auto every_step = WC::parameters::growth(0.02).coarse_cone_fraction(2.);
      const WC::Multiscale_result coarse =
          WC::multiscale_witness_reconstruction(metric, 1000, 3, every_step.finest_plateau_fraction(1.));
      EXPECT_EQ(coarse.plateau.betti_numbers, (Betti{1, 0, 0})) << c.name << ", every step, the longest";
      const WC::Multiscale_result finest = WC::multiscale_witness_reconstruction(metric, 1000, 3, every_step);
      if(std::string(c.name) == "torus") EXPECT_EQ(finest.plateau.betti_numbers, c.betti) << c.name << ", every step, the finest";
    }
  }
}

// The multi-scale complex, counted from the first landmark (no step found
// from scratch), equals the definition's at every step: the sets of at most
// max_dimension + 1 landmarks all of whose faces some witness has within
// d_ref + rho r, d_ref over all the step's landmarks (the |s|-th nearest for
// the weak complex of Guibas and Oudot, the nearest for the strong one),
// r the step's radius; for rho = 0, 0.1 and a whole scale.
TEST(Multiscale, IncrementalComplexEqualsTheDefinition)
{
  const SC::Point_cloud_d points = SC::sample_sphere(300, 2, 1., 21);
  const WC::Euclidean_metric metric(points);
  const int max_dimension = 3;
  using Simplices = std::set<std::vector<SC::Vertex_id>>;
  for(const WC::Multiscale_complex kind : {WC::Multiscale_complex::weak, WC::Multiscale_complex::strong})
    for(const double rho : {0., 0.1, 1.}) {
      if(kind == WC::Multiscale_complex::strong && rho == 0) continue;
      std::vector<std::pair<WC::Scale_step, Simplices>> seen;
      auto on_step = [&](const WC::Scale_step& step, const SC::Abstract_simplicial_complex& c) {
        Simplices all;
        for(int d = 0; d <= c.dimension(); ++d)
          for(SC::Simplex_handle h : c.simplices(d)) all.insert(std::vector<SC::Vertex_id>(c.vertices(h).begin(), c.vertices(h).end()));
        seen.push_back({step, all});
      };
      const WC::Multiscale_result r = WC::multiscale_witness_reconstruction(
        metric, 12, max_dimension, settings(0., rho, kind).few_landmarks(0).step_callback(on_step));
      ASSERT_EQ(seen.size(), 12u);
      std::size_t missed = 0, total = 0;
      for(const auto& [step, got] : seen) {
        const unsigned m = unsigned(step.landmarks);
        const double value = std::isfinite(step.radius) ? rho * step.radius : 0.;
        std::vector<std::vector<double>> d(points.size()), sorted(points.size());
        for(std::size_t w = 0; w < points.size(); ++w) {
          for(unsigned i = 0; i < m; ++i) d[w].push_back(metric.distance(w, r.landmarks[i]));
          sorted[w] = d[w];
          std::sort(sorted[w].begin(), sorted[w].end());
        }
        auto witnessed = [&](unsigned mask) {
          const std::size_t j = std::size_t(__builtin_popcount(mask));
          for(std::size_t w = 0; w < points.size(); ++w) {
            double far_in = 0;
            for(unsigned i = 0; i < m; ++i)
              if(mask & (1u << i)) far_in = std::max(far_in, d[w][i]);
            const double reference = kind == WC::Multiscale_complex::weak ? sorted[w][j - 1] : sorted[w][0];
            if(far_in <= reference + value) return true;
          }
          return false;
        };
        std::vector<char> is_witnessed(std::size_t(1) << m, 0);
        Simplices expected;
        for(unsigned mask = 1; mask < (1u << m); ++mask) {
          if(__builtin_popcount(mask) > max_dimension + 1) continue;
          is_witnessed[mask] = witnessed(mask);
          bool all_faces = true;
          for(unsigned f = mask; f && all_faces; f = (f - 1) & mask) all_faces = is_witnessed[f] != 0;
          if(!all_faces) continue;
          std::vector<SC::Vertex_id> v;
          for(unsigned i = 0; i < m; ++i)
            if(mask & (1u << i)) v.push_back(SC::Vertex_id(r.landmarks[i]));
          std::sort(v.begin(), v.end());
          expected.insert(v);
        }
        if(rho < 1) {
          EXPECT_EQ(got, expected) << WC::complex_name(kind) << ", rho " << rho << ", " << m << " landmarks";
          continue;
        }
        // Relaxed by a whole scale, a witness can have more landmarks within
        // reach than its list holds (max_dimension + 4): the complex is then
        // a subcomplex of the definition's (the manual says so).
        EXPECT_TRUE(std::includes(expected.begin(), expected.end(), got.begin(), got.end())) << WC::complex_name(kind) << ", " << m;
        missed += expected.size() - got.size();
        total += expected.size();
      }
      // Measured: 86 of 2366 (weak) and 75 of 2022 (strong) over the 12 steps.
      if(rho == 1) EXPECT_LT(missed * 20, total) << WC::complex_name(kind);
    }
}

// The weak witness complex on curves.
TEST(Multiscale, PlateauBettiNumbersOnCurves)
{
  struct Case { const char* name; SC::Point_cloud_d points; int dimension; Betti betti; };
  std::vector<Case> cases{{"circle", SC::sample_circle(2000, 1., 1), 2, {1, 1}},
                          {"circle in R^10", SC::random_isometric_embedding(SC::sample_circle(2000, 3., 2), 10, 3), 2, {1, 1}}};
  for(const Case& c : cases) {
    const WC::Euclidean_metric metric(c.points);
    const WC::Multiscale_result r = WC::multiscale_witness_reconstruction(metric, 400, c.dimension);
    EXPECT_EQ(r.plateau.betti_numbers, c.betti) << c.name;
    EXPECT_GT(r.plateau.length, 0.5) << c.name;
    Betti b = SC::betti_numbers(r.complex);
    b.resize(c.betti.size(), 0);
    EXPECT_EQ(b, c.betti) << c.name << ": the complex of the plateau";
    ASSERT_EQ(r.steps.size(), 400u);  // every insertion recorded
    for(std::size_t i = 1; i < r.steps.size(); ++i) ASSERT_LE(r.steps[i].radius, r.steps[i - 1].radius);
  }
}

TEST(Multiscale, DistanceMatrixGivesTheSameDiagramAndAScheduleRecordsFewerSteps)
{
  const SC::Point_cloud_d circle = SC::sample_circle(500, 1., 5);
  const WC::Euclidean_metric euclidean(circle);
  std::vector<double> matrix(500 * 500);
  for(std::size_t i = 0; i < 500; ++i)
    for(std::size_t j = 0; j < 500; ++j) matrix[i * 500 + j] = euclidean.distance(i, j);
  const WC::Multiscale_result a = WC::multiscale_witness_reconstruction(euclidean, 100, 2);
  const WC::Multiscale_result b = WC::multiscale_witness_reconstruction(WC::Distance_matrix_metric(matrix), 100, 2);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for(std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].betti_numbers, b.steps[i].betti_numbers);
    EXPECT_EQ(a.steps[i].simplices, b.steps[i].simplices);
  }
  // Euclidean witnesses are renumbered inside (along a Hilbert curve): the
  // landmarks and the complex still come in the user's numbering.
  EXPECT_EQ(a.landmarks, b.landmarks);
  EXPECT_EQ(a.landmarks, WC::furthest_point_sampling(euclidean, 100).landmarks);
  ASSERT_EQ(a.complex.f_vector(), b.complex.f_vector());
  for(int d = 0; d <= a.complex.dimension(); ++d)
    for(SC::Simplex_handle s : a.complex.simplices(d)) ASSERT_TRUE(b.complex.find(a.complex.vertices(s)));
  const WC::Multiscale_result c = WC::multiscale_witness_reconstruction(euclidean, 100, 2, settings(0.05));
  EXPECT_LT(c.steps.size(), 60u);
  EXPECT_EQ(c.steps.back().landmarks, 100u);
  EXPECT_EQ(c.plateau.betti_numbers, (Betti{1, 1}));
}

// A grid, where furthest-point sampling meets ties at every step: they go
// to the smallest index of the user's numbering, whatever the numbering
// inside (the distance matrix is not renumbered, the Euclidean points are).
TEST(Multiscale, TiesGoToTheSmallestIndexOfTheUsersNumbering)
{
  SC::Point_cloud_d grid(3);
  for(int i = 0; i < 24; ++i)
    for(int j = 0; j < 24; ++j) grid.push_back(std::vector<double>{double(i), double(j), 0.});
  const WC::Euclidean_metric euclidean(grid);
  std::vector<double> matrix(grid.size() * grid.size());
  for(std::size_t i = 0; i < grid.size(); ++i)
    for(std::size_t j = 0; j < grid.size(); ++j) matrix[i * grid.size() + j] = euclidean.distance(i, j);
  const WC::Multiscale_result a = WC::multiscale_witness_reconstruction(euclidean, 150, 2, settings(0.05, 0.1));
  const WC::Multiscale_result b = WC::multiscale_witness_reconstruction(WC::Distance_matrix_metric(matrix), 150, 2, settings(0.05, 0.1));
  const std::vector<std::size_t> fps = WC::furthest_point_sampling(euclidean, 150).landmarks;
  EXPECT_EQ(a.landmarks, fps);
  EXPECT_EQ(b.landmarks, fps);
  EXPECT_EQ(fps[1], 24u * 24u - 1);  // the opposite corner
  EXPECT_EQ(fps[2], 23u);            // of the two other corners, equally far, the one of smaller index
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for(std::size_t i = 0; i < a.steps.size(); ++i) EXPECT_EQ(a.steps[i].betti_numbers, b.steps[i].betti_numbers);
  EXPECT_EQ(a.complex.f_vector(), b.complex.f_vector());
}

// Surfaces: the weak witness complex keeps holes (the sphere, 200 landmarks
// and 20000 witnesses: Betti 1 is 32 at the end); relaxed by a tenth of the
// scale, the plateau has the surface's Betti numbers.
TEST(Multiscale, RelaxedPlateauOnSurfaces)
{
  struct Case { const char* name; SC::Point_cloud_d points; std::size_t landmarks; Betti betti; };
  std::vector<Case> cases{{"sphere", SC::sample_sphere(10000, 2, 1., 2), 200, {1, 0, 1}},
                          {"torus", SC::sample_torus_of_revolution(15000, 2., 0.8, 3), 500, {1, 2, 1}},
                          {"flat torus in R^4", SC::sample_flat_torus(10000, 2, 1., 4), 200, {1, 2, 1}}};
  for(const Case& c : cases) {
    const WC::Euclidean_metric metric(c.points);
    const WC::Multiscale_result weak = WC::multiscale_witness_reconstruction(metric, c.landmarks, 3, settings(0.02));
    EXPECT_GT(weak.steps.back().betti_numbers[1], c.betti[1] + 5) << c.name << ": holes without relaxation";
    const WC::Multiscale_result r = WC::multiscale_witness_reconstruction(metric, c.landmarks, 3, settings(0.02, 0.1));
    EXPECT_EQ(r.plateau.betti_numbers, c.betti) << c.name;
    Betti b = SC::betti_numbers(r.complex);
    b.resize(3, 0);
    EXPECT_EQ(b, c.betti) << c.name << ": the complex of the plateau";
  }
  try {
    WC::multiscale_witness_reconstruction(WC::Euclidean_metric(cases[0].points), 10, 2, settings(0., NAN));
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the relaxation must be at least 0, got nan");
  }
}

// The complex kept up to date insertion after insertion equals the one
// computed from scratch at every recorded step, for every kind; the Betti
// numbers and sizes the steps record (found from the counts, without
// building a complex) are those of that complex; the plateau's complex,
// kept from its last step, is the one rebuilt there.
TEST(Multiscale, IncrementalComplexEqualsARebuiltOne)
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(3000, 2, 1., 7);
  const WC::Euclidean_metric metric(sphere);
  const std::vector<std::size_t> order = WC::furthest_point_sampling(metric, 120).landmarks;
  for(WC::Multiscale_complex kind : {WC::Multiscale_complex::weak, WC::Multiscale_complex::strong, WC::Multiscale_complex::lazy})
    for(double relaxation : {0., 0.1, 0.3}) {
      if(kind == WC::Multiscale_complex::strong && relaxation == 0) continue;
      const auto o = settings(0, relaxation, kind);
      const WC::internal::Multiscale_settings given = WC::internal::multiscale_settings(o);
      std::size_t checked = 0;
      auto on_step = [&](const WC::Scale_step& step, const SC::Abstract_simplicial_complex& c) {
        Betti b = SC::betti_numbers(c);
        b.resize(3, 0);
        ASSERT_EQ(step.betti_numbers, b) << WC::complex_name(kind) << ", " << relaxation << ", step " << step.landmarks;
        ASSERT_EQ(step.simplices, c.number_of_simplices());
        if(step.landmarks % 7 != 3) return;  // every 7th step keeps the test short
        const std::vector<std::size_t> prefix(order.begin(), order.begin() + std::ptrdiff_t(step.landmarks));
        const double value = std::isfinite(step.radius) ? relaxation * step.radius : 0.;
        const SC::Abstract_simplicial_complex rebuilt = WC::internal::multiscale_complex_from_scratch(metric, prefix, 3, given, value);
        ASSERT_EQ(c.f_vector(), rebuilt.f_vector()) << WC::complex_name(kind) << ", " << relaxation << ", step " << step.landmarks;
        for(int d = 0; d <= c.dimension(); ++d)
          for(SC::Simplex_handle s : c.simplices(d)) ASSERT_TRUE(rebuilt.find(c.vertices(s)));
        ++checked;
      };
      const WC::Multiscale_result r = WC::multiscale_witness_reconstruction(metric, 120, 3, o.step_callback(on_step));
      EXPECT_EQ(checked, 17u);
      EXPECT_EQ(r.steps.size(), 120u);
      const std::vector<std::size_t> at_plateau(order.begin(), order.begin() + std::ptrdiff_t(r.plateau.landmarks_to));
      const SC::Abstract_simplicial_complex rebuilt =
          WC::internal::multiscale_complex_from_scratch(metric, at_plateau, 3, given, relaxation * r.plateau.radius_to);
      EXPECT_EQ(r.complex.f_vector(), rebuilt.f_vector()) << WC::complex_name(kind) << ", " << relaxation;
      EXPECT_GT(r.plateau.landmarks_to, r.plateau.landmarks_from);
    }
}

#ifdef CGAL_LINKED_WITH_TBB
// Redone witnesses are shared between threads (in chunks of 256): the
// steps, the landmarks and the complex are those of the sequential run.
TEST(Multiscale, ParallelEqualsSequential)
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(5000, 2, 1., 3);
  const WC::Euclidean_metric metric(sphere);
  for(WC::Multiscale_complex kind : {WC::Multiscale_complex::weak, WC::Multiscale_complex::strong, WC::Multiscale_complex::lazy}) {
    const auto o = settings(0.02, 0.1, kind);
    const WC::Multiscale_result a = WC::multiscale_witness_reconstruction(metric, 300, 3, o);
    const WC::Multiscale_result b = WC::multiscale_witness_reconstruction<CGAL::Parallel_tag>(metric, 300, 3, o);
    ASSERT_EQ(a.steps.size(), b.steps.size());
    for(std::size_t i = 0; i < a.steps.size(); ++i) {
      EXPECT_EQ(a.steps[i].landmarks, b.steps[i].landmarks);
      EXPECT_EQ(a.steps[i].radius, b.steps[i].radius);
      EXPECT_EQ(a.steps[i].simplices, b.steps[i].simplices) << WC::complex_name(kind) << ", step " << i;
      EXPECT_EQ(a.steps[i].betti_numbers, b.steps[i].betti_numbers) << WC::complex_name(kind) << ", step " << i;
    }
    EXPECT_EQ(a.landmarks, b.landmarks);
    EXPECT_EQ(a.plateau.betti_numbers, Betti({1, 0, 1})) << WC::complex_name(kind);
    EXPECT_EQ(a.plateau.betti_numbers, b.plateau.betti_numbers);
    ASSERT_EQ(a.complex.f_vector(), b.complex.f_vector()) << WC::complex_name(kind);
    for(int d = 0; d <= a.complex.dimension(); ++d)
      for(SC::Simplex_handle s : a.complex.simplices(d)) ASSERT_TRUE(b.complex.find(a.complex.vertices(s)));
  }
}
#endif

// Where the time went: every phase's seconds are counted, none negative, and
// they add up to no more than the run's own wall-clock time, sequential or
// parallel (the Betti numbers found beside the insertions count their own time).
TEST(Multiscale, TimingsSplitTheRunByPhase)
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(5000, 2, 1., 3);
  const WC::Euclidean_metric metric(sphere);
  for(const bool parallel : {false, true}) {
    const auto start = std::chrono::steady_clock::now();
    const WC::Multiscale_result r =
#ifdef CGAL_LINKED_WITH_TBB
        parallel ? WC::multiscale_witness_reconstruction<CGAL::Parallel_tag>(metric, 300, 3, WC::parameters::growth(0.02)) :
#endif
                 WC::multiscale_witness_reconstruction(metric, 300, 3, WC::parameters::growth(0.02));
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const WC::Multiscale_timings& t = r.timings;
    for(double phase : {t.landmark_selection, t.nearest_landmark_lists, t.complex_updates, t.betti_numbers, t.plateau})
      EXPECT_GE(phase, 0.);
    EXPECT_GT(t.nearest_landmark_lists, 0.);
    EXPECT_GT(t.complex_updates, 0.);
    EXPECT_GT(t.betti_numbers, 0.);
    const double sum = t.landmark_selection + t.nearest_landmark_lists + t.complex_updates + t.plateau;
    EXPECT_LE(sum, wall) << (parallel ? "parallel" : "sequential");
    if(!parallel) EXPECT_LE(sum + t.betti_numbers, wall);
  }
}

// The class run step by step is the free function: the same steps, plateau
// and complex, whether its landmarks come one at a time or all at once; a
// step's complex is the one rebuilt from scratch; no landmark is left once
// every point is one.
TEST(Multiscale, StepByStepEqualsTheFreeFunction)
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(3000, 2, 1., 5);
  const WC::Euclidean_metric metric(sphere);
  for(WC::Multiscale_complex kind : {WC::Multiscale_complex::weak, WC::Multiscale_complex::lazy}) {
    const auto o = settings(0, 0.1, kind);
    const WC::Multiscale_result whole = WC::multiscale_witness_reconstruction(metric, 150, 3, o);
    WC::Multiscale_witness_reconstruction<WC::Euclidean_metric> run(metric, 3, o);
    std::size_t inserted = 0;
    while(run.number_of_landmarks() < 150 && run.insert_next_landmark()) ++inserted;
    EXPECT_EQ(inserted, 150u);
    const WC::Multiscale_result r = run.result();
    ASSERT_EQ(r.steps.size(), whole.steps.size()) << WC::complex_name(kind);
    for(std::size_t i = 0; i < r.steps.size(); ++i) {
      EXPECT_EQ(r.steps[i].radius, whole.steps[i].radius);
      EXPECT_EQ(r.steps[i].simplices, whole.steps[i].simplices) << WC::complex_name(kind) << ", step " << i;
      EXPECT_EQ(r.steps[i].betti_numbers, whole.steps[i].betti_numbers) << WC::complex_name(kind) << ", step " << i;
    }
    EXPECT_EQ(r.landmarks, whole.landmarks);
    EXPECT_EQ(run.plateau().betti_numbers, Betti({1, 0, 1})) << WC::complex_name(kind);
    EXPECT_EQ(r.plateau.last_step, whole.plateau.last_step);
    EXPECT_EQ(r.complex.f_vector(), whole.complex.f_vector());
    EXPECT_EQ(run.complex_at(r.plateau.last_step).f_vector(), whole.complex.f_vector());
    const std::size_t step = r.plateau.first_step;
    const std::vector<std::size_t> first(r.landmarks.begin(), r.landmarks.begin() + std::ptrdiff_t(r.steps[step].landmarks));
    EXPECT_EQ(run.complex_at(step).f_vector(),
              WC::internal::multiscale_complex_from_scratch(metric, first, 3, WC::internal::multiscale_settings(o),
                                                            run.relaxation() * r.steps[step].radius).f_vector());
  }
  const SC::Point_cloud_d few = SC::sample_sphere(5, 2, 1., 5);
  const WC::Euclidean_metric small(few);
  WC::Multiscale_witness_reconstruction<WC::Euclidean_metric> run(small, 2);
  EXPECT_EQ(run.insert_landmarks(10), 5u);
  EXPECT_FALSE(run.insert_next_landmark());
  EXPECT_EQ(run.steps().size(), 5u);
  EXPECT_FALSE(run.stopped());
  // stopped() tells of the last insert_landmarks() only.
  bool allow = false;
  const SC::Progress_callback gate = [&](const SC::Progress&) { return allow; };
  WC::Multiscale_witness_reconstruction<WC::Euclidean_metric> gated(metric, 3, WC::parameters::callback(gate));
  EXPECT_EQ(gated.insert_landmarks(50), 1u);
  EXPECT_TRUE(gated.stopped());
  allow = true;
  EXPECT_EQ(gated.insert_landmarks(50), 50u);
  EXPECT_FALSE(gated.stopped());
}

// The steps of few landmarks, found from scratch, are those the counts give:
// the same steps, plateau and complex with none, the default (16) and the
// most (20), sequentially and with TBB. The strong complex's plateaus end at
// 14 and 11 landmarks: their complex is one found from scratch.
TEST(Multiscale, FewLandmarksFromScratchEqualTheCounts)
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(4000, 2, 1., 5);
  const WC::Euclidean_metric metric(sphere);
  auto run = [&](WC::Multiscale_complex kind, double growth, std::size_t few, bool parallel) {
    const auto o = settings(growth, 0.1, kind).few_landmarks(few);
#ifdef CGAL_LINKED_WITH_TBB
    if(parallel) return WC::multiscale_witness_reconstruction<CGAL::Parallel_tag>(metric, 150, 3, o);
#endif
    (void)parallel;
    return WC::multiscale_witness_reconstruction(metric, 150, 3, o);
  };
  for(WC::Multiscale_complex kind : {WC::Multiscale_complex::weak, WC::Multiscale_complex::strong})
    for(double growth : {0., 0.3}) {
      const WC::Multiscale_result counted = run(kind, growth, 0, false);
      if(kind == WC::Multiscale_complex::strong) EXPECT_LE(counted.plateau.landmarks_to, 16u) << growth;
      for(std::size_t few : {std::size_t(16), std::size_t(20)})
        for(bool parallel : {false, true}) {
          const WC::Multiscale_result r = run(kind, growth, few, parallel);
          ASSERT_EQ(r.steps.size(), counted.steps.size());
          for(std::size_t i = 0; i < r.steps.size(); ++i) {
            EXPECT_EQ(r.steps[i].landmarks, counted.steps[i].landmarks);
            EXPECT_EQ(r.steps[i].simplices, counted.steps[i].simplices) << WC::complex_name(kind) << ", step " << i;
            EXPECT_EQ(r.steps[i].betti_numbers, counted.steps[i].betti_numbers) << WC::complex_name(kind) << ", step " << i;
          }
          EXPECT_EQ(r.plateau.landmarks_to, counted.plateau.landmarks_to);
          EXPECT_EQ(r.plateau.betti_numbers, counted.plateau.betti_numbers);
          ASSERT_EQ(r.complex.f_vector(), counted.complex.f_vector()) << WC::complex_name(kind) << ", few " << few;
          for(int d = 0; d <= r.complex.dimension(); ++d)
            for(SC::Simplex_handle s : r.complex.simplices(d)) ASSERT_TRUE(counted.complex.find(r.complex.vertices(s)));
        }
    }
  try {
    run(WC::Multiscale_complex::weak, 0, 21, false);
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "few_landmarks goes up to 20, got 21");
  }
}

// The strong and lazy witness complexes find the sphere's plateau too.
TEST(Multiscale, StrongAndLazyPlateauOnTheSphere)
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(10000, 2, 1., 2);
  const WC::Euclidean_metric metric(sphere);
  for(WC::Multiscale_complex kind : {WC::Multiscale_complex::strong, WC::Multiscale_complex::lazy}) {
    const WC::Multiscale_result r = WC::multiscale_witness_reconstruction(metric, 200, 3, settings(0.02, 0.1, kind));
    EXPECT_EQ(r.plateau.betti_numbers, (Betti{1, 0, 1})) << WC::complex_name(kind);
    Betti b = SC::betti_numbers(r.complex);
    b.resize(3, 0);
    EXPECT_EQ(b, (Betti{1, 0, 1})) << WC::complex_name(kind) << ": the complex of the plateau";
  }
  try {
    WC::multiscale_witness_reconstruction(metric, 10, 2, settings(0, 0, WC::Multiscale_complex::strong));
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the strong witness complex needs a relaxation above 0 (without one it has only vertices)");
  }
}

// Every named parameter reaches the settings, chained in any order, and
// the package's callback has its own tag: CGAL's, a bool(double), is
// refused at compile time (the readers' static_assert).
TEST(Multiscale, NamedParametersReachTheSettings)
{
  std::size_t calls = 0, steps = 0;
  const SC::Progress_callback ours = [&](const SC::Progress&) { ++calls; return true; };
  const std::function<bool(double)> cgals = [](double) { return true; };
  const std::function<void(const WC::Scale_step&, const SC::Abstract_simplicial_complex&)> on_step =
    [&](const WC::Scale_step&, const SC::Abstract_simplicial_complex&) { ++steps; };
  static_assert(!SC::internal::has_cgal_callback<decltype(WC::parameters::growth(0.1).callback(ours))>());
  static_assert(SC::internal::has_cgal_callback<decltype(CGAL::parameters::callback(cgals))>());
  const WC::internal::Multiscale_settings s = WC::internal::multiscale_settings(
    WC::parameters::callback(ours).witness_complex_kind(WC::Multiscale_complex::lazy).growth(0.3).lazy_nu(1)
      .few_landmarks(std::size_t(4)).closed_manifold(true).coarse_cone_fraction(0.7).relaxation(0.2).step_callback(on_step));
  EXPECT_EQ(s.complex, WC::Multiscale_complex::lazy);
  EXPECT_EQ(s.growth, 0.3);
  EXPECT_EQ(s.lazy_nu, 1);
  EXPECT_EQ(s.few_landmarks, 4u);
  EXPECT_TRUE(s.closed_manifold);
  EXPECT_EQ(s.coarse_cone_fraction, 0.7);
  EXPECT_EQ(s.relaxation, 0.2);
  ASSERT_TRUE(s.callback && s.on_step);
  s.callback({"landmarks", 1, 2});
  s.on_step(WC::Scale_step(), SC::Abstract_simplicial_complex());
  EXPECT_EQ(calls, 1u);
  EXPECT_EQ(steps, 1u);
  const WC::internal::Multiscale_settings d = WC::internal::multiscale_settings(WC::parameters::default_values());
  EXPECT_EQ(d.complex, WC::Multiscale_complex::weak);
  EXPECT_EQ(d.relaxation, -1.);  // resolved by default_relaxation()
  EXPECT_EQ(d.growth, 0.);
  EXPECT_EQ(d.lazy_nu, 2);
  EXPECT_EQ(d.few_landmarks, 16u);
  EXPECT_FALSE(d.closed_manifold || d.callback || d.on_step);
  const WC::Plateau_rule rule = WC::plateau_rule(WC::parameters::closed_manifold(true).coarse_cone_fraction(0.7));
  EXPECT_TRUE(rule.closed_manifold);
  EXPECT_EQ(rule.coarse_cone_fraction, 0.7);
  const WC::internal::Weighted_witness_settings w = WC::internal::weighted_witness_settings(
    WC::parameters::number_of_passes(5).sliver_bound(0.2).max_relative_weight(0.3).relaxation(0.01).callback(ours));
  EXPECT_EQ(w.passes, 5);
  EXPECT_EQ(w.sliver_bound, 0.2);
  EXPECT_EQ(w.max_relative_weight, 0.3);
  EXPECT_EQ(w.relaxation, 0.01);
  EXPECT_TRUE(bool(w.callback));
}

// The callback hears about a hundred times of the insertions and can stop the reconstruction.
TEST(Multiscale, CallbackStops)
{
  const SC::Point_cloud_d circle = SC::sample_circle(1000, 1., 3);
  std::size_t calls = 0;
  const SC::Progress_callback stop_at_50 = [&](const SC::Progress& p) {
    ++calls;
    EXPECT_STREQ(p.phase, "landmarks");
    EXPECT_EQ(p.total, 300u);
    return p.done < 50;
  };
  const WC::Multiscale_result r =
    WC::multiscale_witness_reconstruction(WC::Euclidean_metric(circle), 300, 2, settings(0).callback(stop_at_50));
  EXPECT_EQ(calls, 17u);  // at 3, 6, ..., 51 landmarks
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.steps.size(), 51u);
  calls = 0;
  const SC::Progress_callback go_on = [&](const SC::Progress&) { ++calls; return true; };
  EXPECT_FALSE(WC::multiscale_witness_reconstruction(WC::Euclidean_metric(circle), 300, 2, settings(0).callback(go_on)).stopped);
  EXPECT_EQ(calls, 100u);
}

// Degenerate input gets a specific error, not an empty reconstruction.
TEST(Multiscale, DegenerateInput)
{
  SC::Point_cloud_d same(3);
  for(int i = 0; i < 6; ++i) same.push_back(std::vector<double>{0.5, 0.5, 0.5});
  try {
    WC::multiscale_witness_reconstruction(WC::Euclidean_metric(same), 10, 2);
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "all 6 points are at distance 0 from each other (identical, or too close for squared "
                           "distances in double precision): nothing to reconstruct");
  }
  SC::Point_cloud_d huge(4);
  huge.push_back(std::vector<double>{0, 0, 0, 0});
  huge.push_back(std::vector<double>{0, -6e149, 0, 0});
  try {
    WC::Euclidean_metric metric(huge);
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "point 1 has the coordinate -6e+149: squared distances overflow beyond 5e+149; rescale the points");
  }
  // One point is a reconstruction: a vertex.
  SC::Point_cloud_d one(2);
  one.push_back(std::vector<double>{1, 2});
  EXPECT_EQ(WC::multiscale_witness_reconstruction(WC::Euclidean_metric(one), 10, 2).complex.number_of_simplices(), 1u);
  try {
    WC::multiscale_reconstruction_of_manifold(WC::Euclidean_metric(one), 0);
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the intrinsic dimension k must be in [1, 27], got 0");
  }
  for(const double share : {0., 1.5}) {
    try {
      WC::multiscale_witness_reconstruction(WC::Euclidean_metric(one), 10, 2, WC::parameters::finest_plateau_fraction(share));
      FAIL();
    } catch(const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "finest_plateau_fraction must be in (0, 1], got " + std::to_string(share));
    }
  }
}
