// Witnesses added on a sample's tangent planes (tangent_plane_witnesses())
// and landmarks kept among the sample's points (landmark_candidates): the
// layout, the placement, the default count, the errors, and a thin torus
// whose plateau they turn from the solid torus's into the torus's.
#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/Manifold_samples.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;
using Betti = std::vector<std::size_t>;

namespace {

double distance(const double* a, const double* b, std::size_t D)
{
  double s = 0;
  for(std::size_t c = 0; c < D; ++c) s += (a[c] - b[c]) * (a[c] - b[c]);
  return std::sqrt(s);
}

} // namespace

TEST(TangentPlaneWitnesses, TheSampleFirstThenOneBlockPerWitnessNearTheirSourceAndTheManifold)
{
  const std::size_t n = 800, per_point = 3;
  const SC::Point_cloud_d sphere = SC::sample_sphere(n, 2, 1., 5);
  const SC::Point_cloud_d w = WC::tangent_plane_witnesses(sphere, 2, per_point);
  ASSERT_EQ(w.size(), n * (per_point + 1));
  ASSERT_EQ(w.dimension(), 3u);
  for(std::size_t i = 0; i < n; ++i) EXPECT_EQ(distance(w.point(i), sphere.point(i), 3), 0.) << i;
  // Spacing of 800 points on the unit sphere: about sqrt(4 pi / 800) = 0.125;
  // a witness lies within half a mean 6-neighbor distance of its source.
  double farthest_from_source = 0, farthest_from_sphere = 0;
  for(std::size_t a = n; a < w.size(); ++a) {
    const std::size_t source = a % n;
    farthest_from_source = std::max(farthest_from_source, distance(w.point(a), sphere.point(source), 3));
    const double origin[3] = {0, 0, 0};
    farthest_from_sphere = std::max(farthest_from_sphere, std::abs(distance(w.point(a), origin, 3) - 1.));
  }
  EXPECT_GT(farthest_from_source, 0.02);
  EXPECT_LT(farthest_from_source, 0.15);
  // On the tangent plane at distance t the sphere is t^2 / 2 away: at most about 0.01.
  EXPECT_LT(farthest_from_sphere, 0.015);
}

TEST(TangentPlaneWitnesses, ThreadsAndRunsGiveTheSamePoints)
{
  const SC::Point_cloud_d torus = SC::sample_torus_of_revolution(1500, 1., 0.3, 3);
  const SC::Point_cloud_d a = WC::tangent_plane_witnesses(torus, 2, 4);
  const SC::Point_cloud_d b = WC::tangent_plane_witnesses(torus, 2, 4);
  ASSERT_EQ(a.size(), b.size());
  for(std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(distance(a.point(i), b.point(i), 3), 0.) << i;
#ifdef CGAL_LINKED_WITH_TBB
  const SC::Point_cloud_d p = WC::tangent_plane_witnesses<CGAL::Parallel_tag>(torus, 2, 4);
  for(std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(distance(a.point(i), p.point(i), 3), 0.) << i;
#endif
  const SC::Point_cloud_d other_seed = WC::tangent_plane_witnesses(torus, 2, 4, 1);
  EXPECT_GT(distance(a.point(1500), other_seed.point(1500), 3), 0.);
  EXPECT_EQ(WC::tangent_plane_witnesses(torus, 2, 0).size(), 1500u);
}

TEST(TangentPlaneWitnesses, DefaultCountGivesAHundredWitnessesPerLandmarkAtMostTenTimesTheSample)
{
  EXPECT_EQ(WC::default_tangent_plane_witnesses_per_point(10000, 1000), 9u);
  EXPECT_EQ(WC::default_tangent_plane_witnesses_per_point(2646, 200), 7u);  // 8 a point: 21168 >= 20000
  EXPECT_EQ(WC::default_tangent_plane_witnesses_per_point(100000, 1000), 0u);
  EXPECT_EQ(WC::default_tangent_plane_witnesses_per_point(1000, 1000), 9u);
  EXPECT_EQ(WC::default_tangent_plane_witnesses_per_point(0, 1000), 0u);
}

TEST(TangentPlaneWitnesses, ErrorsSayWhatIsWrong)
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(100, 2, 1., 1);
  try {
    WC::tangent_plane_witnesses(sphere, 3, 2);
    FAIL() << "no exception";
  } catch(const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "tangent-plane witnesses need 1 <= k < D, got k = 3 in R^3");
  }
  const WC::Euclidean_metric metric(sphere);
  try {
    WC::multiscale_witness_reconstruction(metric, 10, 3, WC::parameters::landmark_candidates(0));
    FAIL() << "no exception";
  } catch(const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "landmark_candidates must be at least 1, got 0");
  }
}

TEST(LandmarkCandidates, LandmarksAreSamplePointsAndAllOfThemCanBe)
{
  const std::size_t n = 400;
  const SC::Point_cloud_d sample = SC::sample_sphere(n, 2, 1., 9);
  const SC::Point_cloud_d w = WC::tangent_plane_witnesses(sample, 2, 5);
  const WC::Euclidean_metric metric(w);
  // More landmarks asked than the sample has: every sample point, once, and no other.
  const WC::Multiscale_result r =
      WC::multiscale_reconstruction_of_manifold(metric, 2, w.size(), WC::parameters::growth(0.05).landmark_candidates(n));
  EXPECT_EQ(r.landmarks.size(), n);
  EXPECT_EQ(r.landmarks.front(), 0u);
  const std::set<std::size_t> distinct(r.landmarks.begin(), r.landmarks.end());
  EXPECT_EQ(distinct.size(), n);
  EXPECT_LT(*distinct.rbegin(), n);
  // The plateau ends before the last step, or no warning says that more landmarks could lengthen it (there are none).
  EXPECT_EQ(r.steps.back().landmarks, n);
  for(const std::string& s : r.warnings) EXPECT_EQ(s.find("more landmarks could"), std::string::npos) << s;
}

TEST(LandmarkCandidates, AddedWitnessesTurnAThinTorusFromTheSolidTorusIntoTheTorus)
{
  // A torus of revolution with a tube of radius 0.25 (3000 points, at most
  // 300 landmarks): witnessed by its points alone, the finer landmark sets
  // lose triangles and the plateau is the solid torus's 1 1 0 (the torus is
  // the runner-up); with 9 witnesses a point on its tangent planes, the torus.
  const std::size_t n = 3000, landmarks = 300;
  const SC::Point_cloud_d torus = SC::sample_torus_of_revolution(n, 1., 0.25, 7);
  const auto o = WC::parameters::growth(0.02).landmark_candidates(n);
  const WC::Euclidean_metric alone(torus);
  const WC::Multiscale_result without = WC::multiscale_reconstruction_of_manifold(alone, 2, landmarks, o);
  EXPECT_EQ(without.plateau.betti_numbers, (Betti{1, 1, 0}));
  ASSERT_EQ(WC::default_tangent_plane_witnesses_per_point(n, landmarks), 9u);
  const SC::Point_cloud_d w = WC::tangent_plane_witnesses(torus, 2, 9);
  const WC::Euclidean_metric added(w);
  const WC::Multiscale_result with = WC::multiscale_reconstruction_of_manifold(added, 2, landmarks, o);
  EXPECT_EQ(with.plateau.betti_numbers, (Betti{1, 2, 1}));
  EXPECT_EQ(with.runner_up.betti_numbers, (Betti{1, 1, 0}));
  for(std::size_t l : with.landmarks) ASSERT_LT(l, n);
}
