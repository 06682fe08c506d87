// The tangential complex on well-spaced samples, against brute-force stars,
// sequential against parallel, with given tangent spaces, cancellation and
// bad arguments.
#include <CGAL/Tangential_complex_reconstruction.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Local_star.h>

#include <CGAL/Simplicial_complex_d.h>

#include <gtest/gtest.h>

#include <random>

#include "../common/invalid_argument_message.h"
#include "../common/sanitizers.h"
#include "../common/test_data.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;
using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;
using Betti = std::vector<std::size_t>;

namespace {


// Angles on a jittered hexagonal lattice, n columns and an even number of
// rows: a well-spaced sample of the flat torus of R^4 without the
// cocircular quadruples of a square grid.
SC::Point_cloud_d jittered_flat_torus(int n, double jitter, std::uint64_t seed)
{
  SC::internal::Random_source random(seed);
  const int rows = 2 * int(std::lround(n / std::sqrt(3.)));
  SC::Point_cloud_d torus(4);
  for(int j = 0; j < rows; ++j)
    for(int i = 0; i < n; ++i) {
      double u = 2 * M_PI / n * (i + 0.5 * (j % 2) + random.uniform(-jitter, jitter));
      double v = 2 * M_PI / rows * (j + random.uniform(-jitter, jitter));
      torus.push_back(std::vector<double>{std::cos(u), std::sin(u), std::cos(v), std::sin(v)});
    }
  return torus;
}

SC::Point_cloud_d jittered_circle(int n, double jitter, std::uint64_t seed)
{
  SC::internal::Random_source random(seed);
  SC::Point_cloud_d circle(2);
  for(int i = 0; i < n; ++i) {
    double a = 2 * M_PI / n * (i + random.uniform(-jitter, jitter));
    circle.push_back(std::vector<double>{std::cos(a), std::sin(a)});
  }
  return circle;
}

struct Outcome
{
  std::size_t inconsistent;
  SC::Manifold_report report;
};

template <class Concurrency = CGAL::Sequential_tag>
Outcome reconstruct(const SC::Point_cloud_d& points, int k)
{
  TC::Tangential_complex<Kernel, Concurrency> tc(points, k);
  tc.compute_tangential_complex();
  return {tc.number_of_inconsistent_simplices(), SC::manifold_report(tc.complex(), k)};
}

void expect_manifold(const Outcome& o, const Betti& betti)
{
  EXPECT_EQ(o.inconsistent, 0u);
  EXPECT_TRUE(o.report.is_manifold()) << o.report.combinatorial_manifold.reason << o.report.pseudomanifold.reason;
  EXPECT_EQ(o.report.betti_numbers, betti);
}

// Squared weights up to a fifth of each point's squared distance to its nearest neighbor.
std::vector<double> random_weights(const SC::Point_cloud_d& points, const SC::Neighbor_search_d& search, std::uint64_t seed)
{
  SC::internal::Random_source random(seed);
  std::vector<double> weight;
  for(std::uint32_t i = 0; i < points.size(); ++i)
    weight.push_back(random.uniform(0, 0.2) * search.nearest_neighbors(i, 1)[0].squared_distance);
  return weight;
}

// Every `stride`-th point's star, grown through the neighbor counts of
// `growth`, is the same from `filtered` as from `exact` (which inserts every
// point), with and without random weights.
template <class LocalStar>
void expect_same_stars(LocalStar& filtered, LocalStar& exact, const SC::Point_cloud_d& points, int k,
                       std::uint32_t stride, const std::vector<std::size_t>& growth, std::uint64_t seed)
{
  TC::Tangential_complex<> tc(points, k);
  tc.compute_tangential_complex();
  SC::Neighbor_search_d search(points);
  const std::vector<double> weight = random_weights(points, search, seed);
  const double max_weight = *std::max_element(weight.begin(), weight.end());
  for(bool weighted : {false, true}) {
    auto w = [&](std::uint32_t j) { return weighted ? weight[j] : 0.; };
    for(std::uint32_t i = 0; i < points.size(); i += stride) {
      std::vector<SC::Neighbor> nn = search.nearest_neighbors(i, growth.back());
      filtered.reset(points, i, tc.tangent_space(i), w);
      exact.reset(points, i, tc.tangent_space(i), w);
      std::size_t used = 0;
      for(std::size_t upto : growth) {
        filtered.add(nn, used, upto, w);
        exact.add(nn, used, upto, w);
        used = upto;
        TC::internal::Local_star_result a = filtered.star(max_weight), b = exact.star(max_weight);
        ASSERT_EQ(a.complete, b.complete) << "point " << i << ", " << upto << " neighbors";
        ASSERT_EQ(a.simplices, b.simplices) << "point " << i << ", " << upto << " neighbors";
        ASSERT_EQ(a.certified_radius, b.certified_radius);
      }
    }
  }
}

} // namespace

