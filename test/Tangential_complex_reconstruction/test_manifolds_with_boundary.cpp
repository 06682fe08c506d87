// Manifolds with boundary, with default options: the stars of boundary points
// are partial and local, the complex is a manifold with the right Betti
// numbers and the right boundary, nothing is closed over; closed samples keep
// their result and have no boundary; fillings that add a handle are refused.
#include <CGAL/Tangential_complex_reconstruction.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Consistent_part_extraction.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Hole_filling.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Long_simplex.h>

#include <CGAL/Simplicial_complex_d.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples_with_boundary.h>

#include <CGAL/Simplicial_complex_d/internal/Random_source.h>

#include <gtest/gtest.h>

#include "../common/sanitizers.h"
#include "../common/test_data.h"

#include <cmath>
#include <string>

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;
using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;
using Betti = std::vector<std::size_t>;
using Complex = TC::Tangential_complex<Kernel, CGAL::Parallel_tag>;

namespace {


// The defaults a user gets: a 60 s limit, as the tool's.
template <class NP = CGAL::parameters::Default_named_parameters>
std::unique_ptr<Complex> reconstructed(const SC::Point_cloud_d& points, int k,
                                       const NP& np = CGAL::parameters::default_values())
{
  auto tc = std::make_unique<Complex>(points, k);
  tc->compute_tangential_complex();
  tc->remove_inconsistencies(np);
  return tc;
}

// A manifold with the Betti numbers `betti` whose boundary has the Betti
// numbers `boundary` (empty: no boundary).
void expect_manifold(const Complex& tc, int k, const Betti& betti, const Betti& boundary, const std::string& what)
{
  EXPECT_EQ(tc.number_of_inconsistent_simplices(), 0u) << what;
  const SC::Manifold_report r = SC::manifold_report(tc.complex(), k);
  EXPECT_TRUE(r.is_manifold()) << what << ": " << r.pseudomanifold.reason << r.combinatorial_manifold.reason;
  EXPECT_EQ(r.betti_numbers, betti) << what;
  EXPECT_EQ(r.has_boundary(), !boundary.empty()) << what;
  EXPECT_EQ(r.boundary_betti_numbers, boundary) << what;
  EXPECT_EQ(tc.statistics().repair_retriangulated_regions, 0u) << what;  // nothing closed over
  // With a reach of 5 spacings a few rim simplices are long, and the report says so; nothing else.
  for(const std::string& w : tc.statistics().warnings)
    EXPECT_NE(w.find("times the local sample spacing"), std::string::npos) << what << ": " << w;
}

} // namespace

