// Inconsistency removal: the strategies on samples whose stars disagree,
// determinism, parallel against sequential, cancellation, sparsification
// and quality measures. (Its building blocks: test_removal_building_blocks.cpp.)
#include <CGAL/Tangential_complex_reconstruction.h>

#include <CGAL/Simplicial_complex_d.h>
#include <CGAL/Simplicial_complex_d/Local_pca_smoothing.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>
#include <CGAL/Simplicial_complex_d/Sparse_sample.h>
#include <CGAL/Simplicial_complex_d/internal/Random_source.h>

#include <gtest/gtest.h>

#include "../common/sanitizers.h"
#include "../common/test_data.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;
using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;
using Betti = std::vector<std::size_t>;
using Strategy = TC::Inconsistency_removal_strategy;

namespace {


template <class Concurrency = CGAL::Parallel_tag, class NP = CGAL::parameters::Default_named_parameters>
TC::Tangential_complex<Kernel, Concurrency> removed(const SC::Point_cloud_d& points, int k,
                                                    const NP& np = CGAL::parameters::default_values())
{
  TC::Tangential_complex<Kernel, Concurrency> tc(points, k);
  tc.compute_tangential_complex();
  tc.remove_inconsistencies(np);
  return tc;
}

template <class Tc>
void expect_manifold(const Tc& tc, int k, const Betti& betti, const std::string& what)
{
  EXPECT_EQ(tc.number_of_inconsistent_simplices(), 0u) << what;
  SC::Manifold_report r = SC::manifold_report(tc.complex(), k);
  EXPECT_TRUE(r.is_manifold()) << what << ": " << r.pseudomanifold.reason << r.combinatorial_manifold.reason;
  EXPECT_EQ(r.betti_numbers, betti) << what;
}

std::vector<std::vector<std::vector<SC::Vertex_id>>> all_stars(const TC::Tangential_complex<Kernel, CGAL::Parallel_tag>& a)
{
  std::vector<std::vector<std::vector<SC::Vertex_id>>> s;
  for(std::size_t i = 0; i < a.number_of_points(); ++i) s.push_back(a.star(i));
  return s;
}

} // namespace

TEST(InconsistencyRemoval, ManifoldsWithTheRightBettiNumbers)
{
  // Uniform random points of the flat torus: 60 inconsistent simplices before removal.
  SC::Point_cloud_d flat_torus = SC::sample_flat_torus(10000, 2, 1., 1);
  auto torus = removed(flat_torus, 2);
  EXPECT_GT(torus.statistics().initial_inconsistent_simplices, 0u);
  expect_manifold(torus, 2, Betti{1, 2, 1}, "flat torus, 10^4 random points");
  expect_manifold(removed(mr_test::read_gudhi("sphere3D_2646.off"), 2), 2, Betti{1, 0, 1}, "sphere3D_2646");
  // A grid-like Klein bottle in R^5: weights alone stall on its exact
  // degeneracies, the repair (or, without it, moves) finishes.
  auto klein = removed(mr_test::read_gudhi("Kl.off"), 2);
  EXPECT_GT(klein.statistics().initial_inconsistent_simplices, 1000u);
  auto moved_klein = removed(mr_test::read_gudhi("Kl.off"), 2, TC::parameters::repair_inconsistencies(false));
  expect_manifold(moved_klein, 2, Betti{1, 2, 1}, "Kl.off, without repair");
  EXPECT_EQ(moved_klein.statistics().repair_regions, 0u);
  expect_manifold(klein, 2, Betti{1, 2, 1}, "Kl.off");
  expect_manifold(removed(mr_test::read_gudhi("tore3D_1307.off"), 2), 2, Betti{1, 2, 1}, "tore3D_1307");
  // The scanned bunny: the stars disagree over its ears, and the region
  // there is filled only when retriangulated (the last try of the repair,
  // only for a manifold said to be closed).
  auto bunny = removed(mr_test::read_gudhi("bunny_5000.off"), 2, TC::parameters::closed_manifold(true));
  expect_manifold(bunny, 2, Betti{1, 0, 1}, "bunny_5000");
  // Every point is a vertex, some put back by subdividing a simplex they project into.
  EXPECT_EQ(bunny.complex().number_of_vertices(), 5000u);
  EXPECT_EQ(bunny.statistics().repair_left_out_vertices, 0u);
  EXPECT_GT(bunny.statistics().repair_reinserted_vertices, 0u);
  EXPECT_EQ(bunny.statistics().repaired_regions, bunny.statistics().repair_regions);
  expect_manifold(removed(mr_test::read_gudhi("S3_in_R4_2k_uniform.off"), 3), 3, Betti{1, 0, 0, 1}, "S3_in_R4_2k_uniform");
}

