// Building blocks of the inconsistency removal on hand-made or raw input:
// the skyline, flip weights, hole filling (by search and from a chart), local Delaunay faces, simplex
// shapes, epsilon-nets, and the repair's parallel run against its
// sequential one. (The removal itself: test_inconsistency_removal.cpp.)
#include <CGAL/Tangential_complex_reconstruction.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Chart_filling.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Flip_weight.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Hole_filling.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Local_delaunay_faces.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Patch_orientability.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Power_center.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Rim_parts.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_consistency.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_repair.h>
#include <CGAL/Simplicial_complex_d/internal/Skyline.h>

#include <CGAL/Simplicial_complex_d.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>
#include <CGAL/Simplicial_complex_d/Sparse_sample.h>

#include <gtest/gtest.h>

#include "../common/test_data.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;
using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;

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

TEST(HoleFilling, AFillingWithACrossCapIsNotOrientable)
{
  using TC::internal::is_orientable_patch;
  using Key = std::vector<std::uint32_t>;
  // A hexagon 0..5 around a hole: the ring of six triangles to an outer hexagon 6..11.
  std::vector<Key> ring;
  for(std::uint32_t i = 0; i < 6; ++i) {
    const std::uint32_t j = (i + 1) % 6;
    Key a{i, j, 6 + i}, b{j, 6 + i, 6 + j};
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    ring.push_back(a);
    ring.push_back(b);
  }
  // A fan from the center 12 closes it into a disk.
  std::vector<Key> disk;
  for(std::uint32_t i = 0; i < 6; ++i) {
    Key t{i, (i + 1) % 6, 12};
    std::sort(t.begin(), t.end());
    disk.push_back(t);
  }
  EXPECT_TRUE(is_orientable_patch(ring, disk));
  // A cross-cap glued in place of the disk: the 5-vertex Moebius band
  // (i, i+1, i+2 mod 5), whose boundary is one cycle, is not orientable.
  EXPECT_FALSE(is_orientable_patch({}, {{0, 1, 2}, {1, 2, 3}, {2, 3, 4}, {0, 3, 4}, {0, 1, 4}})) << "Moebius band";
  EXPECT_TRUE(is_orientable_patch({}, {{0, 1, 2}, {1, 2, 3}, {2, 3, 4}, {3, 4, 5}})) << "a strip";
  EXPECT_FALSE(is_orientable_patch({}, {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}})) << "an edge in three triangles";
}

namespace {

// A sphere of radius 1 triangulated by latitude rings: the north pole 0,
// `rings` rings of `m` points, the south pole last; each triangle sorted.
struct Ring_sphere
{
  SC::Point_cloud_d points{3};
  std::vector<TC::internal::Simplex_key> triangles;
  std::vector<double> squared_spacing;  // the ring's spacing, squared
  int rings, m;

