// Inconsistency removal: the skyline, flip weights and hole filling on hand-made input,
// the strategies on samples whose stars disagree, determinism, parallel
// against sequential, cancellation, sparsification and quality measures.
#include <CGAL/Tangential_complex_reconstruction.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Flip_weight.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Hole_filling.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Local_delaunay_faces.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Power_center.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_consistency.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_repair.h>
#include <CGAL/Simplicial_complex_d/internal/Skyline.h>

#include <CGAL/Simplicial_complex_d.h>
#include <CGAL/Simplicial_complex_d/Local_pca_smoothing.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>
#include <CGAL/Simplicial_complex_d/Sparse_sample.h>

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

TEST(Skyline, HandMadeIntervals)
{
  using CGAL::Simplicial_complex_d::internal::highest_point_of_skyline;
  // Nothing forbidden: the middle of the range.
  auto c = highest_point_of_skyline({}, 1.);
  EXPECT_DOUBLE_EQ(c.weight, 0.5);
  EXPECT_DOUBLE_EQ(c.height, 1.);
  // A free gap between two intervals.
  c = highest_point_of_skyline({{0., 0.4, 0.2}, {0.6, 1., 0.5}}, 1.);
  EXPECT_DOUBLE_EQ(c.weight, 0.5);
  EXPECT_DOUBLE_EQ(c.height, 1.);
  // All covered: the highest stretch, (0, 0.5) at 0.3, joined from two pieces.
  c = highest_point_of_skyline({{0., 0.5, 0.3}, {0.5, 1., 0.1}, {0.2, 0.7, 0.6}}, 1.);
  EXPECT_DOUBLE_EQ(c.weight, 0.25);
  EXPECT_DOUBLE_EQ(c.height, 0.3);
  // Intervals clipped to the range; the widest free stretch wins.
  c = highest_point_of_skyline({{-1., 0.3, 0.2}, {0.9, 5., 0.2}, {0.35, 0.4, 0.9}}, 1.);
  EXPECT_DOUBLE_EQ(c.weight, 0.65);
  EXPECT_DOUBLE_EQ(c.height, 1.);
  // A single point forbids nothing; an empty range leaves the weight at 0.
  c = highest_point_of_skyline({{0.5, 0.5, 0.}}, 1.);
  EXPECT_DOUBLE_EQ(c.height, 1.);
  c = highest_point_of_skyline({{0., 1., 0.2}}, 0.);
  EXPECT_DOUBLE_EQ(c.weight, 0.);
}

TEST(FlipWeight, FourPointsHaveEqualPowerAtTheReturnedWeight)
{
  // Four points of R^3 near the plane z = 0; the star of r = point 0 is in that plane.
  SC::Point_cloud_d points(3);
  for(auto p : {std::vector<double>{0, 0, 0.01}, {1, 0.1, -0.02}, {0.2, 1, 0.03}, {0.9, 1.2, 0.}}) points.push_back(p);
  std::vector<double> weights{0.01, 0., 0.02, 0.};
  Eigen::MatrixXd plane(3, 2);
  plane << 1, 0, 0, 1, 0, 0;
  const std::uint32_t tau[4] = {0, 1, 2, 3};
  auto w = TC::internal::flip_weight(points, weights, tau, 2, 3, points.point(0), plane);
  ASSERT_TRUE(bool(w));
  weights[3] = *w;
  const std::uint32_t abc[3] = {0, 1, 2};
  TC::internal::Power_center c = TC::internal::power_center_on_plane(points, weights, abc, 2, points.point(0), plane);
  const double power = (c.center - Eigen::Vector3d(points.point(3))).squaredNorm() - weights[3];
  EXPECT_NEAR(power, c.squared_radius, 1e-12);
  // Three collinear points and a fourth do not flip at a single weight.
  SC::Point_cloud_d line(3);
  for(auto p : {std::vector<double>{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0.5, 1, 0}}) line.push_back(p);
  EXPECT_FALSE(bool(TC::internal::flip_weight(line, std::vector<double>(4, 0.), tau, 2, 3, line.point(0), plane)));
}