TEST(InconsistencyRemoval, KleinBottleInR5FromSharedData)
{
  const std::string klein5 = std::string(MR_SHARED_DATA_DIR) + "/gudhi/KleinBottle5D.off";
  if(!std::ifstream(klein5)) GTEST_SKIP() << klein5 << " is missing (the shared data beside the project)";
  expect_manifold(removed(mr_test::read_points(klein5), 2), 2, Betti{1, 2, 1}, "KleinBottle5D");
}

TEST(InconsistencyRemoval, ConfigurationsBeforeRemoval)
{
  // The inconsistent configurations are counted independently of the simplices.
  TC::Tangential_complex<Kernel, CGAL::Parallel_tag> klein(mr_test::read_gudhi("Kl.off"), 2);
  klein.compute_tangential_complex();
  EXPECT_GT(klein.number_of_inconsistent_configurations(), 0u);
}

TEST(InconsistencyRemoval, RepairWhereWeightsAndMovesFail)
{
  MR_SKIP_UNDER_SANITIZERS("8 minutes there; the repair is run under them by the smaller tests");
  // SO(3) as 3 x 3 matrices in R^9 and 2 x 10^4 random points of the flat
  // 3-torus in R^6: coarse samples, whose stars weights and moves leave
  // inconsistent (GUDHI's perturbation too). The repair fills the regions.
  auto so3 = removed(mr_test::read_gudhi("SO3_10000.off"), 3);
  expect_manifold(so3, 3, Betti{1, 1, 1, 1}, "SO3_10000");
  const TC::Statistics& s = so3.statistics();
  EXPECT_GT(s.inconsistent_simplices_before_repair, 100u);
  EXPECT_GT(s.repair_regions, 10u);
  EXPECT_EQ(s.repaired_regions, s.repair_regions);
  EXPECT_GT(s.repair_removed_simplices, 0u);
  // The repair changes only the stars around the inconsistent regions.
  auto one_round = removed(mr_test::read_gudhi("SO3_10000.off"), 3, TC::parameters::number_of_iterations(std::size_t(1))
                                                                  .repair_inconsistencies(false));
  EXPECT_GT(one_round.number_of_inconsistent_simplices(), 100u);
  EXPECT_FALSE(SC::manifold_report(one_round.complex(), 3).is_manifold());
  auto repaired = removed(mr_test::read_gudhi("SO3_10000.off"), 3, TC::parameters::number_of_iterations(std::size_t(1)));
  expect_manifold(repaired, 3, Betti{1, 1, 1, 1}, "SO3_10000, one round");
  std::size_t changed = 0;
  for(std::size_t i = 0; i < one_round.number_of_points(); ++i) changed += repaired.star(i) != one_round.star(i);
  EXPECT_GT(changed, 0u);
  EXPECT_LT(changed, one_round.number_of_points() / 5);

  auto torus = removed(SC::sample_flat_torus(20000, 3, 1., 2), 3);
  expect_manifold(torus, 3, Betti{1, 3, 3, 1}, "flat 3-torus in R^6, 2 x 10^4 random points");
  EXPECT_GT(torus.statistics().inconsistent_simplices_before_repair, 1000u);
}

