// Built against the installed headers only (the heavy templates extern,
// instantiated in instances.cpp): the Betti numbers of a torus
// complex, and of the tangential complex of a circle, in parallel.
#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>
#include <CGAL/Simplicial_complex_d/Triangulation_generators.h>
#include <CGAL/Tangential_complex_reconstruction.h>
#include <CGAL/Witness_complex/version.h>

#include <iostream>

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;

int main()
{
  for(std::size_t b : SC::betti_numbers(SC::triangulated_torus(4, 4))) std::cout << b << ' ';
  SC::Point_cloud_d circle = SC::sample_circle(100, 1., 1);
  TC::Tangential_complex<CGAL::Epick_d<CGAL::Dynamic_dimension_tag>, CGAL::Parallel_tag> tc(circle, 1);
  tc.compute_tangential_complex();
  for(std::size_t b : SC::betti_numbers(tc.complex())) std::cout << b << ' ';
  std::cout << CGAL_WITNESS_COMPLEX_VERSION << '\n';
}