TEST(TangentialComplex, CircleInR2AndRotatedIntoR100)
{
  SC::Point_cloud_d circle = jittered_circle(300, 0.3, 1);
  expect_manifold(reconstruct(circle, 1), Betti{1, 1});
  expect_manifold(reconstruct(SC::random_isometric_embedding(circle, 100, 2), 1), Betti{1, 1});
}

TEST(TangentialComplex, SphereAndTorusInR3)
{
  expect_manifold(reconstruct(SC::sample_sphere(2000, 2, 1., 3), 2), Betti{1, 0, 1});
  expect_manifold(reconstruct(mr_test::read_gudhi("tore3D_1307.off"), 2), Betti{1, 2, 1});
}

TEST(TangentialComplex, FlatTorusInR4AndInR64)
{
  SC::Point_cloud_d torus = jittered_flat_torus(50, 0.05, 4);
  Outcome o = reconstruct(torus, 2);
  expect_manifold(o, Betti{1, 2, 1});
  EXPECT_EQ(o.report.f_vector[0], torus.size());
  expect_manifold(reconstruct(SC::random_isometric_embedding(torus, 64, 5), 2), Betti{1, 2, 1});
}

TEST(TangentialComplex, ThreeSphereInR4)
{
  expect_manifold(reconstruct(mr_test::read_gudhi("S3_in_R4_2k_uniform.off"), 3), Betti{1, 0, 0, 1});
}

TEST(TangentialComplex, ParallelEqualsSequential)
{
  SC::Point_cloud_d so3 = mr_test::read_gudhi("SO3_10000.off");
  TC::Tangential_complex<Kernel, CGAL::Sequential_tag> sequential(so3, 3);
  TC::Tangential_complex<Kernel, CGAL::Parallel_tag> parallel(so3, 3);
  sequential.compute_tangential_complex();
  parallel.compute_tangential_complex();
  for(std::size_t i = 0; i < so3.size(); ++i) ASSERT_EQ(sequential.star(i), parallel.star(i)) << "star " << i;
  EXPECT_EQ(sequential.inconsistent_simplices(), parallel.inconsistent_simplices());
  EXPECT_GT(sequential.number_of_inconsistent_simplices(), 0u);  // removing them is the next step
}

TEST(TangentialComplex, StarsEqualBruteForceStars)
{
  // Every star, certified from a few neighbors, equals the star computed
  // from all points projected onto the same tangent space.
  for(const SC::Point_cloud_d& points :
      {SC::add_gaussian_noise(SC::sample_torus_of_revolution(400, 2., 0.8, 6), 0.01, 7),
       SC::random_isometric_embedding(SC::sample_sphere(300, 2, 1., 8), 6, 9)}) {
    TC::Tangential_complex<> tc(points, 2);
    tc.compute_tangential_complex();
    SC::Neighbor_search_d search(points);
    TC::internal::Local_star<CGAL::Epick_d<CGAL::Dimension_tag<2>>> local(2);
    auto no_weight = [](std::uint32_t) { return 0.; };
    for(std::uint32_t i = 0; i < points.size(); ++i) {
      std::vector<SC::Neighbor> all = search.nearest_neighbors(i, points.size() - 1);
      local.reset(points, i, tc.tangent_space(i), no_weight);
      local.add(all, 0, all.size(), no_weight);
      TC::internal::Local_star_result brute = local.star(0.);
      std::vector<TC::Tangential_complex<>::Simplex> expected;
      for(std::size_t s = 0; s < brute.simplices.size(); s += 3)
        expected.push_back({brute.simplices[s], brute.simplices[s + 1], brute.simplices[s + 2]});
      ASSERT_EQ(tc.star(i), expected) << "star " << i;
    }
    EXPECT_GT(tc.statistics().neighborhood_enlargements, 0u);  // the certificate did make stars grow
  }
}

