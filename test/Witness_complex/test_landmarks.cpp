// Landmark selection: furthest-point sampling against its definition by
// brute force, the same sequence from the Euclidean model and from a
// distance matrix, epsilon-nets, seeded random landmarks, bad input.
#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/Manifold_samples.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;

namespace {

template <class Metric>
double distance_to_set(const Metric& m, std::size_t i, const std::vector<std::size_t>& set, std::size_t count)
{
  double d = std::numeric_limits<double>::infinity();
  for(std::size_t j = 0; j < count; ++j) d = std::min(d, m.distance(i, set[j]));
  return d;
}

} // namespace

TEST(Landmarks, FurthestPointSamplingByBruteForce)
{
  const SC::Point_cloud_d torus = SC::sample_torus_of_revolution(600, 2., 0.7, 3);
  const WC::Euclidean_metric metric(torus);
  const WC::Landmark_sequence s = WC::furthest_point_sampling(metric, 80, 5);
  ASSERT_EQ(s.landmarks.size(), 80u);
  EXPECT_EQ(s.landmarks[0], 5u);
  EXPECT_TRUE(std::isinf(s.insertion_radii[0]));
  for(std::size_t l = 1; l < s.landmarks.size(); ++l) {
    // The farthest point from the landmarks before it, the smallest index among ties.
    double best = -1;
    std::size_t arg = 0;
    for(std::size_t i = 0; i < torus.size(); ++i) {
      const double d = distance_to_set(metric, i, s.landmarks, l);
      if(d > best) { best = d; arg = i; }
    }
    ASSERT_EQ(s.landmarks[l], arg) << "landmark " << l;
    ASSERT_DOUBLE_EQ(s.insertion_radii[l], best);
    ASSERT_LE(s.insertion_radii[l], s.insertion_radii[l - 1]);
  }
}

TEST(Landmarks, DistanceMatrixGivesTheEuclideanSequence)
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(300, 2, 1., 8);
  const WC::Euclidean_metric euclidean(sphere);
  std::vector<double> matrix(300 * 300);
  for(std::size_t i = 0; i < 300; ++i)
    for(std::size_t j = 0; j < 300; ++j) matrix[i * 300 + j] = euclidean.distance(i, j);
  const WC::Distance_matrix_metric from_matrix(matrix);
  const WC::Landmark_sequence a = WC::furthest_point_sampling(euclidean, 50), b = WC::furthest_point_sampling(from_matrix, 50);
  EXPECT_EQ(a.landmarks, b.landmarks);
  EXPECT_EQ(a.insertion_radii, b.insertion_radii);
  // A functor of the squared distance orders the same way: the same landmarks,
  // once it says it has no triangle inequality to prune with.
  auto squared = [&](std::size_t i, std::size_t j) { return std::pow(euclidean.distance(i, j), 2); };
  const WC::Distance_function_metric<decltype(squared)> by_function(300, squared, false);
  EXPECT_EQ(WC::furthest_point_sampling(by_function, 50).landmarks, a.landmarks);
}

TEST(Landmarks, EpsilonNetIsSparseAndCovering)
{
  const SC::Point_cloud_d circle = SC::sample_circle(2000, 1., 4);
  const WC::Euclidean_metric metric(circle);
  const double eps = 0.05;
  const WC::Landmark_sequence net = WC::epsilon_net_landmarks(metric, eps);
  ASSERT_GT(net.landmarks.size(), 60u);  // a circle of length 2 pi needs more than pi / eps
  for(std::size_t a = 0; a < net.landmarks.size(); ++a)
    for(std::size_t b = a + 1; b < net.landmarks.size(); ++b)
      ASSERT_GT(metric.distance(net.landmarks[a], net.landmarks[b]), eps);
  for(std::size_t i = 0; i < circle.size(); ++i)
    ASSERT_LE(distance_to_set(metric, i, net.landmarks, net.landmarks.size()), eps);
}

TEST(Landmarks, RandomLandmarksAreSeededAndDistinct)
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(500, 2, 1., 1);
  const WC::Euclidean_metric metric(sphere);
  const WC::Landmark_sequence a = WC::random_landmarks(metric, 100, 42), b = WC::random_landmarks(metric, 100, 42);
  EXPECT_EQ(a.landmarks, b.landmarks);
  EXPECT_NE(a.landmarks, WC::random_landmarks(metric, 100, 43).landmarks);
  std::vector<std::size_t> sorted = a.landmarks;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::unique(sorted.begin(), sorted.end()), sorted.end());
  EXPECT_EQ(WC::random_landmarks(metric, 1000, 1).landmarks.size(), 500u);
}

TEST(Landmarks, BadInput)
{
  auto message = [](auto&& make) -> std::string {
    try {
      make();
    } catch(const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  EXPECT_EQ(message([] { WC::Distance_matrix_metric m(std::vector<double>(5, 0.)); }),
            "a distance matrix needs n * n entries, got 5");
  EXPECT_EQ(message([] { WC::Distance_matrix_metric m({0, 1, 2, 0}); }),
            "distance (0, 1) differs from distance (1, 0): the matrix is not symmetric");
  EXPECT_EQ(message([] { WC::Distance_matrix_metric m({0, -1, -1, 0}); }),
            "distance (0, 1) is not a finite non-negative number");
  EXPECT_EQ(message([] { WC::Distance_matrix_metric m({1, 0, 0, 0}); }), "distance (0, 0) is not 0");
  const SC::Point_cloud_d none(3);
  EXPECT_EQ(message([&] { WC::furthest_point_sampling(WC::Euclidean_metric(none), 3); }),
            "furthest-point sampling needs at least one point");
  const SC::Point_cloud_d two = SC::sample_circle(2, 1., 1);
  EXPECT_EQ(message([&] { WC::furthest_point_sampling(WC::Euclidean_metric(two), 3, 7); }),
            "the first landmark 7 is not a point (there are 2)");
  EXPECT_EQ(message([&] { WC::epsilon_net_landmarks(WC::Euclidean_metric(two), 0.); }),
            "epsilon must be positive, got 0.000000");
  // Identical points: sampling stops when every point is a landmark's copy.
  SC::Point_cloud_d same(2);
  for(int i = 0; i < 4; ++i) same.push_back(std::vector<double>{1., 2.});
  EXPECT_EQ(WC::furthest_point_sampling(WC::Euclidean_metric(same), 4).landmarks.size(), 1u);
}

// With the triangle inequality, far cells are skipped: furthest-point
// sampling evaluates far fewer distances than points times landmarks, and
// gives the sequence of the metric that does not prune.
TEST(Landmarks, PruningSavesDistancesAndChangesNothing)
{
  const SC::Point_cloud_d torus = SC::sample_torus_of_revolution(20000, 2., 0.7, 9);
  const WC::Euclidean_metric metric(torus);
  WC::Nearest_landmark_table<WC::Euclidean_metric> table(metric, 1);
  const WC::Landmark_sequence s = WC::furthest_point_sampling(metric, 500);
  for(std::size_t l : s.landmarks) table.insert(l);
  EXPECT_LT(table.distance_evaluations(), torus.size() * 500 / 10);
  auto plain = [&](std::size_t i, std::size_t j) { return metric.distance(i, j); };
  const WC::Distance_function_metric<decltype(plain)> without(torus.size(), plain, false);
  const WC::Landmark_sequence t = WC::furthest_point_sampling(without, 500);
  EXPECT_EQ(s.landmarks, t.landmarks);
  EXPECT_EQ(s.insertion_radii, t.insertion_radii);
}
