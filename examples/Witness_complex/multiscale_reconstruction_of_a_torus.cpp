// The multi-scale witness reconstruction of a torus of revolution in R^3:
// landmarks inserted one at a time by furthest-point sampling, the relaxed
// weak witness complex kept up to date, its Betti numbers recorded, and the
// longest plateau of equal Betti numbers giving the reconstruction.
#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>

#include <iostream>
#include <string>
#include <vector>

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;

int main()
{
  const SC::Point_cloud_d torus = SC::sample_torus_of_revolution(15000, 2., 0.8, 3);

  // The defaults: the weak complex relaxed by a tenth of the scale (a surface
  // needs it), the coarse steps (complexes nearly a cone) on no plateau.
  // Complexes up to dimension 3, so that the Betti numbers of dimensions 0 to 2 are right;
  // Betti numbers each time the landmarks grow by 2%.
  const WC::Multiscale_result r =
    WC::multiscale_witness_reconstruction(WC::Euclidean_metric(torus), 500, 3, WC::parameters::growth(0.02));

  std::cout << r.steps.size() << " steps up to " << r.landmarks.size() << " landmarks\nplateau: Betti numbers";
  for(std::size_t b : r.plateau.betti_numbers) std::cout << ' ' << b;
  std::cout << " from " << r.plateau.landmarks_from << " to " << r.plateau.landmarks_to << " landmarks\ncomplex:";
  // Its tetrahedra are there to fill the 2-cycles of the triangles: its own Betti numbers of dimensions 0 to 2.
  std::vector<std::size_t> betti = SC::betti_numbers(r.complex);
  betti.resize(3, 0);
  for(std::size_t b : betti) std::cout << ' ' << b;
  std::cout << '\n';
  // What to read before trusting the plateau (a runner-up nearly as long, a short plateau...).
  for(const std::string& w : r.warnings) std::cout << "warning: " << w << '\n';
  return 0;
}
