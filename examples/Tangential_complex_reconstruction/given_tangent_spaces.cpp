// A sample whose tangent spaces are known (a torus of revolution, from its
// parametrization) gives them to the tangential complex through a property
// map, instead of letting it estimate them by local PCA.
#include <CGAL/Tangential_complex_reconstruction.h>

#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;
using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;

int main()
{
  // The torus (2 + cos v) (cos u, sin u) + sin v e_z, on a jittered grid.
  const double R = 2, r = 1;
  std::vector<Kernel::Point_d> points;
  std::vector<std::vector<Kernel::Vector_d>> tangents;  // two vectors per point: d/du and d/dv
  for(int i = 0; i < 60; ++i)
    for(int j = 0; j < 30; ++j) {
      const double u = 2 * M_PI * (i + 0.2 * std::sin(3. * j)) / 60, v = 2 * M_PI * (j + 0.2 * std::cos(5. * i)) / 30;
      const double p[3] = {(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)};
      const double du[3] = {-std::sin(u), std::cos(u), 0};
      const double dv[3] = {-std::sin(v) * std::cos(u), -std::sin(v) * std::sin(u), std::cos(v)};
      points.emplace_back(p, p + 3);
      tangents.push_back({Kernel::Vector_d(du, du + 3), Kernel::Vector_d(dv, dv + 3)});
    }

  TC::Tangential_complex<> tc(points, 2, TC::parameters::tangent_space_map(CGAL::make_property_map(tangents)));
  tc.compute_tangential_complex();
  tc.remove_inconsistencies();
  std::cout << points.size() << " points, " << tc.number_of_inconsistent_simplices()
            << " inconsistent triangles left, Z/2 Betti numbers";
  const std::vector<std::size_t> betti = SC::betti_numbers(tc.complex());
  for(std::size_t b : betti) std::cout << ' ' << b;
  std::cout << '\n';
  return betti == std::vector<std::size_t>{1, 2, 1} ? 0 : 1;
}