TEST(TangentialComplex, FilteredStarsEqualTriangulatedStars)
{
  // For k = 2 a star comes from p's power cell clipped in doubles unless a
  // decision is close; it must be CGAL's star, complete or not, with or
  // without weights, at every stage of a star's growth. Kl.off is a grid:
  // near-ties that must go to the triangulation.
  std::size_t filtered = 0, triangulated = 0;
  for(const SC::Point_cloud_d& points :
      {SC::sample_flat_torus(3000, 2, 1., 5), mr_test::read_gudhi("Kl.off"), mr_test::read_gudhi("sphere3D_2646.off")}) {
    TC::Tangential_complex<> tc(points, 2);
    tc.compute_tangential_complex();
    SC::Neighbor_search_d search(points);
    TC::internal::Local_star<CGAL::Epick_d<CGAL::Dimension_tag<2>>> fast(2), exact(2, false);
    const std::vector<double> weight = random_weights(points, search, 3);
    const double max_weight = *std::max_element(weight.begin(), weight.end());
    const std::size_t before = fast.triangulated_stars();
    std::size_t stars = 0;
    for(bool weighted : {false, true}) {
      auto w = [&](std::uint32_t j) { return weighted ? weight[j] : 0.; };
      for(std::uint32_t i = 0; i < points.size(); ++i) {
        std::vector<SC::Neighbor> nn = search.nearest_neighbors(i, 24);
        fast.reset(points, i, tc.tangent_space(i), w);
        exact.reset(points, i, tc.tangent_space(i), w);
        std::size_t used = 0;
        for(std::size_t upto : {3, 6, 10, 24}) {
          fast.add(nn, used, upto, w);
          exact.add(nn, used, upto, w);
          used = upto;
          TC::internal::Local_star_result a = fast.star(max_weight), b = exact.star(max_weight);
          ++stars;
          ASSERT_EQ(a.complete, b.complete) << "point " << i << ", " << upto << " neighbors";
          if(!b.complete) continue;
          ASSERT_EQ(a.simplices, b.simplices) << "point " << i << ", " << upto << " neighbors";
          ASSERT_NEAR(a.certified_radius, b.certified_radius, 1e-9 * b.certified_radius);
          ASSERT_NEAR(a.max_squared_radius, b.max_squared_radius, 1e-9 * b.max_squared_radius);
        }
      }
    }
    const std::size_t here = fast.triangulated_stars() - before;
    EXPECT_GT(here, 0u);
    triangulated += here;
    filtered += stars - here;
  }
  EXPECT_EQ(filtered + triangulated, std::size_t(2 * 4 * (3000 + 10000 + 2646)));
  EXPECT_GT(filtered, 4 * triangulated);  // the filter does answer most of them
}

TEST(TangentialComplex, StarsWithPointsSetAsideEqualFullTriangulations)
{
  // In the triangulation, a point that conflicts with no cell of p's star
  // waits until it does: the stars (k = 3) must be those of the
  // triangulation of all the points, with and without weights.
  const SC::Point_cloud_d points = mr_test::read_gudhi("S3_in_R4_2k_uniform.off");
  TC::internal::Local_star<CGAL::Epick_d<CGAL::Dimension_tag<3>>> filtered(3), exact(3, false);
  expect_same_stars(filtered, exact, points, 3, 2, {5, 20, 40}, 4);
  EXPECT_GT(filtered.points_set_aside(), 10 * points.size());  // the filter does set points aside
  EXPECT_GT(filtered.conflicts_decided_in_doubles(), 10 * filtered.conflicts_decided_exactly());
  EXPECT_EQ(exact.points_set_aside(), 0u);
}

TEST(TangentialComplex, GivenTangentSpaces)
{
  // The exact tangent of the unit circle at (cos a, sin a) is (-sin a, cos a).
  SC::Point_cloud_d circle = jittered_circle(200, 0.3, 10);
  std::vector<std::vector<Kernel::Vector_d>> tangents;
  for(std::size_t i = 0; i < circle.size(); ++i) {
    double t[2] = {-circle.coordinate(i, 1) * 3, circle.coordinate(i, 0) * 3};  // any length
    tangents.push_back({Kernel::Vector_d(t, t + 2)});
  }
  auto map = CGAL::make_property_map(tangents);
  TC::Tangential_complex<> tc(circle, 1, TC::parameters::tangent_space_map(map));
  tc.compute_tangential_complex();
  EXPECT_EQ(tc.number_of_inconsistent_simplices(), 0u);
  EXPECT_NEAR(std::abs(tc.tangent_space(0)(0, 0)), std::abs(circle.coordinate(0, 1)), 1e-12);
  EXPECT_EQ(SC::betti_numbers(tc.complex()), (Betti{1, 1}));
  EXPECT_EQ(tc.statistics().tangent_spaces_seconds, 0.);

  const double zero[2] = {0., 0.};
  tangents[5] = {Kernel::Vector_d(zero, zero + 2)};
  try {
    TC::Tangential_complex<> bad(circle, 1, TC::parameters::tangent_space_map(CGAL::make_property_map(tangents)));
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the tangent space given at point 5 does not span 1 dimensions");
  }
}