// The time limit holds whatever the size of a round: on 8000 points of the
// flat 3-torus a round of weights recomputes about 8000 stars (two seconds
// here), and a limit of one second cuts the first one short. It
// is undone: every star and weight is as before the removal. With the
// repair, the rounds stop at four fifths of the limit and the repair at it.
TEST(InconsistencyRemoval, TimeLimitCutsALongRound)
{
  const SC::Point_cloud_d points = SC::sample_flat_torus(8000, 3, 1., 1);
  TC::Tangential_complex<Kernel, CGAL::Parallel_tag> tc(points, 3);
  tc.compute_tangential_complex();
  ASSERT_GT(tc.number_of_inconsistent_simplices(), 5000u);
  std::vector<std::vector<TC::Tangential_complex<Kernel, CGAL::Parallel_tag>::Simplex>> stars;
  for(std::size_t i = 0; i < tc.number_of_points(); ++i) stars.push_back(tc.star(i));
  const std::size_t before = tc.number_of_inconsistent_simplices();
  const double limit = 0.25;  // a round takes about 0.4 s here: the rounds stop at 0.2 s
  tc.remove_inconsistencies(TC::parameters::maximum_running_time(limit).repair_inconsistencies(false));
  const TC::Statistics& s = tc.statistics();
  EXPECT_TRUE(s.removal_time_limit_reached);
  EXPECT_TRUE(s.removal_round_undone);
  EXPECT_EQ(s.removal_rounds, 0u);
  EXPECT_EQ(tc.number_of_inconsistent_simplices(), before);
  std::size_t changed_stars = 0, weighted = 0;
  for(std::size_t i = 0; i < tc.number_of_points(); ++i) {
    changed_stars += tc.star(i) != stars[i];
    weighted += tc.squared_weight(i) != 0;
  }
  EXPECT_EQ(changed_stars, 0u);
  EXPECT_EQ(weighted, 0u);
#ifndef MR_UNDER_SANITIZERS  // a deadline there is the instrumented code's, not the algorithm's
  EXPECT_LE(s.removal_seconds, 1.1 * limit);
  const double first = s.removal_seconds;
  tc.remove_inconsistencies(TC::parameters::maximum_running_time(limit));
  EXPECT_TRUE(tc.statistics().removal_time_limit_reached);
  EXPECT_LE(tc.statistics().removal_seconds - first, 1.1 * limit);  // the statistics add up the removals
#endif
}

TEST(InconsistencyRemoval, NoisySamplesAfterSmoothing)
{
  // Gaussian noise of 1% of the radius: an inconsistent simplex at nearly
  // every point; two passes of local PCA smoothing first, then removal.
  const SC::Point_cloud_d sphere = SC::add_gaussian_noise(SC::sample_sphere(10000, 2, 1., 3), 0.01, 4);
  const SC::Point_cloud_d torus = SC::add_gaussian_noise(SC::sample_flat_torus(10000, 2, 1., 5), 0.01, 6);
  TC::Tangential_complex<Kernel, CGAL::Parallel_tag> raw(sphere, 2);
  raw.compute_tangential_complex();
  EXPECT_GT(raw.number_of_inconsistent_simplices(), 10000u);
  // The report says the sample looks noisy, with its measured spread.
  EXPECT_GT(raw.statistics().normal_spread, TC::Statistics::noisy_spread);
  ASSERT_FALSE(raw.statistics().warnings.empty());
  EXPECT_EQ(raw.statistics().warnings.front().rfind("the sample looks noisy: its points spread across the manifold by 0.", 0), 0u)
    << raw.statistics().warnings.front();
  // A time limit holds for the repair too: it stops, and counts the regions it did not try.
  raw.remove_inconsistencies(TC::parameters::maximum_running_time(0.01));
  EXPECT_TRUE(raw.statistics().removal_time_limit_reached);
  const std::size_t untried = raw.statistics().repair_untried_regions;
  EXPECT_GT(untried, 10u);
  const std::string sentence = "the inconsistency removal stopped at its time limit, " + std::to_string(untried) +
                               " inconsistent regions were not tried by the repair";
  EXPECT_NE(std::find(raw.statistics().warnings.begin(), raw.statistics().warnings.end(), sentence),
            raw.statistics().warnings.end());
  const SC::Point_cloud_d smoothed = SC::smooth_by_local_pca(sphere, 2);
  double worst = 0;  // distance to the unit sphere, after
  for(std::size_t i = 0; i < smoothed.size(); ++i)
    worst = std::max(worst, std::abs(Eigen::Map<const Eigen::Vector3d>(smoothed.point(i)).norm() - 1));
  EXPECT_LT(worst, 0.02);
  expect_manifold(removed(smoothed, 2), 2, Betti{1, 0, 1}, "noisy sphere, smoothed");
  expect_manifold(removed(SC::smooth_by_local_pca(torus, 2), 2), 2, Betti{1, 2, 1}, "noisy flat torus, smoothed");
  try {
    SC::smooth_by_local_pca(sphere, 3);
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "smoothing needs 1 <= k < D, got k = 3 in R^3");
  }
}