TEST(HoleFilling, OctahedronWithTwoTrianglesCutOut)
{
  // The octahedron: poles 0 and 1, equator 2 3 4 5; the triangles 0 2 3 and
  // 0 3 4 are cut out, which leaves the open edges 0-2, 2-3, 3-4 and 4-0.
  using Key = TC::internal::Simplex_key;
  std::vector<Key> all;
  const std::uint32_t equator[4] = {2, 3, 4, 5};
  for(std::uint32_t pole : {0u, 1u})
    for(int i = 0; i < 4; ++i) {
      Key t{pole, equator[i], equator[(i + 1) % 4]};
      std::sort(t.begin(), t.end());
      all.push_back(t);
    }
  TC::internal::Hole hole;
  hole.k = 2;
  hole.vertices = {0, 2, 3, 4};
  for(const Key& t : all)
    if(t != Key{0, 2, 3} && t != Key{0, 3, 4}) hole.kept.push_back(t);
  // 1 2 4 would put the kept edges 1-2 and 1-4 in three triangles; 2 3 4
  // with 0 2 4 closes the hole across the other diagonal.
  hole.candidates = {Key{1, 2, 4}, Key{2, 3, 4}, Key{0, 2, 4}, Key{0, 2, 3}, Key{0, 3, 4}};
  hole.vertices.push_back(1);  // 1 2 4 needs vertex 1 in the hole
  std::sort(hole.vertices.begin(), hole.vertices.end());
  TC::internal::Hole_filler filler(hole, 100);
  ASSERT_TRUE(filler.solve());
  SC::Abstract_simplicial_complex c;
  for(const Key& t : hole.kept) c.insert(t);
  std::vector<Key> chosen;
  for(std::size_t i : filler.chosen()) chosen.push_back(hole.candidates[i]);
  for(const Key& t : chosen) c.insert(t);
  EXPECT_EQ(chosen, (std::vector<Key>{Key{2, 3, 4}, Key{0, 2, 4}}));
  SC::Manifold_report r = SC::manifold_report(c, 2);
  EXPECT_TRUE(r.is_manifold());
  EXPECT_EQ(r.betti_numbers, (Betti{1, 0, 1}));

  // Without the triangles of either diagonal the hole cannot be closed.
  hole.candidates = {Key{1, 2, 4}, Key{0, 2, 3}};
  TC::internal::Hole_filler stuck(hole, 100);
  EXPECT_FALSE(stuck.solve());
  // With the cut-out triangles as the only candidates, the filling puts them back.
  hole.candidates = {Key{0, 2, 3}, Key{0, 3, 4}};
  TC::internal::Hole_filler original(hole, 100);
  ASSERT_TRUE(original.solve());
  EXPECT_EQ(original.chosen(), (std::vector<std::size_t>{0, 1}));
}

TEST(HoleFilling, PinchedLinkIsRefused)
{
  // Two triangles 0 1 2 and 0 3 4 meeting only at vertex 0, closed by the
  // other sides of two tetrahedra: every edge is then in two triangles, but
  // the link of 0 is two circles, so no filling is accepted.
  using Key = TC::internal::Simplex_key;
  TC::internal::Hole hole;
  hole.k = 2;
  hole.vertices = {0, 1, 2, 3, 4, 5, 6};
  hole.kept = {Key{0, 1, 2}, Key{0, 3, 4}};
  hole.candidates = {Key{0, 1, 5}, Key{0, 2, 5}, Key{1, 2, 5}, Key{0, 3, 6}, Key{0, 4, 6}, Key{3, 4, 6}};
  TC::internal::Hole_filler filler(hole, 1000);
  EXPECT_FALSE(filler.solve());
  // Checking the links at each choice refuses it before every edge is closed.
  TC::internal::Hole_filling_options options;
  options.check_links_on_choice = true;
  TC::internal::Hole_filler checked(hole, 1000, options);
  EXPECT_FALSE(checked.solve());
  EXPECT_LT(checked.nodes(), filler.nodes());
}

TEST(HoleFilling, LeftOutVertex)
{
  // The octahedron without its south pole 1: the equator square 2 3 4 5 is
  // the hole's boundary, and its two triangles close it without vertex 1.
  using Key = TC::internal::Simplex_key;
  TC::internal::Hole hole;
  hole.k = 2;
  hole.vertices = {1, 2, 3, 4, 5};
  hole.kept = {Key{0, 2, 3}, Key{0, 3, 4}, Key{0, 4, 5}, Key{0, 2, 5}};
  hole.candidates = {Key{2, 3, 4}, Key{2, 4, 5}};
  TC::internal::Hole_filler strict(hole, 100);
  EXPECT_FALSE(strict.solve());
  TC::internal::Hole_filling_options options;
  options.allow_uncovered_vertices = true;
  TC::internal::Hole_filler lenient(hole, 100, options);
  ASSERT_TRUE(lenient.solve());
  EXPECT_EQ(lenient.chosen(), (std::vector<std::size_t>{0, 1}));
}