TEST(TangentialComplex, TangentSpacesWrittenAndReadBackThroughPropertyMaps)
{
  // The tangent spaces one complex estimated, written to a property map and
  // given to another, give the same stars; the vectors are orthonormal.
  const SC::Point_cloud_d torus = mr_test::read_gudhi("tore3D_1307.off");
  TC::Tangential_complex<> estimated(torus, 2);
  estimated.compute_tangential_complex();
  std::vector<std::vector<Kernel::Vector_d>> tangents(torus.size());
  estimated.write_tangent_spaces(CGAL::make_property_map(tangents));
  ASSERT_EQ(tangents[17].size(), 2u);
  double dot = 0, norm = 0;
  for(int c = 0; c < 3; ++c) {
    dot += tangents[17][0][c] * tangents[17][1][c];
    norm += tangents[17][0][c] * tangents[17][0][c];
  }
  EXPECT_NEAR(dot, 0., 1e-12);
  EXPECT_NEAR(norm, 1., 1e-12);
  TC::Tangential_complex<> given(torus, 2, TC::parameters::tangent_space_map(CGAL::make_property_map(tangents)));
  given.compute_tangential_complex();
  EXPECT_EQ(given.statistics().tangent_spaces_seconds, 0.);
  for(std::size_t i = 0; i < torus.size(); ++i) ASSERT_EQ(given.star(i), estimated.star(i)) << "star " << i;
  EXPECT_EQ(given.number_of_inconsistent_simplices(), estimated.number_of_inconsistent_simplices());
}

TEST(TangentialComplex, TangentSpacesFromNormals)
{
  // A sphere's normals, scaled and some flipped (only their direction
  // counts), give tangent planes orthogonal to them, and a sphere.
  const SC::Point_cloud_d sphere = SC::sample_sphere(1500, 2, 1., 3);
  SC::Point_cloud_d normals(3);
  for(std::size_t i = 0; i < sphere.size(); ++i) {
    const double s = i % 3 == 0 ? -2. : 0.5;
    const double n[3] = {s * sphere.coordinate(i, 0), s * sphere.coordinate(i, 1), s * sphere.coordinate(i, 2)};
    normals.push_back(n);
  }
  const TC::Tangent_spaces_from_normals<Kernel> map(normals);
  const auto plane = get(map, 4);
  ASSERT_EQ(plane.size(), 2u);
  for(const auto& v : plane) {
    double dot = 0;
    for(int c = 0; c < 3; ++c) dot += v[c] * sphere.coordinate(4, c);
    EXPECT_NEAR(dot, 0., 1e-12);
  }
  TC::Tangential_complex<> tc(sphere, 2, TC::parameters::tangent_space_map(map));
  tc.compute_tangential_complex();
  EXPECT_EQ(tc.statistics().tangent_spaces_seconds, 0.);
  tc.remove_inconsistencies();
  EXPECT_EQ(tc.number_of_inconsistent_simplices(), 0u);
  EXPECT_EQ(SC::betti_numbers(tc.complex()), (Betti{1, 0, 1}));

  SC::Point_cloud_d few = SC::subset_of(normals, {0, 1, 2});
  const double zero[3] = {0., 0., 0.};
  few.push_back(zero);
  const TC::Tangent_spaces_from_normals<Kernel> bad(few);
  EXPECT_EQ(message([&] { get(bad, 3); }), "the normal given at point 3 is zero: it gives no tangent space");
  EXPECT_EQ(message([&] { get(bad, 4); }), "no normal is given for point 4: there are 4 normals");
  EXPECT_EQ(message([&] { TC::Tangential_complex<> tc2(sphere, 2, TC::parameters::tangent_space_map(bad)); }),
            "the normal given at point 3 is zero: it gives no tangent space");
}