TEST(ManifoldsWithBoundary, SurfacesWithDefaultOptions)
{
  auto hemisphere = reconstructed(SC::sample_hemisphere(5000, 2, 1., 11), 2);
  expect_manifold(*hemisphere, 2, Betti{1, 0, 0}, Betti{1, 1}, "hemisphere");
  // Boundary stars are partial and stay local (they grew to all 5000 points before).
  EXPECT_GT(hemisphere->statistics().truncated_stars, 50u);
  EXPECT_LT(hemisphere->statistics().max_star_neighbors, 2500u);
  EXPECT_EQ(hemisphere->statistics().incomplete_stars, 0u);

  const SC::Point_cloud_d disk = SC::sample_annulus(5000, 0., 1., 12);
  expect_manifold(*reconstructed(SC::random_isometric_embedding(disk, 3, 13), 2), 2, Betti{1, 0, 0}, Betti{1, 1},
                  "disk in R^3");
  expect_manifold(*reconstructed(SC::random_isometric_embedding(disk, 10, 14), 2), 2, Betti{1, 0, 0}, Betti{1, 1},
                  "disk in R^10");
  const SC::Point_cloud_d annulus = SC::sample_annulus(5000, 0.5, 1., 15);
  expect_manifold(*reconstructed(SC::random_isometric_embedding(annulus, 3, 16), 2), 2, Betti{1, 1, 0}, Betti{2, 2},
                  "annulus");
  expect_manifold(*reconstructed(SC::sample_cylinder(5000, 1., 1., 17), 2), 2, Betti{1, 1, 0}, Betti{2, 2}, "cylinder");
  expect_manifold(*reconstructed(SC::sample_moebius_band(5000, 1., 0.4, 18), 2), 2, Betti{1, 1, 0}, Betti{1, 1},
                  "Moebius band");
  expect_manifold(*reconstructed(SC::random_isometric_embedding(SC::sample_hemisphere(5000, 2, 1., 22), 50, 23), 2), 2,
                  Betti{1, 0, 0}, Betti{1, 1}, "hemisphere in R^50");
  expect_manifold(*reconstructed(SC::random_isometric_embedding(SC::sample_moebius_band(5000, 1., 0.4, 24), 20, 25), 2),
                  2, Betti{1, 1, 0}, Betti{1, 1}, "Moebius band in R^20");
  expect_manifold(*reconstructed(SC::sample_half_flat_torus(5000, 19), 2), 2, Betti{1, 1, 0}, Betti{2, 2},
                  "half flat torus in R^4");
  expect_manifold(*reconstructed(SC::sample_sphere_with_three_holes(5000, 0.5, 20), 2), 2, Betti{1, 2, 0},
                  Betti{3, 3}, "sphere with three holes");
}

TEST(ManifoldsWithBoundary, AHalfThreeSphere)
{
  MR_SKIP_UNDER_SANITIZERS("3 minutes there");
  // k = 3: a 3-ball in R^4, its boundary a 2-sphere.
  auto ball = reconstructed(SC::sample_hemisphere(2500, 3, 1., 21), 3);  // 5000 take 14 s, 7 min under ASan
  expect_manifold(*ball, 3, Betti{1, 0, 0, 0}, Betti{1, 0, 1}, "half 3-sphere");
  EXPECT_GT(ball->statistics().trimmed_rim_simplices + ball->statistics().added_rim_simplices, 0u);
}

TEST(ManifoldsWithBoundary, TheMoebiusBandIsNotOrientable)
{
  auto band = reconstructed(SC::sample_moebius_band(5000, 1., 0.4, 18), 2);
  const SC::Manifold_report r = SC::manifold_report(band->complex(), 2);
  EXPECT_FALSE(r.orientable.passed);
  EXPECT_EQ(r.boundary_components, 1u);
}

TEST(ManifoldsWithBoundary, ClosedSamplesHaveNoBoundary)
{
  // Dense closed samples: no star is truncated, so nothing changes there; none looks noisy.
  for(const char* name : {"tore3D_1307.off", "sphere3D_2646.off", "Kl.off"}) {
    auto tc = reconstructed(mr_test::read_gudhi(name), 2);
    EXPECT_EQ(tc->statistics().truncated_stars, 0u) << name;
    EXPECT_LT(tc->statistics().normal_spread, TC::Statistics::noisy_spread) << name;
    const SC::Manifold_report r = SC::manifold_report(tc->complex(), 2);
    EXPECT_TRUE(r.is_manifold()) << name;
    EXPECT_FALSE(r.has_boundary()) << name;
    EXPECT_TRUE(r.boundary_betti_numbers.empty()) << name;
  }
}

// Samples no rule was tuned on: a surface of genus 2 and a flat torus 19
// times denser on one side than on the other; closed manifolds with their
// Betti numbers, with default options.
TEST(ManifoldsWithBoundary, GenusTwoAndADensityGradient)
{
  expect_manifold(*reconstructed(SC::sample_double_torus(8000, 101), 2), 2, Betti{1, 4, 1}, Betti{}, "double torus");
  expect_manifold(*reconstructed(SC::sample_flat_torus_with_density_gradient(8000, 19., 101), 2), 2, Betti{1, 2, 1}, Betti{},
                  "flat torus with a 19x density gradient");
}

