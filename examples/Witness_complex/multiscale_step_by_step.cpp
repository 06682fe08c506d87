// The multi-scale witness reconstruction driven step by step: landmarks one
// at a time, the plateau so far after each hundred, and the complex of a
// chosen step (here the plateau's first) asked for afterwards.
#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>

#include <iostream>

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;

int main()
{
  const SC::Point_cloud_d sphere = SC::sample_sphere(5000, 2, 1., 3);
  const WC::Euclidean_metric metric(sphere);  // keeps a reference to sphere
  // Complexes up to dimension 3 for a surface; the weak complex relaxed by a tenth of the scale.
  WC::Multiscale_witness_reconstruction<WC::Euclidean_metric> run(metric, 3, WC::parameters::relaxation(0.1));
  while(run.number_of_landmarks() < 300 && run.insert_next_landmark())
    if(run.number_of_landmarks() % 100 == 0) {
      const WC::Betti_plateau p = run.plateau();
      std::cout << run.number_of_landmarks() << " landmarks: plateau";
      for(std::size_t b : p.betti_numbers) std::cout << ' ' << b;
      std::cout << " from " << p.landmarks_from << " to " << p.landmarks_to << " landmarks\n";
    }
  const WC::Betti_plateau p = run.plateau();
  const SC::Abstract_simplicial_complex first = run.complex_at(p.first_step);
  std::vector<std::size_t> betti = SC::betti_numbers(first);
  betti.resize(3, 0);  // dimensions 0 to 2: the tetrahedra are there to fill 2-cycles
  std::cout << "the plateau's first step: " << run.steps()[p.first_step].landmarks << " landmarks, Betti numbers";
  for(std::size_t b : betti) std::cout << ' ' << b;
  std::cout << '\n';
  return p.betti_numbers == std::vector<std::size_t>{1, 0, 1} && betti == p.betti_numbers ? 0 : 1;
}