TEST(TangentialComplex, FreeFunctionWithPointsOfTheKernel)
{
  std::vector<Kernel::Point_d> points;
  SC::Point_cloud_d sphere = SC::sample_sphere(1000, 2, 2., 11);
  for(std::size_t i = 0; i < sphere.size(); ++i) points.emplace_back(3, sphere.point(i), sphere.point(i) + 3);
  SC::Abstract_simplicial_complex c = TC::reconstruct_with_tangential_complex<CGAL::Parallel_tag>(
    points, 2, TC::parameters::number_of_neighbors_for_pca(20));
  EXPECT_EQ(SC::betti_numbers(c), (Betti{1, 0, 1}));
  EXPECT_EQ(c.number_of_vertices(), 1000u);
}

TEST(TangentialComplex, LocalKernelsForK4AndK5)
{
  MR_SKIP_UNDER_SANITIZERS("minutes there for the k = 5 dynamic-dimension kernel");
  // k = 4 takes the Epick_d<Dimension_tag<4>> local triangulations, k = 5
  // the Epick_d<Dynamic_dimension_tag> ones.
  for(const int k : {4, 5}) {
    SC::Point_cloud_d sphere = SC::sample_sphere(k == 4 ? 400 : 300, std::size_t(k), 1., 14);
    TC::Tangential_complex<> tc(sphere, k);
    tc.compute_tangential_complex();
    EXPECT_EQ(tc.statistics().empty_stars, 0u);
    EXPECT_EQ(tc.statistics().incomplete_stars, 0u);
    for(const auto& simplex : tc.star(0)) EXPECT_EQ(simplex.size(), std::size_t(k) + 1);
    SC::Abstract_simplicial_complex c = tc.complex();
    EXPECT_EQ(c.dimension(), k);
    EXPECT_EQ(c.number_of_vertices(), sphere.size());
  }
}

TEST(TangentialComplex, StarsWithConflictsInDoublesEqualExactOnes)
{
  // For k >= 4, whether a point conflicts with a cell of p's star is decided
  // in doubles when its power is far from 0: the stars of the flat 4-torus
  // (a coarse sample, with slivers) must be those of the exact predicates
  // over all the points, with and without weights.
  const SC::Point_cloud_d points = SC::sample_flat_torus(1500, 4, 1., 3);
  TC::internal::Local_star<CGAL::Epick_d<CGAL::Dimension_tag<4>>> filtered(4), exact(4, false);
  expect_same_stars(filtered, exact, points, 4, 40, {10, 40, 120}, 5);
  EXPECT_GT(filtered.points_set_aside(), 10 * points.size() / 40);
  // Doubles decide nearly every test; the exact predicate the close ones.
  EXPECT_GT(filtered.conflicts_decided_in_doubles(), 100 * filtered.conflicts_decided_exactly());
  EXPECT_EQ(exact.conflicts_decided_in_doubles(), 0u);
}

TEST(TangentialComplex, StaticDimensionKernelModel)
{
  using K3 = CGAL::Epick_d<CGAL::Dimension_tag<3>>;
  std::vector<K3::Point_d> points;
  SC::Point_cloud_d torus = mr_test::read_gudhi("tore3D_1307.off");
  for(std::size_t i = 0; i < torus.size(); ++i) points.emplace_back(torus.point(i), torus.point(i) + 3);
  TC::Tangential_complex<K3> tc(points, 2);
  tc.compute_tangential_complex();
  EXPECT_EQ(tc.number_of_inconsistent_simplices(), 0u);
  EXPECT_EQ(tc.points().coordinates(), torus.coordinates());
  EXPECT_EQ(SC::betti_numbers(tc.complex()), (Betti{1, 2, 1}));
}