TEST(InconsistencyRemoval, AutomaticSmoothing)
{
  // Noise: one pass removes nearly all inconsistencies and is kept.
  const SC::Point_cloud_d noisy = SC::add_gaussian_noise(SC::sample_sphere(5000, 2, 1., 11), 0.01, 12);
  const TC::Smoothing_choice smoothed = TC::smooth_if_noisy(noisy, 2);
  EXPECT_TRUE(smoothed.tried());
  EXPECT_EQ(smoothed.passes, 1);
  ASSERT_EQ(smoothed.normal_spreads.size(), 2u);
  EXPECT_GT(smoothed.normal_spreads[0], 0.1);
  EXPECT_LT(smoothed.normal_spreads[1], TC::Statistics::noisy_spread);
  ASSERT_EQ(smoothed.inconsistent_simplices.size(), 2u);
  EXPECT_GT(smoothed.inconsistent_simplices[0], 5000u);
  EXPECT_LT(smoothed.inconsistent_simplices[1] * 20, smoothed.inconsistent_simplices[0]);
  expect_manifold(removed(smoothed.points, 2), 2, Betti{1, 0, 1}, "noisy sphere, smoothed automatically");

  // A noisy circle in R^10 (noise in all 9 normal directions) needs two passes.
  const SC::Point_cloud_d circle =
    SC::add_gaussian_noise(SC::random_isometric_embedding(SC::sample_circle(1000, 1., 13), 10, 14), 0.01, 15);
  const TC::Smoothing_choice two = TC::smooth_if_noisy(circle, 1);
  EXPECT_EQ(two.passes, 2);
  expect_manifold(removed(two.points, 1), 1, Betti{1, 1}, "noisy circle in R^10, smoothed automatically");

  // A clean sample is left as it is, and nothing is tried.
  const SC::Point_cloud_d clean = SC::sample_sphere(5000, 2, 1., 16);
  const TC::Smoothing_choice none = TC::smooth_if_noisy(clean, 2);
  EXPECT_FALSE(none.tried());
  EXPECT_EQ(none.passes, 0);
  EXPECT_TRUE(none.inconsistent_simplices.empty());
  EXPECT_EQ(none.points.size(), clean.size());
  EXPECT_TRUE(std::equal(clean.point(0), clean.point(0) + 3, none.points.point(0)));

  // A flat ellipsoid, clean but too thin for its sample: the rim makes the
  // spread look noisy, and smoothing merges the two sheets; it is refused.
  SC::Point_cloud_d flat = SC::sample_sphere(5000, 2, 1., 17);
  for(std::size_t i = 0; i < flat.size(); ++i) flat.point_data(i)[2] *= 0.08;
  const TC::Smoothing_choice refused = TC::smooth_if_noisy(flat, 2);
  EXPECT_TRUE(refused.tried());
  EXPECT_EQ(refused.passes, 0);
  EXPECT_GT(refused.normal_spreads[0], TC::Statistics::noisy_spread);
  ASSERT_EQ(refused.inconsistent_simplices.size(), 2u);
  EXPECT_GT(refused.inconsistent_simplices[1], refused.inconsistent_simplices[0]);
  EXPECT_TRUE(std::equal(flat.point(7), flat.point(7) + 3, refused.points.point(7)));
}

