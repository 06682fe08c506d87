// The weighted witness complex: against its definition by brute force, at
// zero weights against the relaxed witness filtration, and the weight
// assignment removing slivers on a sphere; thickness from edge lengths.
#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/Manifold_samples.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>
#include <CGAL/Simplicial_complex_d/internal/Random_source.h>

#include <gtest/gtest.h>
#include "../common/test_data.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;

namespace {

using Simplices = std::set<std::vector<SC::Vertex_id>>;

// Distance from each landmark to the nearest other one, by brute force.
std::vector<double> spacing(const WC::Euclidean_metric& metric, const std::vector<std::size_t>& L)
{
  std::vector<double> s(L.size(), INFINITY);
  for(std::size_t a = 0; a < L.size(); ++a)
    for(std::size_t b = 0; b < L.size(); ++b)
      if(a != b) s[a] = std::min(s[a], metric.distance(L[a], L[b]));
  return s;
}

} // namespace

// A witness w witnesses the landmarks sigma when the largest power distance
// d(w, v)^2 - omega(v)^2 over sigma is at most the |sigma|-th smallest over
// all landmarks plus nu; the complex is the set of simplices all of whose
// faces are witnessed. Checked by enumerating every subset of 12 landmarks.
TEST(WeightedWitnessComplex, DefinitionByBruteForce)
{
  SC::internal::Random_source random(5);
  SC::Point_cloud_d points(2);
  for(int i = 0; i < 300; ++i) points.push_back(std::vector<double>{random.uniform(-1, 1), random.uniform(-1, 1)});
  const WC::Euclidean_metric metric(points);
  const std::vector<std::size_t> L = WC::furthest_point_sampling(metric, 12).landmarks;
  const std::vector<double> gap = spacing(metric, L);
  std::vector<double> weights;
  for(double g : gap) weights.push_back(random.uniform(0, 0.45) * g);
  for(double nu : {0., 0.02}) {
    const unsigned m = unsigned(L.size()), full = 1u << m;
    std::vector<char> witnessed(full, 0);
    for(std::size_t w = 0; w < points.size(); ++w) {
      std::vector<double> power(m);
      for(unsigned l = 0; l < m; ++l) power[l] = std::pow(metric.distance(w, L[l]), 2) - weights[l] * weights[l];
      std::vector<double> sorted = power;
      std::sort(sorted.begin(), sorted.end());
      for(unsigned mask = 1; mask < full; ++mask) {
        const int size = __builtin_popcount(mask);
        if(size > 3) continue;  // up to dimension k + 1 = 2
        double largest = -INFINITY;
        for(unsigned l = 0; l < m; ++l)
          if(mask >> l & 1) largest = std::max(largest, power[l]);
        if(largest <= sorted[std::size_t(size) - 1] + nu) witnessed[mask] = 1;
      }
    }
    Simplices expected;
    for(unsigned mask = 1; mask < full; ++mask) {
      if(__builtin_popcount(mask) > 3) continue;
      bool all = true;
      for(unsigned face = mask; face && all; face = (face - 1) & mask) all = witnessed[face];
      if(!all) continue;
      std::vector<SC::Vertex_id> s;
      for(unsigned l = 0; l < m; ++l)
        if(mask >> l & 1) s.push_back(SC::Vertex_id(L[l]));
      std::sort(s.begin(), s.end());
      expected.insert(s);
    }
    const Simplices got = mr_test::simplex_set(WC::weighted_witness_complex_of(metric, L, 1, weights, WC::parameters::relaxation(nu)));
    EXPECT_EQ(got, expected) << "nu = " << nu;
    EXPECT_GT(expected.size(), 30u);
  }
}

// Without weights it is the witness filtration of the Guibas-Oudot
// condition on squared distances, cut at the relaxation.
TEST(WeightedWitnessComplex, ZeroWeightsGiveTheRelaxedWitnessComplex)
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(3000, 2, 1., 3);
  const WC::Euclidean_metric metric(sphere);
  const std::vector<std::size_t> L = WC::furthest_point_sampling(metric, 80).landmarks;
  for(double nu : {0., 0.004}) {
    const SC::Abstract_simplicial_complex weighted =
        WC::weighted_witness_complex_of(metric, L, 2, std::vector<double>(L.size(), 0.), WC::parameters::relaxation(nu));
    const SC::Filtration f = WC::witness_filtration(metric, L, 3, nu, WC::Witness_condition::guibas_oudot,
                                                    WC::Relaxation_measure::squared_distance);
    EXPECT_EQ(mr_test::simplex_set(weighted), mr_test::simplex_set(f.sublevel_complex(nu))) << "nu = " << nu;
  }
}