TEST(ManifoldsWithBoundary, RandomClosedSamplesAreNotTruncated)
{
  // Random samples have gaps; a reach of 5 spacings leaves their stars whole.
  for(std::uint64_t seed : {3, 31, 32}) {
    Complex sphere(SC::sample_sphere(2000, 2, 1., seed), 2);
    sphere.compute_tangential_complex();
    EXPECT_EQ(sphere.statistics().truncated_stars, 0u) << "sphere, seed " << seed;
  }
  Complex circle(SC::random_isometric_embedding(SC::sample_circle(2000, 1., 33), 100, 34), 1);
  circle.compute_tangential_complex();
  EXPECT_EQ(circle.statistics().truncated_stars, 0u) << "circle in R^100";
  Complex klein(SC::sample_klein_bottle(10000, 2., 1., 35), 2);
  klein.compute_tangential_complex();
  EXPECT_EQ(klein.statistics().truncated_stars, 0u) << "Klein bottle in R^4";
}

TEST(ManifoldsWithBoundary, AnArcIsOneCurveWithTwoEnds)
{
  // k = 1: 2000 random points of a helical arc.
  SC::Point_cloud_d arc(3);
  const SC::Point_cloud_d circle = SC::sample_circle(2000, 1., 36);
  for(std::size_t i = 0; i < circle.size(); ++i) {
    const double t = 0.75 * (std::atan2(circle.point(i)[1], circle.point(i)[0]) + 3.14159265358979);  // in [0, 1.5 pi)
    const double p[3] = {std::cos(t), std::sin(t), 0.3 * t};
    arc.push_back(p);
  }
  expect_manifold(*reconstructed(arc, 1), 1, Betti{1, 0}, Betti{2}, "helical arc");
}

TEST(ManifoldsWithBoundary, TheBunnyIsASphereByDefault)
{
  // The stars disagree over the bunny's ears, which bend back within a few
  // spacings and truncate stars there; the sample shows no rim around them
  // (few of the region's points leave an angular gap), so the region is
  // repaired by default: a sphere, every point in it, said retriangulated.
  const SC::Point_cloud_d bunny = mr_test::read_gudhi("bunny_5000.off");
  for(bool closed : {false, true}) {
    auto tc = reconstructed(bunny, 2, TC::parameters::closed_manifold(closed));
    const std::string what = closed ? "bunny, closed_manifold" : "bunny, defaults";
    EXPECT_EQ(tc->number_of_inconsistent_simplices(), 0u) << what;
    const TC::Statistics& s = tc->statistics();
    EXPECT_EQ(s.repair_boundary_regions, 0u) << what;
    const TC::Consistent_part whole = tc->consistent_part();  // nothing to cut: the whole complex
    EXPECT_TRUE(whole.complete) << what;
    EXPECT_TRUE(whole.regions.empty()) << what;
    EXPECT_EQ(whole.complex.f_vector(), tc->complex().f_vector()) << what;
    const SC::Manifold_report r = SC::manifold_report(tc->complex(), 2);
    EXPECT_TRUE(r.is_manifold()) << what;
    EXPECT_EQ(r.betti_numbers, (Betti{1, 0, 1})) << what;
    EXPECT_GT(s.repair_retriangulated_regions, 0u) << what;
    // A vertex the retriangulation leaves out is put back or counted: none lost silently.
    EXPECT_EQ(tc->complex().number_of_vertices() + s.repair_left_out_vertices, bunny.size()) << what;
    EXPECT_NE(std::find_if(s.warnings.begin(), s.warnings.end(), [](const std::string& w) {
                return w.find("regions were retriangulated") != std::string::npos;
              }), s.warnings.end()) << what;
  }
}