TEST(InconsistencyRemoval, EveryStrategyOnTheSphere)
{
  const SC::Point_cloud_d sphere = mr_test::read_gudhi("sphere3D_2646.off");
  for(Strategy s : {Strategy::automatic, Strategy::skyline_weights, Strategy::perturb_weights, Strategy::perturb_positions}) {
    auto tc = removed(sphere, 2, TC::parameters::inconsistency_removal_strategy(s));
    expect_manifold(tc, 2, Betti{1, 0, 1}, TC::strategy_name(s));
    EXPECT_EQ(tc.points().coordinates() == sphere.coordinates(), s != Strategy::perturb_positions) << TC::strategy_name(s);
  }
}

TEST(InconsistencyRemoval, MovesStayWithinTheirBound)
{
  const SC::Point_cloud_d sphere = mr_test::read_gudhi("sphere3D_2646.off");
  const double omega = 0.2;
  auto tc = removed(sphere, 2, TC::parameters::inconsistency_removal_strategy(Strategy::perturb_positions)
                                 .max_relative_weight(omega));
  SC::Neighbor_search_d search(sphere);
  std::size_t moved = 0;
  for(std::size_t i = 0; i < sphere.size(); ++i) {
    double d2 = 0;
    for(std::size_t c = 0; c < 3; ++c) d2 += std::pow(tc.points().coordinate(i, c) - sphere.coordinate(i, c), 2);
    moved += d2 > 0;
    EXPECT_LE(std::sqrt(d2), omega * std::sqrt(search.nearest_neighbors(i, 1).front().squared_distance) * (1 + 1e-12));
  }
  EXPECT_GT(moved, 0u);
  EXPECT_GT(tc.quality().max_distance_to_complex, 0.);
}

TEST(InconsistencyRemoval, DeterministicAndParallelEqualsSequential)
{
  const SC::Point_cloud_d klein = mr_test::read_gudhi("Kl.off");
  for(bool repair : {false, true}) {
    auto np = TC::parameters::random_seed(7u).number_of_iterations(std::size_t(12)).repair_inconsistencies(repair);
    auto a = removed<CGAL::Parallel_tag>(klein, 2, np);
    auto b = removed<CGAL::Parallel_tag>(klein, 2, np);
    auto c = removed<CGAL::Sequential_tag>(klein, 2, np);
    ASSERT_GT(a.statistics().removal_rounds, repair ? 0u : 2u);
    EXPECT_EQ(a.statistics().repair_regions > 0, repair);
    EXPECT_EQ(all_stars(a), all_stars(b));
    EXPECT_EQ(a.points().coordinates(), c.points().coordinates());
    for(std::size_t i = 0; i < a.number_of_points(); ++i) {
      ASSERT_EQ(a.star(i), c.star(i)) << "star " << i;
      ASSERT_EQ(a.squared_weight(i), c.squared_weight(i)) << "weight " << i;
    }
  }
}