TEST(LocalDelaunayFaces, TetrahedronAndItsCenterInR5)
{
  // A tetrahedron and its center, in a 3-dimensional subspace of R^5: the
  // Delaunay triangulation has 4 tetrahedra around the center, so 4 outer
  // and 6 inner triangles; without the center allowed, only the outer 4.
  const double corners[5][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}, {0, 0, 0}};
  SC::Point_cloud_d points(5);
  for(const auto& c : corners)  // x, y, z on the orthonormal directions (e1 + e2) / sqrt 2, e3, e5
    points.push_back(std::vector<double>{c[0] / std::sqrt(2.), c[0] / std::sqrt(2.), c[1], 0, c[2]});
  using Key = TC::internal::Simplex_key;
  std::vector<Key> faces = TC::internal::local_delaunay_faces(points, {0, 1, 2, 3, 4}, 2, {0, 1, 2, 3, 4});
  EXPECT_EQ(faces.size(), 10u);
  EXPECT_EQ(std::count_if(faces.begin(), faces.end(), [](const Key& f) { return f.back() == 4; }), 6);
  std::vector<Key> outer = TC::internal::local_delaunay_faces(points, {0, 1, 2, 3, 4}, 2, {0, 1, 2, 3});
  EXPECT_EQ(outer, (std::vector<Key>{Key{0, 1, 2}, Key{0, 1, 3}, Key{0, 2, 3}, Key{1, 2, 3}}));
  // Too few points for a tetrahedron: no faces.
  EXPECT_TRUE(TC::internal::local_delaunay_faces(points, {0, 1, 2}, 2, {0, 1, 2}).empty());
}

TEST(SimplexShape, RegularAndDegenerateSimplices)
{
  SC::Point_cloud_d triangle(3);
  for(auto p : {std::vector<double>{0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.) / 2, 0}}) triangle.push_back(p);
  std::vector<std::uint32_t> ids{0, 1, 2};
  SC::Simplex_shape s = SC::simplex_shape(triangle, ids.begin(), ids.end());
  EXPECT_NEAR(s.thickness, 1., 1e-12);
  EXPECT_NEAR(s.radius_edge_ratio, 1. / std::sqrt(3.), 1e-12);
  // The regular 3-simplex, as four vertices of the standard simplex in R^5.
  SC::Point_cloud_d tetrahedron(5);
  for(int i = 0; i < 4; ++i) {
    std::vector<double> p(5, 0.);
    p[std::size_t(i)] = 1;
    tetrahedron.push_back(p);
  }
  std::vector<std::uint32_t> four{0, 1, 2, 3};
  EXPECT_NEAR(SC::simplex_shape(tetrahedron, four.begin(), four.end()).thickness, 1., 1e-12);
  SC::Point_cloud_d flat(2);
  for(auto p : {std::vector<double>{0, 0}, {1, 0}, {2, 0}}) flat.push_back(p);
  s = SC::simplex_shape(flat, ids.begin(), ids.end());
  EXPECT_EQ(s.thickness, 0.);
  EXPECT_TRUE(std::isinf(s.radius_edge_ratio));
}

TEST(EpsilonNet, SparseAndCoveringByBruteForce)
{
  SC::Point_cloud_d points = SC::sample_sphere(1500, 2, 1., 5);
  const double r = 0.1;
  std::vector<std::uint32_t> net = SC::epsilon_net(points, r);
  ASSERT_GT(net.size(), 100u);
  ASSERT_LT(net.size(), 1500u);
  EXPECT_TRUE(std::is_sorted(net.begin(), net.end()));
  auto d2 = [&](std::size_t a, std::size_t b) {
    double s = 0;
    for(std::size_t c = 0; c < 3; ++c) s += std::pow(points.coordinate(a, c) - points.coordinate(b, c), 2);
    return s;
  };
  for(std::size_t a = 0; a < net.size(); ++a)
    for(std::size_t b = a + 1; b < net.size(); ++b) ASSERT_GT(d2(net[a], net[b]), r * r);
  for(std::size_t i = 0; i < points.size(); ++i) {
    double nearest = 1e300;
    for(std::uint32_t v : net) nearest = std::min(nearest, d2(i, v));
    ASSERT_LE(nearest, r * r);
  }
  try {
    SC::epsilon_net(points, -1);
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the sparsification radius must be finite and non-negative, got -1.000000");
  }
}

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
  TC::Tangential_complex<Kernel, CGAL::Parallel_tag> tc(sphere, 2, TC::parameters::sparsification_radius(radius));
  EXPECT_EQ(tc.number_of_input_points(), sphere.size());
  EXPECT_LT(tc.number_of_points(), sphere.size() * 3 / 4);
  for(std::size_t i = 0; i < tc.number_of_points(); i += 97)
    EXPECT_EQ(std::vector<double>(tc.points().point(i), tc.points().point(i) + 3),
              std::vector<double>(sphere.point(tc.input_index(i)), sphere.point(tc.input_index(i)) + 3));
  tc.compute_tangential_complex();
  tc.remove_inconsistencies();
  expect_manifold(tc, 2, Betti{1, 0, 1}, "sparsified sphere");
  const TC::Reconstruction_quality q = tc.quality();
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

