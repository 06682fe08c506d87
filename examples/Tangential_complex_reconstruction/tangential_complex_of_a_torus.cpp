// The tangential complex of a sample of a flat torus rotated into R^64:
// stars in 2-dimensional tangent spaces, never a 64-dimensional triangulation.
#include <CGAL/Tangential_complex_reconstruction.h>

#include <CGAL/Simplicial_complex_d/Manifold_report.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>

#include <cmath>
#include <iostream>

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;

int main()
{
  // A jittered 40 x 40 grid of angles on the product of two unit circles (R^4), rotated into R^64.
  SC::Point_cloud_d torus(4);
  const double step = 2 * M_PI / 40;
  for(int i = 0; i < 40; ++i)
    for(int j = 0; j < 40; ++j) {
      double u = step * (i + 0.15 * std::sin(7. * j)), v = step * (j + 0.15 * std::cos(5. * i));
      torus.push_back(std::vector<double>{std::cos(u), std::sin(u), std::cos(v), std::sin(v)});
    }
  SC::Point_cloud_d points = SC::random_isometric_embedding(torus, 64, 1);

  TC::Tangential_complex<> tc(points, 2);
  tc.compute_tangential_complex();
  SC::Manifold_report report = SC::manifold_report(tc.complex(), 2);

  std::cout << points.size() << " points in R^" << points.dimension() << ", inconsistent simplices: "
            << tc.number_of_inconsistent_simplices() << "\nBetti numbers:";
  for(std::size_t b : report.betti_numbers) std::cout << ' ' << b;
  std::cout << "\nmanifold: " << (report.is_manifold() ? "yes" : "no") << '\n';
  return 0;
}