TEST(ManifoldsWithBoundary, APartialAnswerSaysWhereItWasCut)
{
  // A torus with a hole 13 spacings across: the stars disagree on the
  // hole's rim, where every point leaves an angular gap; the region is left
  // as it is by default, and the report says so.
  const SC::Point_cloud_d torus =
    mr_test::read_points(std::string(MR_SOURCE_DIR) + "/test/Tangential_complex_reconstruction/data/punctured_torus_3000.txt");
  // A limit far beyond what the removal needs: it stops by itself when the moves no longer help.
  auto open = reconstructed(torus, 2, TC::parameters::maximum_running_time(60.));
  EXPECT_GT(open->number_of_inconsistent_simplices(), 0u);
  EXPECT_GT(open->statistics().repair_boundary_regions, 0u);  // regions at the sample's rim, left open
  const std::vector<std::string>& w = open->statistics().warnings;
  ASSERT_FALSE(w.empty());
  EXPECT_NE(std::find_if(w.begin(), w.end(), [](const std::string& s) {
              return s.find("inconsistent simplices are left") != std::string::npos;
            }), w.end());
  EXPECT_FALSE(open->statistics().removal_time_limit_reached);
  // The part the stars agree on: a manifold with boundary, said partial, and where it was cut.
  const TC::Consistent_part part = open->consistent_part();
  EXPECT_FALSE(part.complete);
  const SC::Manifold_report p = SC::manifold_report(part.complex, 2);
  EXPECT_TRUE(p.is_manifold()) << p.pseudomanifold.reason << p.combinatorial_manifold.reason;
  EXPECT_TRUE(p.has_boundary());
  EXPECT_EQ(p.betti_numbers, (Betti{1, 2, 0}));
  ASSERT_FALSE(part.regions.empty());
  std::size_t cut = 0;
  for(const TC::Cut_region& region : part.regions) {
    cut += region.simplices;
    EXPECT_EQ(region.center.size(), 3u);
    EXPECT_GT(region.radius, 0.);
  }
  EXPECT_EQ(cut, part.cut_simplices);
  EXPECT_GE(part.regions.front().simplices, part.regions.back().simplices);
  // Every triangle kept, cut out in a region, or cut as long (the removal's end state decides which occur).
  EXPECT_EQ(part.complex.number_of_simplices(2) + part.cut_simplices + part.long_simplices_cut,
            open->complex().number_of_simplices(2));
  for(const auto& s : open->inconsistent_simplices())  // nothing the stars disagree on is kept
    EXPECT_FALSE(part.complex.find(s).has_value());
}

// Two squares side by side with a gap of about six spacings between them: the
// stars span the gap with long simplices, all of them agreeing. The
// consistent part cuts the long ones out (the gap becomes boundary: the two
// squares are no longer one disk), and keeps them when asked (closed).
TEST(ManifoldsWithBoundary, LongSimplicesAcrossAGapAreCutOut)
{
  SC::Point_cloud_d squares(3);
  SC::internal::Random_source random(3);
  while(squares.size() < 1900) {
    const double p[3] = {2 * random.uniform(), random.uniform(), 0.};
    if(std::abs(p[0] - 1) > 0.1) squares.push_back(p);
  }
  auto tc = reconstructed(squares, 2);
  EXPECT_EQ(tc->number_of_inconsistent_simplices(), 0u);
  ASSERT_GT(tc->statistics().long_simplices, 0u);
  const TC::Consistent_part kept = tc->consistent_part(true), cut = tc->consistent_part();
  EXPECT_EQ(kept.long_simplices_cut, 0u);
  EXPECT_EQ(kept.complex.f_vector(), tc->complex().f_vector());
  // The long ones, and the shorter ones across the gap with every vertex on its rims.
  EXPECT_GE(cut.long_simplices_cut, tc->statistics().long_simplices);
  const SC::Manifold_report whole = SC::manifold_report(kept.complex, 2), holed = SC::manifold_report(cut.complex, 2);
  EXPECT_EQ(whole.betti_numbers, (Betti{1, 0, 0}));  // the gap filled over: one disk
  EXPECT_TRUE(holed.is_manifold()) << holed.pseudomanifold.reason << holed.combinatorial_manifold.reason;
  EXPECT_GT(holed.boundary_components + holed.betti_numbers[0], 2u);  // the gap is boundary: a hole, or two squares
}