  Ring_sphere(int rings_, int m_) : rings(rings_), m(m_)
  {
    const double pi = 3.14159265358979323846;
    points.push_back(std::vector<double>{0, 0, 1});
    for(int r = 1; r <= rings; ++r)
      for(int j = 0; j < m; ++j) {
        const double theta = pi * r / (rings + 1), phi = 2 * pi * (j + 0.5 * (r % 2)) / m;
        points.push_back(std::vector<double>{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
      }
    points.push_back(std::vector<double>{0, 0, -1});
    const std::uint32_t south = std::uint32_t(rings * m + 1);
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      TC::internal::Simplex_key t{a, b, c};
      std::sort(t.begin(), t.end());
      triangles.push_back(t);
    };
    for(int j = 0; j < m; ++j) {
      add(0, at(1, j), at(1, j + 1));
      add(south, at(rings, j), at(rings, j + 1));
      for(int r = 1; r < rings; ++r) {
        // Odd rings are turned by half a step: each quad split along its short diagonal.
        if(r % 2) {
          add(at(r, j), at(r + 1, j), at(r + 1, j + 1));
          add(at(r, j), at(r, j + 1), at(r + 1, j + 1));
        } else {
          add(at(r, j), at(r + 1, j), at(r, j + 1));
          add(at(r, j + 1), at(r + 1, j), at(r + 1, j + 1));
        }
      }
    }
    squared_spacing.assign(points.size(), std::pow(2 * pi / m, 2));
  }
  std::uint32_t at(int r, int j) const { return std::uint32_t(1 + (r - 1) * m + ((j % m) + m) % m); }
};

// The hole left by removing the triangles with a vertex in `cut` (into
// `removed`, sorted), as the repair cuts one out: its vertices, the kept
// triangles at them, the open edges.
TC::internal::Hole hole_of(const Ring_sphere& s, const std::set<std::uint32_t>& cut, std::vector<TC::internal::Simplex_key>& removed)
{
  using Key = TC::internal::Simplex_key;
  TC::internal::Hole hole;
  hole.k = 2;
  std::set<std::uint32_t> vertices;
  for(const Key& t : s.triangles)
    if(std::any_of(t.begin(), t.end(), [&](std::uint32_t v) { return cut.count(v) != 0; })) {
      removed.push_back(t);
      vertices.insert(t.begin(), t.end());
    }
  std::sort(removed.begin(), removed.end());
  hole.vertices.assign(vertices.begin(), vertices.end());
  std::map<Key, int> degree;
  for(const Key& t : s.triangles)
    if(!std::binary_search(removed.begin(), removed.end(), t) &&
       std::any_of(t.begin(), t.end(), [&](std::uint32_t v) { return vertices.count(v) != 0; })) {
      hole.kept.push_back(t);
      for(const Key& e : TC::internal::facets_of(t)) ++degree[e];
    }
  for(const auto& e : degree)
    if(e.second == 1 && vertices.count(e.first[0]) && vertices.count(e.first[1])) hole.open_faces.push_back(e.first);
  return hole;
}

// The sphere with `removed` replaced by `filling`: its manifold report.
SC::Manifold_report refilled(const Ring_sphere& s, const std::vector<TC::internal::Simplex_key>& removed,
                             const std::vector<TC::internal::Simplex_key>& filling)
{
  SC::Abstract_simplicial_complex c;
  for(const auto& t : s.triangles)
    if(!std::binary_search(removed.begin(), removed.end(), t)) c.insert(t);
  for(const auto& t : filling) c.insert(t);
  return SC::manifold_report(c, 2);
}

} // namespace

TEST(ChartFilling, CapWiderThanAHemisphereIsFilledAsADisk)
{
  // The cap of 8 of 11 rings: no plane projects it one to one, yet the
  // chart fills it, every vertex in, no long simplex.
  Ring_sphere s(11, 24);
  EXPECT_EQ(refilled(s, {}, {}).betti_numbers, (Betti{1, 0, 1}));
  std::set<std::uint32_t> cut{0};
  for(int r = 1; r <= 7; ++r)
    for(int j = 0; j < s.m; ++j) cut.insert(s.at(r, j));
  std::vector<TC::internal::Simplex_key> removed;
  TC::internal::Hole hole = hole_of(s, cut, removed);
  TC::internal::Chart_filling chart(s.points, hole, removed, &s.squared_spacing);
  ASSERT_EQ(chart.cycles().size(), 1u);
  EXPECT_EQ(chart.cycles()[0].size(), std::size_t(s.m));
  const std::vector<TC::internal::Simplex_key> filling = chart.fill();
  ASSERT_FALSE(filling.empty());
  const SC::Manifold_report r = refilled(s, removed, filling);
  EXPECT_TRUE(r.is_manifold());
  EXPECT_EQ(r.betti_numbers, (Betti{1, 0, 1}));
  std::set<std::uint32_t> covered;
  for(const auto& t : filling) covered.insert(t.begin(), t.end());
  EXPECT_TRUE(std::includes(covered.begin(), covered.end(), cut.begin(), cut.end()));
  // Without edges to place them, the inner vertices are left out: the chart
  // of the rim alone closes the hole with long chords, which are refused.
  EXPECT_TRUE(TC::internal::Chart_filling(s.points, hole, {}, &s.squared_spacing).fill().empty());
}

TEST(ChartFilling, BandAroundTheSphereIsAnAnnulus)
{
  // Rings 4 to 8 cut out: two rim cycles, which only the band joins.
  Ring_sphere s(11, 24);
  std::set<std::uint32_t> cut;
  for(int r = 4; r <= 8; ++r)
    for(int j = 0; j < s.m; ++j) cut.insert(s.at(r, j));
  std::vector<TC::internal::Simplex_key> removed;
  TC::internal::Hole hole = hole_of(s, cut, removed);
  TC::internal::Chart_filling chart(s.points, hole, removed, &s.squared_spacing);
  ASSERT_EQ(chart.cycles().size(), 2u);
  const std::vector<TC::internal::Simplex_key> filling = chart.fill();
  ASSERT_FALSE(filling.empty());
  EXPECT_TRUE(TC::internal::is_planar_filling(filling, 2));
  EXPECT_FALSE(TC::internal::is_planar_filling(filling, 2, true)) << "an annulus, not disks";
  const SC::Manifold_report r = refilled(s, removed, filling);
  EXPECT_TRUE(r.is_manifold());
  EXPECT_EQ(r.betti_numbers, (Betti{1, 0, 1}));
  // Filled apart, its cycles are too long to be small polygons.
  EXPECT_TRUE(chart.fill(true).empty());
}

TEST(ChartFilling, LongStripIsFilledWithShortTriangles)
{
  // Two columns of 9 rings: a strip 2 spacings wide and 10 long, whose
  // chart is a disk; its Delaunay triangles span it as long chords, which
  // the flips shorten.
  Ring_sphere s(11, 24);
  std::set<std::uint32_t> cut;
  for(int r = 2; r <= 10; ++r)
    for(int j = 0; j < 2; ++j) cut.insert(s.at(r, j));
  std::vector<TC::internal::Simplex_key> removed;
  TC::internal::Hole hole = hole_of(s, cut, removed);
  TC::internal::Chart_filling chart(s.points, hole, removed, &s.squared_spacing);
  ASSERT_EQ(chart.cycles().size(), 1u);
  const std::vector<TC::internal::Simplex_key> filling = chart.fill();
  ASSERT_FALSE(filling.empty());
  const SC::Manifold_report r = refilled(s, removed, filling);
  EXPECT_TRUE(r.is_manifold());
  EXPECT_EQ(r.betti_numbers, (Betti{1, 0, 1}));
  for(const auto& t : filling)
    EXPECT_FALSE(TC::internal::is_long_simplex(s.points, s.squared_spacing, t.data(), 3, 2.));
}

TEST(RimParts, IslandsAreTakenInAndJoinedRimsAreNotApart)
{
  // Each vertex's star: its triangles of the ring sphere, all consistent.
  Ring_sphere s(11, 24);
  std::vector<std::vector<std::uint32_t>> stars(s.points.size());
  for(const auto& t : s.triangles)
    for(std::uint32_t v : t) stars[v].insert(stars[v].end(), t.begin(), t.end());
  for(auto& star : stars) TC::internal::sort_flat_simplices(star, 3);
  const TC::internal::Rim_parts parts(stars, 3, [](const TC::internal::Simplex_key&) { return true; });
  auto ring = [&](int r, std::set<std::uint32_t>& cut) {
    for(int j = 0; j < s.m; ++j) cut.insert(s.at(r, j));
  };
  {
    // Rings 3 to 5 and a point of ring 6 cut out (the outer rim is then the
    // longest cycle): the pole and rings 1 and 2 (49 points) are an island
    // inside the hole, which it takes in; the rest of the sphere is not.
    std::set<std::uint32_t> cut{s.at(6, 0)};
    for(int r = 3; r <= 5; ++r) ring(r, cut);
    std::vector<TC::internal::Simplex_key> removed;
    const TC::internal::Hole hole = hole_of(s, cut, removed);
    const auto cycles = TC::internal::rim_cycles(hole);
    ASSERT_EQ(cycles.size(), 2u);
    EXPECT_TRUE(parts.apart(cycles, std::set<TC::internal::Simplex_key>(removed.begin(), removed.end())));
    std::set<std::uint32_t> vertices(hole.vertices.begin(), hole.vertices.end());
    std::set<TC::internal::Simplex_key> removed_set(removed.begin(), removed.end());
    ASSERT_TRUE(parts.take_in_islands(hole, vertices, removed_set));
    EXPECT_TRUE(vertices.count(0)) << "the pole";
    EXPECT_EQ(removed_set.size(), removed.size() + std::size_t(3 * s.m)) << "the island's triangles: the pole's fan and rings 1-2";
  }
  {
    // Ring 6 cut out: both sides hold more than island_vertices points (121).
    std::set<std::uint32_t> cut;
    ring(6, cut);
    std::vector<TC::internal::Simplex_key> removed;
    const TC::internal::Hole hole = hole_of(s, cut, removed);
    std::set<std::uint32_t> vertices(hole.vertices.begin(), hole.vertices.end());
    std::set<TC::internal::Simplex_key> removed_set(removed.begin(), removed.end());
    EXPECT_FALSE(parts.take_in_islands(hole, vertices, removed_set));
    EXPECT_EQ(removed_set.size(), removed.size());
  }
  {
    // Two small holes far apart, as one hole: the sphere joins their rims.
    std::set<std::uint32_t> cut{s.at(3, 0), s.at(9, 12)};
    std::vector<TC::internal::Simplex_key> removed;
    const TC::internal::Hole hole = hole_of(s, cut, removed);
    const auto cycles = TC::internal::rim_cycles(hole);
    ASSERT_EQ(cycles.size(), 2u);
    EXPECT_FALSE(parts.apart(cycles, std::set<TC::internal::Simplex_key>(removed.begin(), removed.end())));
  }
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

TEST(StarRepair, ParallelRunIsTheSequentialOne)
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
    EXPECT_EQ(a.chart_fillings, b.chart_fillings);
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

// A flat grid whose stars agree but in two places 7 spacings apart: a square
// whose diagonal two of its corners' stars flip, and one star with a long
// triangle (a fan across a crease) to a corner of that square and a far
// point. The long triangle brings only the vertex whose star has it: two
// regions, each repaired, where one hole over both places was tried before.
TEST(StarRepair, ALongTriangleDoesNotJoinFarRegions)
{
  constexpr std::uint32_t side = 14;
  const SC::Point_cloud_d grid = mr_test::flat_grid(side);
  auto id = [&](std::uint32_t i, std::uint32_t j) { return i + side * j; };
  std::vector<std::vector<std::uint32_t>> stars(grid.size());
  auto add = [&](std::vector<std::uint32_t> t, std::initializer_list<std::uint32_t> to) {
    std::sort(t.begin(), t.end());
    for(std::uint32_t v : to) stars[v].insert(stars[v].end(), t.begin(), t.end());
  };
  const std::uint32_t a = id(3, 3), b = id(4, 3), c = id(4, 4), d = id(3, 4);  // the flipped square
  for(std::uint32_t j = 0; j + 1 < side; ++j)
    for(std::uint32_t i = 0; i + 1 < side; ++i) {
      const std::uint32_t p = id(i, j), q = id(i + 1, j), r = id(i + 1, j + 1), s = id(i, j + 1);
      if(p == a) {  // a and c see the diagonal a-c, b and d the diagonal b-d
        add({a, b, c}, {a, c});
        add({a, c, d}, {a, c});
        add({a, b, d}, {b, d});
        add({b, c, d}, {b, d});
        continue;
      }
      add({p, q, r}, {p, q, r});
      add({p, r, s}, {p, r, s});
    }
  const std::uint32_t fan = id(10, 6), far = id(10, 12);
  add({a, fan, far}, {fan});
  for(auto& star : stars) TC::internal::sort_flat_simplices(star, 3);
  const std::vector<std::uint32_t> inconsistent = TC::internal::inconsistent_simplices<CGAL::Sequential_tag>(stars, 3);
  ASSERT_EQ(inconsistent.size(), 5u * 3u);
  const std::vector<double> squared_spacing(grid.size(), 1.);
  TC::internal::Repair_settings settings{false, nullptr};
  settings.squared_spacing = &squared_spacing;
  TC::internal::Star_repair repair(grid, stars, 2, {}, {}, settings);
  const TC::internal::Repair_outcome outcome = repair.run<CGAL::Sequential_tag>(inconsistent);
  EXPECT_EQ(outcome.regions, 2u);
  EXPECT_EQ(outcome.repaired_regions, 2u);
  EXPECT_TRUE(TC::internal::inconsistent_simplices<CGAL::Sequential_tag>(stars, 3).empty());
  EXPECT_FALSE(TC::internal::flat_contains(stars[fan], std::vector<std::uint32_t>{a, fan, far}.data(), 3));
}
