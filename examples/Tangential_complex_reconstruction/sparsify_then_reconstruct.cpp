// The theory wants a sparse sample: thin a dense one to an epsilon-net
// first (a step of its own, returning the indices kept), reconstruct from
// the net, and measure the complex against every input point.
#include <CGAL/Tangential_complex_reconstruction.h>

#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>
#include <CGAL/Simplicial_complex_d/Sparse_sample.h>

#include <cstdint>
#include <iostream>
#include <vector>

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;

int main()
{
  const SC::Point_cloud_d dense = SC::sample_sphere(20000, 2, 1., 7);  // 20000 points of the unit sphere
  const double radius = 2 * SC::median_nearest_neighbor_distance(dense);
  const std::vector<std::uint32_t> kept = SC::epsilon_net(dense, radius);  // vertex i of the complex is dense point kept[i]

  TC::Tangential_complex<> tc(SC::subset_of(dense, kept), 2);
  tc.compute_tangential_complex();
  tc.remove_inconsistencies();
  const TC::Reconstruction_quality q = tc.quality(dense);
  std::cout << kept.size() << " of " << dense.size() << " points kept; Z/2 Betti numbers";
  const std::vector<std::size_t> betti = SC::betti_numbers(tc.complex());
  for(std::size_t b : betti) std::cout << ' ' << b;
  std::cout << "; every input point within " << q.max_distance_to_complex << " of the complex (radius " << radius
            << "); smallest thickness " << q.min_thickness << '\n';
  return betti == std::vector<std::size_t>{1, 0, 1} && q.max_distance_to_complex <= radius ? 0 : 1;
}