// A square with a slot four to six spacings wide: the stars span the slot with
// triangles of 1.5 to 3 local spacings, shorter than those cut as long or
// as spanning a hole, and one such bridge made the slot two holes. The
// triangles whose edges leave the sample at both ends on its rims are cut
// too: the slot is one hole.
TEST(ManifoldsWithBoundary, TrianglesAcrossASlotAreCutOut)
{
  for(const double half_width : {0.075, 0.09}) {  // a bridge across each without the cut (1 2 0)
    SC::Point_cloud_d slotted(3);
    SC::internal::Random_source random(3);
    while(slotted.size() < 1900) {
      const double p[3] = {2 * random.uniform(), random.uniform(), 0.};
      if(std::abs(p[0] - 1) > half_width || p[1] < 0.2 || p[1] > 0.8) slotted.push_back(p);
    }
    auto tc = reconstructed(slotted, 2);
    EXPECT_EQ(tc->number_of_inconsistent_simplices(), 0u) << half_width;
    const TC::Consistent_part part = tc->consistent_part();
    EXPECT_TRUE(part.complete) << half_width;
    const SC::Manifold_report report = SC::manifold_report(part.complex, 2);
    EXPECT_TRUE(report.is_manifold()) << report.pseudomanifold.reason << report.combinatorial_manifold.reason;
    EXPECT_EQ(report.betti_numbers, (Betti{1, 1, 0})) << half_width;
    EXPECT_EQ(report.boundary_components, 2u) << half_width;
  }
}

// Of the triangles across gaps, only those reached from the boundary of the
// complex or from another cut triangle are cut: on a grid, a strip of
// candidates from the border inwards, and a lone candidate inside (a void of
// the sample beside a rim) that would open a new hole.
TEST(ManifoldsWithBoundary, OnlyGapsReachedFromTheBoundaryAreCut)
{
  constexpr std::uint32_t side = 8;
  auto id = [&](std::uint32_t i, std::uint32_t j) { return i + side * j; };
  std::vector<std::uint32_t> flat;
  std::vector<char> cut, candidate;
  for(std::uint32_t j = 0; j + 1 < side; ++j)
    for(std::uint32_t i = 0; i + 1 < side; ++i)
      for(const std::uint32_t c : {id(i + 1, j), id(i, j + 1)}) {
        std::uint32_t t[3] = {id(i, j), c, id(i + 1, j + 1)};
        std::sort(t, t + 3);
        flat.insert(flat.end(), t, t + 3);
        candidate.push_back((i == 1 && j < 3) || (i == 5 && j == 5));  // a strip from the border, a lone square
        cut.push_back(i == 1 && j == 3 && c == id(i + 1, j));         // a triangle already cut
      }
  const std::vector<char> reached = TC::internal::reached_from_boundary(flat, cut, candidate);
  std::size_t strip = 0, lone = 0;
  for(std::size_t t = 0; t < reached.size(); ++t) {
    const std::uint32_t i = flat[3 * t] % side, j = flat[3 * t] / side;
    if(reached[t]) EXPECT_TRUE(candidate[t]) << t;
    strip += reached[t] && i == 1;
    lone += reached[t] && i == 5;
  }
  EXPECT_EQ(strip, 6u);
  EXPECT_EQ(lone, 0u);
}

