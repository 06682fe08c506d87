// The intrinsic dimension estimate on the sample manifolds, its scales that
// disagree, and its cap below the ambient dimension (the tangential tool's k).
#include <CGAL/Simplicial_complex_d.h>
#include <CGAL/Simplicial_complex_d/Intrinsic_dimension.h>

#include <gtest/gtest.h>

#include "../common/invalid_argument_message.h"
#include "../common/test_data.h"

#include <string>
#include <vector>

namespace SC = CGAL::Simplicial_complex_d;

TEST(IntrinsicDimension, EstimatedOnTheSampleManifolds)
{
  struct Case { const char* name; SC::Point_cloud_d points; int k; };
  std::vector<Case> cases = {{"circle in R^10", SC::random_isometric_embedding(SC::sample_circle(2000, 1., 1), 10, 2), 1},
                             {"sphere", SC::sample_sphere(4000, 2, 1., 3), 2},
                             {"torus", mr_test::read_gudhi("tore3D_1307.off"), 2},
                             {"flat torus in R^4", SC::sample_flat_torus(5000, 2, 1., 4), 2},
                             {"Klein bottle in R^5", mr_test::read_gudhi("Kl.off"), 2},
                             {"3-sphere", mr_test::read_gudhi("S3_in_R4_2k_uniform.off"), 3},
                             {"SO(3) in R^9", mr_test::read_gudhi("SO3_10000.off"), 3},
                             {"noisy sphere", SC::add_gaussian_noise(SC::sample_sphere(4000, 2, 1., 5), 0.01, 6), 2}};
  for(const Case& c : cases) {
    SC::Neighbor_search_d search(c.points);
    SC::Intrinsic_dimension_estimate e = SC::estimate_intrinsic_dimension(c.points, search);
    EXPECT_EQ(e.dimension, c.k) << c.name << ": mean local dimension " << e.mean_local_dimension;
    EXPECT_GT(e.agreement, 0.8) << c.name;
  }
}

// A band 0.02 wide is a surface at 10 neighbors and a curve at 40: the
// estimate at 20 is used and the warning says the scales disagree; on a
// sphere they agree and there is no warning.
TEST(IntrinsicDimension, ScalesThatDisagreeAreReported)
{
  const SC::Point_cloud_d band = SC::sample_annulus(2000, 1., 1.02, 7);
  const SC::Neighbor_search_d band_search(band);
  const SC::Intrinsic_dimension_across_scales b = SC::estimate_intrinsic_dimension_across_scales(band, band_search);
  ASSERT_EQ(b.by_scale.size(), 3u);
  EXPECT_EQ(b.by_scale[0].neighbors, 10u);
  EXPECT_EQ(b.by_scale[0].dimension, 2);
  EXPECT_EQ(b.by_scale[2].dimension, 1);
  EXPECT_EQ(b.estimate.neighbors, 20u);
  EXPECT_EQ(b.estimate.dimension, 1);
  EXPECT_EQ(b.warning, "the estimated dimension differs between scales: 2 with 10 neighbors, 1 with 20, 1 with 40 "
                       "(k = 1, the estimate at 20 neighbors, is used)");
  const SC::Point_cloud_d sphere = SC::sample_sphere(2000, 2, 1., 7);
  const SC::Neighbor_search_d sphere_search(sphere);
  const SC::Intrinsic_dimension_across_scales s = SC::estimate_intrinsic_dimension_across_scales(sphere, sphere_search);
  for(const SC::Intrinsic_dimension_estimate& e : s.by_scale) EXPECT_EQ(e.dimension, 2) << e.neighbors << " neighbors";
  EXPECT_EQ(s.warning, "");
  // 30 points allow 10 and 20 neighbors only; 10 points none.
  const SC::Point_cloud_d few = SC::sample_sphere(30, 2, 1., 7);
  const SC::Neighbor_search_d few_search(few);
  const SC::Intrinsic_dimension_across_scales f = SC::estimate_intrinsic_dimension_across_scales(few, few_search);
  ASSERT_EQ(f.by_scale.size(), 2u);
  EXPECT_EQ(f.estimate.neighbors, 20u);
  const SC::Point_cloud_d ten = SC::sample_sphere(10, 2, 1., 7);
  const SC::Neighbor_search_d ten_search(ten);
  EXPECT_EQ(message([&] { SC::estimate_intrinsic_dimension_across_scales(ten, ten_search); }),
            "estimating the intrinsic dimension needs at least 11 points, there are 10");
}

// A slab whose thickness the sample resolves looks 3-dimensional at every
// scale; the tangential complex needs k < D, so its estimate is capped, and says so.
TEST(IntrinsicDimension, CappedBelowTheAmbientDimension)
{
  SC::Point_cloud_d slab(3);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0., 1.);
  for(int i = 0; i < 3000; ++i) {
    const double p[3] = {unit(random), unit(random), 0.4 * unit(random)};
    slab.push_back(p);
  }
  const SC::Neighbor_search_d search(slab);
  const SC::Intrinsic_dimension_across_scales free = SC::estimate_intrinsic_dimension_across_scales(slab, search);
  EXPECT_EQ(free.estimate.dimension, 3);
  EXPECT_EQ(free.uncapped_dimension, 3);
  const SC::Intrinsic_dimension_across_scales capped = SC::estimate_intrinsic_dimension_across_scales(slab, search, 2);
  EXPECT_EQ(capped.estimate.dimension, 2);
  EXPECT_EQ(capped.uncapped_dimension, 3);
  EXPECT_EQ(capped.warning, "the estimated dimension is 3, at most 2 is possible here: k = 2 is used (a part whose "
                            "thickness the sample resolves looks full-dimensional)");
  // Below the cap nothing changes.
  const SC::Point_cloud_d sphere = SC::sample_sphere(2000, 2, 1., 7);
  const SC::Neighbor_search_d sphere_search(sphere);
  EXPECT_EQ(SC::estimate_intrinsic_dimension_across_scales(sphere, sphere_search, 2).warning, "");
}