TEST(InconsistencyRemoval, CancellationLeavesTheObjectAsItWas)
{
  TC::Tangential_complex<Kernel, CGAL::Parallel_tag> tc(mr_test::read_gudhi("Kl.off"), 2);
  tc.compute_tangential_complex();
  const std::size_t before = tc.number_of_inconsistent_simplices();
  const auto star = tc.star(17);
  SC::Progress_callback stop = [](const SC::Progress& p) { return p.done == 0; };
  try {
    tc.remove_inconsistencies(TC::parameters::callback(stop));
    FAIL() << "not cancelled";
  } catch(const SC::Cancelled& e) {
    EXPECT_STREQ(e.what(), "cancelled during the inconsistencies phase");
  }
  EXPECT_EQ(tc.number_of_inconsistent_simplices(), before);
  EXPECT_EQ(tc.star(17), star);
  EXPECT_EQ(tc.squared_weight(17), 0.);
  // Cancelled at the very last report, once the removal is done: still as it was.
  SC::Progress_callback stop_at_the_end = [](const SC::Progress& p) { return p.done < p.total; };
  try {
    tc.remove_inconsistencies(TC::parameters::callback(stop_at_the_end));
    FAIL() << "not cancelled";
  } catch(const SC::Cancelled&) {
  }
  EXPECT_EQ(tc.number_of_inconsistent_simplices(), before);
  EXPECT_EQ(tc.star(17), star);
  for(std::size_t i = 0; i < tc.number_of_points(); ++i) ASSERT_EQ(tc.squared_weight(i), 0.) << i;
  EXPECT_EQ(tc.statistics().removal_rounds, 0u);
}

// After moves, computing the stars again starts from the input positions:
// the same stars, weights and points as a new object's.
TEST(InconsistencyRemoval, ComputingAgainAfterMovesStartsFromTheInput)
{
  const SC::Point_cloud_d klein = mr_test::read_gudhi("Kl.off");
  TC::Tangential_complex<> tc(klein, 2), fresh(klein, 2);
  tc.compute_tangential_complex();
  fresh.compute_tangential_complex();
  tc.remove_inconsistencies(TC::parameters::inconsistency_removal_strategy(TC::Inconsistency_removal_strategy::perturb_positions)
                              .number_of_iterations(2)
                              .repair_inconsistencies(false));
  EXPECT_NE(tc.points().coordinates(), klein.coordinates());  // moved
  tc.remove_inconsistencies(TC::parameters::inconsistency_removal_strategy(TC::Inconsistency_removal_strategy::perturb_positions)
                              .number_of_iterations(1)
                              .repair_inconsistencies(false));  // moves again from the input positions
  tc.compute_tangential_complex();
  EXPECT_EQ(tc.points().coordinates(), klein.coordinates());
  EXPECT_EQ(tc.number_of_inconsistent_simplices(), fresh.number_of_inconsistent_simplices());
  for(std::size_t i = 0; i < klein.size(); ++i) {
    ASSERT_EQ(tc.star(i), fresh.star(i)) << "star " << i;
    ASSERT_EQ(tc.squared_weight(i), 0.);
  }
  EXPECT_EQ(tc.quality().max_distance_to_complex, 0.);
}

// A cube's surface, sampled uniformly (seeded): its creases make the stars
// disagree along the edges. Whatever the removal leaves, the answer says what
// it is: right (a sphere, complete) or a manifold with boundary marked
// partial, and the moves stop once they no longer help, long before the limit.
TEST(InconsistencyRemoval, ACreasedCubeIsRightOrSaysItIsPartial)
{
  SC::Point_cloud_d cube(3);
  SC::internal::Random_source random(2026);
  for(int i = 0; i < 4000; ++i) {
    const int face = int(random.uniform() * 6) % 6, axis = face / 2;
    double p[3];
    p[axis] = face % 2;
    p[(axis + 1) % 3] = random.uniform();
    p[(axis + 2) % 3] = random.uniform();
    cube.push_back(p);
  }
  auto tc = removed(cube, 2, TC::parameters::maximum_running_time(60.));
  const TC::Statistics& s = tc.statistics();
#ifndef MR_UNDER_SANITIZERS  // there the rounds are 20 times slower and may meet the limit first
  EXPECT_FALSE(s.removal_time_limit_reached);
#endif
  const TC::Consistent_part part = tc.consistent_part();
  const SC::Manifold_report r = SC::manifold_report(part.complex, 2);
  EXPECT_TRUE(r.is_manifold()) << r.pseudomanifold.reason << r.combinatorial_manifold.reason;
  if(tc.number_of_inconsistent_simplices() > 0) EXPECT_FALSE(part.complete);  // never a partial answer said complete
  if(part.complete) EXPECT_EQ(r.betti_numbers, (Betti{1, 0, 1}));
  else {
    EXPECT_TRUE(r.has_boundary());
    EXPECT_TRUE(s.removal_moves_stalled || s.removal_rounds < 1000);
  }
}