// A flat grid whose stars agree but for one long triangle that a single star
// has (a fan across a crease, as the femur's): its vertices at the far ends,
// whose own stars agree with their neighbors', are trusted, and the long
// triangle is cut out as long; only the star that has it is cut out. Asked
// to keep the long simplices, all three of its vertices are distrusted.
TEST(ManifoldsWithBoundary, ALongInconsistentSimplexDistrustsOnlyTheStarsThatHaveIt)
{
  namespace TI = TC::internal;
  constexpr std::uint32_t side = 12;
  TI::Star_set set;
  set.k = 2;
  set.points = mr_test::flat_grid(side);
  set.stars.assign(side * side, {});
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    for(std::uint32_t v : {a, b, c}) set.stars[v].insert(set.stars[v].end(), {a, b, c});
  };
  for(std::uint32_t j = 0; j + 1 < side; ++j)
    for(std::uint32_t i = 0; i + 1 < side; ++i) {
      const std::uint32_t p = i + side * j;
      add(p, p + 1, p + side + 1);
      add(p, p + side, p + side + 1);
    }
  const std::uint32_t fan = 5 + side * 5, far1 = side - 1, far2 = side * side - 1;  // far1 < fan < far2
  set.stars[fan].insert(set.stars[fan].end(), {far1, fan, far2});
  for(auto& star : set.stars) TI::sort_flat_simplices(star, 3);
  set.squared_spacing.assign(set.size(), 1.);
  set.inconsistent = {far1, fan, far2};

  const std::vector<std::uint32_t> all = TI::simplices_of_stars(set.stars, 3, false);
  const std::vector<char> is_long = TI::cut_simplex_flags(set, all);
  EXPECT_EQ(TI::distrusted_vertices(set, all, is_long), (std::vector<std::uint32_t>{fan}));
  EXPECT_EQ(TI::distrusted_vertices(set, all, {}), (std::vector<std::uint32_t>{far1, fan, far2}));
  const TC::Consistent_part part =
      TI::consistent_part_of<CGAL::Sequential_tag>(all, TI::distrusted_vertices(set, all, is_long), 3, set.original(), is_long);
  EXPECT_EQ(part.long_simplices_cut, 1u);
  ASSERT_EQ(part.regions.size(), 1u);
  EXPECT_EQ(part.regions[0].simplices, 6u);  // the grid triangles at the fan's vertex
  EXPECT_EQ(part.cut_vertices, 1u);
  const SC::Manifold_report report = SC::manifold_report(part.complex, 2);
  EXPECT_TRUE(report.is_manifold());
  EXPECT_EQ(report.betti_numbers, (Betti{1, 1, 0}));  // the grid with a hole at the fan's vertex
  EXPECT_EQ(part.complex.number_of_simplices(2), 2 * (side - 1) * (side - 1) - 6);

  // Were it a span of a hole or gap at the sample's rims (the stars of rims
  // facing each other across a gap may disagree only over its span), no star
  // is distrusted: the span is cut out, and the answer is complete.
  std::vector<char> as_span = is_long;
  for(char& c : as_span)
    if(c) c = TI::cut_as_span;
  EXPECT_TRUE(TI::distrusted_vertices(set, all, as_span).empty());
  const TC::Consistent_part spanned =
      TI::consistent_part_of<CGAL::Sequential_tag>(all, TI::distrusted_vertices(set, all, as_span), 3, set.original(), as_span);
  EXPECT_TRUE(spanned.complete);
  EXPECT_EQ(spanned.long_simplices_cut, 1u);
  EXPECT_EQ(spanned.complex.number_of_simplices(2), 2 * (side - 1) * (side - 1));
}

