// Reads a point file, reconstructs the manifold with the tangential complex,
// says what it is, and writes it as OFF.
//   reconstruct_from_a_file [points.off [k [out.off]]]
#include <CGAL/Tangential_complex_reconstruction.h>

#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>
#include <CGAL/Simplicial_complex_d/IO/write_surface.h>
#include <CGAL/Simplicial_complex_d/Manifold_report.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : "data/gudhi/tore3D_1307.off";
  const int k = argc > 2 ? std::atoi(argv[2]) : 2;
  const std::string output = argc > 3 ? argv[3] : "reconstruction.off";

  const SC::Point_cloud_d points = SC::IO::read_point_file(input).points;
  // Tangent spaces, stars, and the removal of their inconsistencies, in one call.
  const SC::Abstract_simplicial_complex complex = TC::reconstruct_with_tangential_complex(points, k);

  const SC::Manifold_report report = SC::manifold_report(complex, k);
  std::cout << points.size() << " points, " << complex.number_of_simplices(k) << " simplices of dimension " << k
            << ", Z/2 Betti numbers";
  for(std::size_t b : report.betti_numbers) std::cout << ' ' << b;
  std::cout << ", manifold: " << (report.is_manifold() ? "yes" : "no") << '\n';
  if(k == 2) SC::IO::write_OFF(output, points, complex);  // OFF and PLY hold surfaces
  return report.is_manifold() ? EXIT_SUCCESS : EXIT_FAILURE;
}