// On 10^4 points of the unit sphere with 300 landmarks and a small
// relaxation, the complex without weights has dozens of slivers; the
// weights, each within its range, remove them all in three passes and
// some in one; the complex returned is the one the weights give.
TEST(WeightedWitnessComplex, WeightsRemoveSlivers)
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(10000, 2, 1., 1);
  const WC::Euclidean_metric metric(sphere);
  const std::vector<std::size_t> L = WC::furthest_point_sampling(metric, 300).landmarks;
  const double relaxation = 0.001, rho = 0.4;  // rho: the default max_relative_weight
  const WC::Weighted_witness_result r = WC::weighted_witness_complex(metric, L, 2, WC::parameters::relaxation(relaxation));
  EXPECT_GE(r.slivers_without_weights, 50u);
  EXPECT_EQ(r.slivers, 0u);
  EXPECT_EQ(r.landmarks_left_with_slivers, 0u);
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(r.complex.number_of_simplices(3), 0u);  // no tetrahedron on a surface
  const std::vector<double> gap = spacing(metric, L);
  ASSERT_EQ(r.weights.size(), L.size());
  std::size_t weighted = 0;
  for(std::size_t l = 0; l < L.size(); ++l) {
    EXPECT_LE(r.weights[l], rho * gap[l] * (1 + 1e-12));
    weighted += r.weights[l] > 0;
  }
  EXPECT_GT(weighted, L.size() / 2);
  EXPECT_EQ(mr_test::simplex_set(r.complex), mr_test::simplex_set(WC::weighted_witness_complex_of(metric, L, 2, r.weights, WC::parameters::relaxation(relaxation))));

  const auto one_pass = WC::parameters::relaxation(relaxation).number_of_passes(1);
  const WC::Weighted_witness_result one = WC::weighted_witness_complex(metric, L, 2, one_pass);
  EXPECT_EQ(one.slivers_without_weights, r.slivers_without_weights);
  EXPECT_LT(one.slivers, one.slivers_without_weights / 4);
  // The same input gives the same weights.
  EXPECT_EQ(WC::weighted_witness_complex(metric, L, 2, one_pass).weights, one.weights);
}

// Only distances are used: a distance matrix gives the same weights and complex.
TEST(WeightedWitnessComplex, DistanceMatrixGivesTheSameResult)
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(600, 2, 1., 4);
  const WC::Euclidean_metric metric(sphere);
  std::vector<double> matrix(sphere.size() * sphere.size());
  for(std::size_t a = 0; a < sphere.size(); ++a)
    for(std::size_t b = 0; b < sphere.size(); ++b) matrix[a * sphere.size() + b] = metric.distance(a, b);
  const std::vector<std::size_t> L = WC::furthest_point_sampling(metric, 40).landmarks;
  const auto o = WC::parameters::relaxation(0.01);
  const WC::Weighted_witness_result e = WC::weighted_witness_complex(metric, L, 2, o);
  const WC::Weighted_witness_result d = WC::weighted_witness_complex(WC::Distance_matrix_metric(matrix), L, 2, o);
  EXPECT_EQ(e.weights, d.weights);
  EXPECT_EQ(mr_test::simplex_set(e.complex), mr_test::simplex_set(d.complex));
  EXPECT_GT(e.slivers_without_weights, 0u);
}

TEST(WeightedWitnessComplex, BadSettingsAndCallback)
{
  const SC::Point_cloud_d circle = SC::sample_circle(500, 1., 2);
  const WC::Euclidean_metric metric(circle);
  const std::vector<std::size_t> L = WC::furthest_point_sampling(metric, 30).landmarks;
  auto message = [&](const auto& np, int k, std::vector<std::size_t> landmarks) {
    try {
      WC::weighted_witness_complex(metric, landmarks, k, np);
    } catch(const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(WC::parameters::default_values(), 0, L), "the intrinsic dimension must be at least 1, got 0");
  EXPECT_EQ(message(WC::parameters::max_relative_weight(0.5), 1, L), "the relative weight must be in [0, 1/2), got 0.500000");
  EXPECT_EQ(message(WC::parameters::sliver_bound(1.5), 1, L), "the sliver bound must be in [0, 1], got 1.500000");
  EXPECT_EQ(message(WC::parameters::number_of_passes(-1), 1, L), "number_of_passes must be at least 0, got -1");
  EXPECT_EQ(message(WC::parameters::relaxation(-1.), 1, L), "the relaxation must be at least 0, got -1.000000");
  EXPECT_EQ(message(WC::parameters::default_values(), 1, {3, 500}), "landmark 500 is not a point");
  try {
    WC::weighted_witness_complex_of(metric, L, 1, {0.1});
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "there must be one weight per landmark: 1 weights for 30 landmarks");
  }

  std::size_t calls = 0;
  const SC::Progress_callback callback = [&](const SC::Progress& p) {
    ++calls;
    EXPECT_STREQ(p.phase, "weights");
    EXPECT_EQ(p.total, 90u);  // 3 passes over 30 landmarks
    return p.done < 45;
  };
  const WC::Weighted_witness_result r = WC::weighted_witness_complex(metric, L, 1, WC::parameters::callback(callback));
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(calls, 45u);  // every landmark is a percent of 90 steps or more
  EXPECT_EQ(r.weights.size(), L.size());
}

// Thickness from edge lengths equals the thickness from coordinates, is 1
// for the regular triangle and 0 for a flat one.
TEST(SimplexThickness, FromDistancesEqualsFromCoordinates)
{
  SC::internal::Random_source random(8);
  SC::Point_cloud_d points(5);
  for(int i = 0; i < 5; ++i) {
    std::vector<double> p(5);
    for(double& x : p) x = random.uniform(0, 1);
    points.push_back(p);
  }
  const WC::Euclidean_metric metric(points);
  for(std::size_t j = 1; j <= 4; ++j) {
    std::vector<std::size_t> ids;
    for(std::size_t i = 0; i <= j; ++i) ids.push_back(i);
    const double t = SC::thickness_from_distances(j, [&](std::size_t a, std::size_t b) { return metric.distance(a, b); });
    EXPECT_NEAR(t, SC::simplex_shape(points, ids.begin(), ids.end()).thickness, 1e-12) << "j = " << j;
  }
  EXPECT_NEAR(SC::thickness_from_distances(2, [](std::size_t, std::size_t) { return 2.; }), 1., 1e-12);
  const double flat[3][3] = {{0, 1, 2}, {1, 0, 1}, {2, 1, 0}};
  EXPECT_EQ(SC::thickness_from_distances(2, [&](std::size_t a, std::size_t b) { return flat[a][b]; }), 0.);
}