TEST(TangentialComplex, PointsReadThroughAPointMap)
{
  // As CGAL's point-set functions: a range of (point, label) pairs, read
  // through a point map, gives the complex of the points themselves.
  using K3 = CGAL::Epick_d<CGAL::Dimension_tag<3>>;
  using Labeled = std::pair<K3::Point_d, std::string>;
  const SC::Point_cloud_d torus = mr_test::read_gudhi("tore3D_1307.off");
  std::vector<K3::Point_d> points;
  std::vector<Labeled> labeled;
  for(std::size_t i = 0; i < torus.size(); ++i) {
    points.emplace_back(torus.point(i), torus.point(i) + 3);
    labeled.emplace_back(points.back(), "p" + std::to_string(i));
  }
  TC::Tangential_complex<K3> plain(points, 2), mapped(labeled, 2, TC::parameters::point_map(CGAL::First_of_pair_property_map<Labeled>()));
  plain.compute_tangential_complex();
  mapped.compute_tangential_complex();
  EXPECT_EQ(mapped.points().coordinates(), torus.coordinates());
  for(std::size_t i = 0; i < torus.size(); ++i) ASSERT_EQ(mapped.star(i), plain.star(i)) << "star " << i;
  SC::Abstract_simplicial_complex c = TC::reconstruct_with_tangential_complex<CGAL::Sequential_tag, K3>(
    labeled, 2, TC::parameters::point_map(CGAL::First_of_pair_property_map<Labeled>()));
  EXPECT_EQ(SC::betti_numbers(c), (Betti{1, 2, 1}));
  EXPECT_EQ(c.number_of_vertices(), torus.size());
}

TEST(TangentialComplex, CancellationLeavesTheObjectValid)
{
  SC::Point_cloud_d torus = jittered_flat_torus(30, 0.2, 12);
  std::vector<std::string> phases;
  SC::Progress_callback stop_halfway = [&](const SC::Progress& p) {
    phases.push_back(p.phase);
    return p.fraction() < 0.5;
  };
  TC::Tangential_complex<> tc(torus, 2, TC::parameters::callback(stop_halfway));
  try {
    tc.compute_tangential_complex();
    FAIL() << "not cancelled";
  } catch(const SC::Cancelled& e) {
    EXPECT_STREQ(e.what(), "cancelled during the stars phase");
  }
  EXPECT_FALSE(tc.is_computed());
  EXPECT_EQ(phases.front(), "stars");
  EXPECT_LT(phases.size(), 60u);  // about one call a percent, not one a point
}

TEST(TangentialComplex, BadArguments)
{
  SC::Point_cloud_d sphere = SC::sample_sphere(50, 2, 1., 13);
  EXPECT_EQ(message([&] { TC::Tangential_complex<> tc(sphere, 3); }),
            "the intrinsic dimension k = 3 must be smaller than the ambient dimension D = 3");
  EXPECT_EQ(message([&] { TC::Tangential_complex<> tc(sphere, 0); }), "the intrinsic dimension must be at least 1, got 0");
  SC::Point_cloud_d three(3);
  for(int i = 0; i < 3; ++i) three.push_back(sphere.point(i));
  EXPECT_EQ(message([&] { TC::Tangential_complex<> tc(three, 2); }),
            "a tangential complex of dimension 2 needs at least 4 points, got 3");
  SC::Point_cloud_d with_nan(3);
  for(std::size_t i = 0; i < sphere.size(); ++i) {
    std::vector<double> p(sphere.point(i), sphere.point(i) + 3);
    if(i == 7) p[1] = std::nan("");
    with_nan.push_back(p);
  }
  EXPECT_EQ(message([&] { TC::Tangential_complex<> tc(with_nan, 2); }), "point 7 has a coordinate that is not finite");
  SC::Point_cloud_d duplicated = sphere;
  duplicated.push_back(sphere.point(9));
  EXPECT_EQ(message([&] {
              TC::Tangential_complex<> tc(duplicated, 2);
              tc.compute_tangential_complex();
            }),
            "points 9 and 50 are identical: remove duplicate points first");
}