TEST(InconsistencyRemoval, BadArguments)
{
  TC::Tangential_complex<> tc(mr_test::read_gudhi("tore3D_1307.off"), 2);
  tc.compute_tangential_complex();
  try {
    tc.remove_inconsistencies(TC::parameters::max_relative_weight(0.5));
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "max_relative_weight must be in (0, 0.5), got 0.500000");
  }
  try {
    TC::strategy_from_name("anneal");
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown inconsistency removal strategy 'anneal' (expected automatic, skyline-weights, "
                           "perturb-weights or perturb-positions)");
  }
  for(Strategy s : {Strategy::automatic, Strategy::skyline_weights, Strategy::perturb_weights, Strategy::perturb_positions})
    EXPECT_EQ(TC::strategy_from_name(TC::strategy_name(s)), s);
  try {
    TC::Tangential_complex<> bad(mr_test::read_gudhi("tore3D_1307.off"), 2, TC::parameters::star_reach(0.));
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "star_reach must be positive, got 0.000000");
  }
}

TEST(Sparsification, KeepsANetAndMeasuresTheDistanceToTheInput)
{
  const SC::Point_cloud_d sphere = mr_test::read_gudhi("sphere3D_2646.off");
  const double radius = 1.5 * SC::median_nearest_neighbor_distance(sphere);
  // Sparsification is a step of its own: the net's indices, then its points.
  const std::vector<std::uint32_t> kept = SC::epsilon_net(sphere, radius);
  TC::Tangential_complex<Kernel, CGAL::Parallel_tag> tc(SC::subset_of(sphere, kept), 2);
  EXPECT_LT(tc.number_of_points(), sphere.size() * 3 / 4);
  ASSERT_EQ(tc.number_of_points(), kept.size());
  for(std::size_t i = 0; i < tc.number_of_points(); i += 97)
    EXPECT_EQ(std::vector<double>(tc.points().point(i), tc.points().point(i) + 3),
              std::vector<double>(sphere.point(kept[i]), sphere.point(kept[i]) + 3));
  tc.compute_tangential_complex();
  tc.remove_inconsistencies();
  expect_manifold(tc, 2, Betti{1, 0, 1}, "sparsified sphere");
  // Against the net alone every point is a vertex; against all the input, the points left out are off the complex.
  EXPECT_EQ(tc.quality().max_distance_to_complex, 0.);
  const TC::Reconstruction_quality q = tc.quality(sphere);
  EXPECT_GT(q.max_distance_to_complex, 0.);
  EXPECT_LE(q.max_distance_to_complex, radius);
  EXPECT_GT(q.min_thickness, 0.);
  EXPECT_LE(q.min_thickness, q.mean_thickness);
  EXPECT_LE(q.mean_thickness, 1.);
  EXPECT_LE(q.mean_radius_edge_ratio, q.max_radius_edge_ratio);
  EXPECT_EQ(q.simplices, tc.complex().number_of_simplices(2));
  // Without sparsification every input point is a vertex.
  EXPECT_EQ(removed(sphere, 2).quality().max_distance_to_complex, 0.);
}
