// Built against the installed headers only: prints the Betti numbers of a torus.
#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Simplicial_complex_d/Triangulation_generators.h>
#include <CGAL/Tangential_complex_reconstruction/version.h>
#include <CGAL/Witness_complex/version.h>

#include <iostream>

int main()
{
  for(std::size_t b : CGAL::Simplicial_complex_d::betti_numbers(CGAL::Simplicial_complex_d::triangulated_torus(4, 4)))
    std::cout << b << ' ';
  std::cout << CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_VERSION << ' ' << CGAL_WITNESS_COMPLEX_VERSION << '\n';
}