// Hostile input: each gets a result equal to the well-scaled one, or a specific error.
TEST(TangentialComplex, DegenerateAndExtremeInput)
{
  auto build = [](const SC::Point_cloud_d& points, int k) {
    TC::Tangential_complex<> tc(points, k);
    tc.compute_tangential_complex();
  };
  auto cloud = [](std::size_t D, const std::vector<std::vector<double>>& rows) {
    SC::Point_cloud_d c(D);
    for(const auto& r : rows) c.push_back(r);
    return c;
  };
  std::vector<std::vector<double>> same(10, {1., 1., 1.}), line, flat, tiny;
  for(int t = 0; t < 30; ++t) line.push_back({double(t), 2. * t, 3. * t});
  for(int t = 0; t < 30; ++t) flat.push_back({double(t % 6), double(t / 6), 0., 0.});
  SC::Point_cloud_d sphere = SC::sample_sphere(400, 2, 1., 21);
  for(std::size_t i = 0; i < 20; ++i) tiny.push_back({sphere.point(i)[0] * 1e-300, sphere.point(i)[1] * 1e-300, sphere.point(i)[2] * 1e-300});
  EXPECT_EQ(message([&] { build(cloud(3, same), 2); }), "all 10 points are identical: nothing to reconstruct");
  EXPECT_EQ(message([&] { build(cloud(3, line), 2); }),
            "the points are collinear: their affine span has dimension 1, smaller than the intrinsic dimension k = 2");
  EXPECT_EQ(message([&] { build(cloud(4, flat), 3); }),
            "their affine span has dimension 2, smaller than the intrinsic dimension k = 3");
  const std::string underflow = message([&] { build(cloud(3, tiny), 2); });
  EXPECT_EQ(underflow.substr(0, 11), "points 0 an");
  EXPECT_NE(underflow.find(" differ, but their squared distance underflows to 0 in double precision: rescale the points"),
            std::string::npos) << underflow;
  SC::Point_cloud_d huge = sphere;
  huge.point_data(5)[2] = -1e300;
  EXPECT_EQ(message([&] { build(huge, 2); }),
            "point 5 has the coordinate -1e+300: squared distances overflow beyond 5.7735e+149; rescale the points");
  // A planar grid (every square cocircular) is a disk; a line for k = 1 is fine.
  std::vector<std::vector<double>> grid;
  for(int i = 0; i < 8; ++i)
    for(int j = 0; j < 8; ++j) grid.push_back({double(i), double(j), 0.});
  TC::Tangential_complex<> disk(cloud(3, grid), 2);
  disk.compute_tangential_complex();
  disk.remove_inconsistencies();
  EXPECT_EQ(disk.number_of_inconsistent_simplices(), 0u);
  EXPECT_EQ(SC::betti_numbers(disk.complex()), (Betti{1, 0, 0}));
  TC::Tangential_complex<> segment(cloud(3, line), 1);
  segment.compute_tangential_complex();
  EXPECT_EQ(segment.number_of_inconsistent_simplices(), 0u);
  EXPECT_EQ(segment.complex().f_vector(), (std::vector<std::size_t>{30, 29}));
  // Scaled by 1e100 and 1e-100, the sphere has the same stars.
  auto stars = [](const SC::Point_cloud_d& points) {
    TC::Tangential_complex<> tc(points, 2);
    tc.compute_tangential_complex();
    std::vector<decltype(tc.star(0))> all;
    for(std::size_t i = 0; i < tc.number_of_points(); ++i) all.push_back(tc.star(i));
    return all;
  };
  const auto reference = stars(sphere);
  for(double scale : {1e100, 1e-100}) {
    SC::Point_cloud_d scaled(3);
    for(std::size_t i = 0; i < sphere.size(); ++i)
      scaled.push_back(std::vector<double>{sphere.point(i)[0] * scale, sphere.point(i)[1] * scale, sphere.point(i)[2] * scale});
    EXPECT_EQ(stars(scaled), reference) << "scale " << scale;
  }
}

TEST(TangentialComplex, OwnCallbackTagNotCgals)
{
  // The package's callback takes a Progress; CGAL's callback, a bool(double),
  // is another tag, which the package refuses at compile time (a
  // static_assert in its functions) instead of ignoring it.
  const SC::Progress_callback ours = [](const SC::Progress&) { return true; };
  const std::function<bool(double)> cgals = [](double) { return true; };
  static_assert(!SC::internal::has_cgal_callback<decltype(TC::parameters::callback(ours))>());
  static_assert(!SC::internal::has_cgal_callback<decltype(TC::parameters::star_reach(4.).callback(ours))>());
  static_assert(SC::internal::has_cgal_callback<decltype(CGAL::parameters::callback(cgals))>());
  // And the package's callback is the one its functions call (the
  // cancellation tests stop a computation through it).
  int calls = 0;
  SC::Point_cloud_d torus = jittered_flat_torus(10, 0.2, 3);
  TC::Tangential_complex<> tc(torus, 2, TC::parameters::callback(SC::Progress_callback([&](const SC::Progress&) {
                                ++calls;
                                return true;
                              })));
  tc.compute_tangential_complex();
  EXPECT_GT(calls, 0);
}