// A grid with a hole whose span (3 x 3 squares) was cut out as long, and a
// triangle of that span left hanging at a corner of its rim by one vertex:
// the hanging triangle goes with the span, and the answer stays complete (a
// sphere without 20 caps was said partial for such a pinch). Two triangles
// hanging there are a fan of their own: that vertex is cut out (partial).
TEST(ManifoldsWithBoundary, ATriangleHangingAtAHolesRimGoesWithItsSpan)
{
  namespace TI = TC::internal;
  constexpr std::uint32_t side = 12;
  const SC::Point_cloud_d grid = mr_test::flat_grid(side);
  auto id = [&](std::uint32_t i, std::uint32_t j) { return i + side * j; };
  std::vector<std::uint32_t> all;
  std::vector<char> is_long;
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, bool spans) {
    std::uint32_t t[3] = {a, b, c};
    std::sort(t, t + 3);
    all.insert(all.end(), t, t + 3);
    is_long.push_back(spans ? 1 : 0);
  };
  for(std::uint32_t j = 0; j + 1 < side; ++j)
    for(std::uint32_t i = 0; i + 1 < side; ++i) {
      const bool in_hole = i >= 4 && i < 7 && j >= 4 && j < 7;
      add(id(i, j), id(i + 1, j), id(i + 1, j + 1), in_hole);
      add(id(i, j), id(i, j + 1), id(i + 1, j + 1), in_hole);
    }
  const std::size_t grid_triangles = 2 * (side - 1) * (side - 1);
  auto part_with = [&](std::size_t hanging) {
    std::vector<std::uint32_t> a = all;
    std::vector<char> l = is_long;
    a.insert(a.end(), {id(4, 4), id(5, 5), id(6, 5)});
    if(hanging == 2) a.insert(a.end(), {id(4, 4), id(6, 5), id(6, 6)});
    l.resize(a.size() / 3, 0);
    return TI::consistent_part_of<CGAL::Sequential_tag>(a, {}, 3, grid, l);
  };
  const TC::Consistent_part one = part_with(1);
  EXPECT_TRUE(one.complete);
  EXPECT_TRUE(one.regions.empty());
  EXPECT_EQ(one.long_simplices_cut, 18u + 1u);
  const SC::Manifold_report report = SC::manifold_report(one.complex, 2);
  EXPECT_TRUE(report.is_manifold());
  EXPECT_EQ(report.betti_numbers, (Betti{1, 1, 0}));
  EXPECT_EQ(one.complex.number_of_simplices(2), grid_triangles - 18);
  const TC::Consistent_part two = part_with(2);
  EXPECT_FALSE(two.complete);
  ASSERT_EQ(two.regions.size(), 1u);
  EXPECT_EQ(two.long_simplices_cut, 18u);
}

TEST(ManifoldsWithBoundary, AFillingWithAHandleIsRefused)
{
  // The 7-vertex torus with one triangle kept: the other 13 close every link
  // (the filler accepts them), but the filling is a punctured torus, not a disk.
  std::vector<TC::internal::Simplex_key> torus;
  for(std::uint32_t i = 0; i < 7; ++i)
    for(std::uint32_t j : {1u, 2u}) {
      TC::internal::Simplex_key t = {i, (i + j) % 7, (i + 3) % 7};
      std::sort(t.begin(), t.end());
      torus.push_back(t);
    }
  TC::internal::Hole hole;
  hole.k = 2;
  hole.vertices = {0, 1, 2, 3, 4, 5, 6};
  hole.kept = {torus.front()};
  hole.open_faces = TC::internal::facets_of(torus.front());
  hole.candidates.assign(torus.begin() + 1, torus.end());
  TC::internal::Hole_filler filler(hole, 10000);
  ASSERT_TRUE(filler.solve());
  std::vector<TC::internal::Simplex_key> chosen;
  for(std::size_t c : filler.chosen()) chosen.push_back(hole.candidates[c]);
  EXPECT_EQ(chosen.size(), 13u);
  EXPECT_FALSE(TC::internal::is_planar_filling(chosen, 2));
  // A disk and an annulus are planar.
  EXPECT_TRUE(TC::internal::is_planar_filling({{0, 1, 2}, {0, 2, 3}}, 2));
  EXPECT_TRUE(TC::internal::is_planar_filling({{0, 1, 3}, {1, 3, 4}, {1, 2, 4}, {2, 4, 5}, {0, 2, 5}, {0, 3, 5}}, 2));
}
