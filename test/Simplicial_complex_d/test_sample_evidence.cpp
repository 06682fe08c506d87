// What a sample says of its boundary without a reconstruction: chains of
// points whose neighbors leave an angular gap (boundary_point_chains()).
#include <CGAL/Simplicial_complex_d/Boundary_evidence.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples_with_boundary.h>

#include <gtest/gtest.h>

namespace SC = CGAL::Simplicial_complex_d;

// A closed sphere shows at most a chain; the sphere without three caps
// shows their rims, each a chain; an embedding in R^10 changes nothing.
TEST(BoundaryEvidence, RimsOfHolesAreChains)
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(3000, 2, 1., 5);
  const SC::Boundary_point_chains closed = SC::boundary_point_chains(sphere, SC::Neighbor_search_d(sphere));
  EXPECT_LE(closed.chains.size(), 1u);
  EXPECT_LT(closed.boundary_points, 150u);  // a few isolated points, 5% at most
  const SC::Point_cloud_d holes = SC::sample_sphere_with_three_holes(3000, 0.5, 5);
  const SC::Boundary_point_chains rims = SC::boundary_point_chains(holes, SC::Neighbor_search_d(holes));
  ASSERT_GE(rims.chains.size(), 3u);
  EXPECT_GE(rims.chains[2], 20u);  // each rim is about 40 spacings long
  EXPECT_TRUE(std::is_sorted(rims.chains.rbegin(), rims.chains.rend()));
  const SC::Point_cloud_d high = SC::random_isometric_embedding(holes, 10, 6);
  EXPECT_EQ(SC::boundary_point_chains(high, SC::Neighbor_search_d(high)).chains, rims.chains);
  // Too few points for the neighbors: nothing found.
  const SC::Point_cloud_d few = SC::sample_sphere(16, 2, 1., 5);
  const SC::Boundary_point_chains none = SC::boundary_point_chains(few, SC::Neighbor_search_d(few));
  EXPECT_EQ(none.boundary_points, 0u);
  EXPECT_TRUE(none.chains.empty());
}