namespace {

// The stars of tc as the removal holds them: flat, sorted simplices of k + 1 ids.
std::vector<std::vector<std::uint32_t>> flat_stars(const TC::Tangential_complex<Kernel, CGAL::Parallel_tag>& tc)
{
  std::vector<std::vector<std::uint32_t>> stars(tc.number_of_points());
  for(std::size_t i = 0; i < stars.size(); ++i)
    for(const auto& s : tc.star(i))
      for(auto v : s) stars[i].push_back(std::uint32_t(v));
  return stars;
}

} // namespace

TEST(InconsistencyRemoval, ParallelRepairIsTheSequentialOne)
{
  // The raw stars of the scanned bunny: many regions, some close enough
  // that a region's repair reads stars that one before it rewrites. The
  // parallel repair must give the sequential stars and counts.
  const SC::Point_cloud_d points = mr_test::read_gudhi("bunny_5000.off");
  TC::Tangential_complex<Kernel, CGAL::Parallel_tag> tc(points, 2);
  tc.compute_tangential_complex();
  const std::vector<std::vector<std::uint32_t>> stars = flat_stars(tc);
  const std::vector<std::uint32_t> inconsistent = TC::internal::inconsistent_simplices<CGAL::Sequential_tag>(stars, 3);
  ASSERT_GT(inconsistent.size(), 1000u);
  for(bool closed : {false, true}) {
    std::vector<std::vector<std::uint32_t>> sequential_stars = stars, parallel_stars = stars;
    const TC::internal::Repair_settings settings{closed, nullptr};
    TC::internal::Star_repair sequential(points, sequential_stars, 2, {}, {}, settings);
    TC::internal::Star_repair parallel(points, parallel_stars, 2, {}, {}, settings);
    const TC::internal::Repair_outcome a = sequential.run<CGAL::Sequential_tag>(inconsistent);
    const TC::internal::Repair_outcome b = parallel.run<CGAL::Parallel_tag>(inconsistent);
    EXPECT_TRUE(sequential_stars == parallel_stars) << "closed " << closed;
    EXPECT_TRUE(sequential_stars != stars);  // the repair did something
    EXPECT_EQ(a.regions, b.regions);
    EXPECT_EQ(a.repaired_regions, b.repaired_regions);
    EXPECT_EQ(a.added_simplices, b.added_simplices);
    EXPECT_EQ(a.removed_simplices, b.removed_simplices);
    EXPECT_EQ(a.boundary_regions, b.boundary_regions);
    EXPECT_EQ(a.retriangulated_regions, b.retriangulated_regions);
    EXPECT_EQ(a.reinserted_vertices, b.reinserted_vertices);
    EXPECT_EQ(a.left_out_vertices, b.left_out_vertices);
    EXPECT_EQ(a.refused_fillings, b.refused_fillings);
    EXPECT_EQ(a.regions_ahead, 0u);
    EXPECT_EQ(a.redone_regions, 0u);
    EXPECT_GT(b.regions, 100u);
    // Both paths ran: most regions kept what their tries ahead gave (110 of
    // 137 and 134 here), a few were redone (2 and 3) because a region before
    // them changed what they had read.
    EXPECT_GT(2 * b.regions_ahead, b.regions);
    EXPECT_GT(b.redone_regions, 0u);
    EXPECT_LT(10 * b.redone_regions, b.regions);
  }
}
