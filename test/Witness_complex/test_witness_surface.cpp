// witness_surface(): a 2-manifold from the witness filtration at the
// landmarks of the multi-scale plateau, and its errors.

#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>
#include <CGAL/Simplicial_complex_d/Manifold_report.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples_with_boundary.h>

#include <gtest/gtest.h>

#include "../common/invalid_argument_message.h"
#include "../common/sanitizers.h"
#include "../common/test_data.h"

#include <functional>
#include <string>
#include <vector>

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;
using Betti = std::vector<std::size_t>;

namespace {

// The defaults' plateau of a sample and the surfaces at its landmarks,
// unweighted or with the sliver-removing weights the tool uses.
struct At_plateau
{
  const WC::Euclidean_metric metric;
  WC::Multiscale_result r;
  std::vector<std::size_t> landmarks;
  explicit At_plateau(const SC::Point_cloud_d& points) : metric(points)
  {
    r = WC::multiscale_reconstruction_of_manifold(metric, 2, 1000, WC::parameters::growth(0.02));
    landmarks.assign(r.landmarks.begin(), r.landmarks.begin() + std::ptrdiff_t(r.plateau.landmarks_to));
  }
  Betti plateau_betti() const { return r.plateau.betti_numbers; }
  WC::Witness_surface_result surface(bool weighted) const
  {
    const double spacing = r.plateau.radius_to * r.plateau.radius_to;
    if(!weighted) return WC::witness_surface(metric, landmarks, 4 * spacing);
    const auto o = WC::parameters::relaxation((1.1 * 1.1 - 1) * spacing);  // the tool's, from its relaxation 0.1
    return WC::weighted_witness_surface(metric, landmarks, WC::weighted_witness_complex(metric, landmarks, 2, o).weights, 4 * spacing);
  }
};

} // namespace

// The surfaces extracted from the witness filtration, and from the weighted
// one, at the landmarks of the defaults' plateau: each a combinatorial 2-manifold with the plateau's Betti
// numbers and the right boundary, closed or not, orientable or not, genus 2;
// and on GUDHI's tore3D_1307.off, where the plateau is wrong (1 1 0), the
// torus.
TEST(WitnessSurface, AtThePlateausLandmarks)
{
  MR_SKIP_UNDER_SANITIZERS("seconds of work there");
  struct Case
  {
    const char* name;
    std::function<SC::Point_cloud_d()> points;
    Betti betti, boundary;
  };
  const std::uint64_t s = 101;
  const std::vector<Case> cases{
      {"sphere", [&] { return SC::sample_sphere(5000, 2, 1., s); }, {1, 0, 1}, {}},
      {"torus", [&] { return SC::sample_torus_of_revolution(8000, 2., 0.8, s); }, {1, 2, 1}, {}},
      {"Klein bottle in R^4", [&] { return SC::sample_klein_bottle(8000, 2., 1., s); }, {1, 2, 1}, {}},
      {"double torus", [&] { return SC::sample_double_torus(15000, s); }, {1, 4, 1}, {}},
      {"hemisphere", [&] { return SC::sample_hemisphere(5000, 2, 1., s); }, {1, 0, 0}, {1, 1}},
      {"cylinder", [&] { return SC::sample_cylinder(5000, 1., 1., s); }, {1, 1, 0}, {2, 2}},
      {"Moebius band", [&] { return SC::sample_moebius_band(5000, 1., 0.4, s); }, {1, 1, 0}, {1, 1}},
      {"tore3D_1307.off", [&] { return mr_test::read_gudhi("tore3D_1307.off"); }, {1, 2, 1}, {}}};
  for(const Case& c : cases) {
    const SC::Point_cloud_d points = c.points();
    const At_plateau p(points);
    for(bool weighted : {false, true}) {
      const std::string what = std::string(c.name) + (weighted ? ", weighted" : "");
      const WC::Witness_surface_result w = p.surface(weighted);
      const SC::Manifold_report m = SC::manifold_report(w.complex, 2);
      EXPECT_TRUE(m.is_manifold()) << what;
      EXPECT_EQ(m.betti_numbers, c.betti) << what;
      EXPECT_EQ(m.boundary_betti_numbers, c.boundary) << what;
      EXPECT_EQ(w.unused_landmarks, 0u) << what;
      EXPECT_EQ(w.candidates, w.refused + w.complex.number_of_simplices(2)) << what;
      if(c.boundary.empty())  // closed: V - E + F is the Euler characteristic, 3F = 2E
        EXPECT_EQ(3 * w.complex.number_of_simplices(2), 2 * w.complex.number_of_simplices(1)) << what;
    }
  }
}

// With seed 202 each surface has an extra hole on one sample (b_1 = 2) where
// the other is right: why the tool tries the weighted one when the first
// does not agree with the plateau.
TEST(WitnessSurface, WhereOneFailsTheOtherIsRight)
{
  MR_SKIP_UNDER_SANITIZERS("seconds of work there");
  const SC::Point_cloud_d cylinder = SC::sample_cylinder(5000, 1., 1., 202), band = SC::sample_moebius_band(5000, 1., 0.4, 202);
  const At_plateau c(cylinder), b(band);
  EXPECT_EQ(c.plateau_betti(), Betti({1, 1, 0}));
  EXPECT_EQ(b.plateau_betti(), Betti({1, 1, 0}));
  EXPECT_EQ(SC::manifold_report(c.surface(false).complex, 2).betti_numbers, Betti({1, 2, 0}));
  EXPECT_EQ(SC::manifold_report(c.surface(true).complex, 2).betti_numbers, Betti({1, 1, 0}));
  EXPECT_EQ(SC::manifold_report(b.surface(false).complex, 2).betti_numbers, Betti({1, 1, 0}));
  EXPECT_EQ(SC::manifold_report(b.surface(true).complex, 2).betti_numbers, Betti({1, 2, 0}));
}

TEST(WitnessSurface, Errors)
{
  const SC::Point_cloud_d points = SC::sample_sphere(50, 2, 1., 3);
  const WC::Euclidean_metric metric(points);
  EXPECT_EQ(message([&] { WC::witness_surface(metric, {0, 1, 50}, 1.); }), "landmark 50 is not a point");
  const WC::Witness_surface_result none = WC::witness_surface(metric, {}, 1.);
  EXPECT_EQ(none.complex.number_of_simplices(), 0u);
  EXPECT_EQ(none.candidates, 0u);
  EXPECT_EQ(message([&] { WC::weighted_witness_surface(metric, {0, 1, 2}, {0., 0.}, 1.); }),
            "there must be one weight per landmark: 2 weights for 3 landmarks");
  EXPECT_EQ(message([&] { WC::weighted_witness_surface(metric, {0, 1}, {0., 0.}, -1.); }), "the relaxation must be at least 0, got -1.000000");
}

