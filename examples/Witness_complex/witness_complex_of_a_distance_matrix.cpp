// Witness complexes need only distances: here the points of a circle are
// known only through their arc-length distances, a metric that no set of
// points of the plane has. Furthest-point landmarks, the weak witness
// complex, and the weighted witness complex with its sliver-removing weights.
#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/Homology.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;

int main()
{
  // 600 angles, unevenly spread, and the matrix of their distances along the circle.
  const std::size_t n = 600;
  std::vector<double> angle(n);
  for(std::size_t i = 0; i < n; ++i) angle[i] = 2 * M_PI * (double(i) / n + 0.3 * std::pow(std::sin(0.1 * double(i)), 2) / n);
  std::vector<double> distances(n * n);
  for(std::size_t a = 0; a < n; ++a)
    for(std::size_t b = 0; b < n; ++b) {
      const double d = std::fabs(angle[a] - angle[b]);
      distances[a * n + b] = std::min(d, 2 * M_PI - d);
    }
  const WC::Distance_matrix_metric metric(distances);

  const WC::Landmark_sequence L = WC::furthest_point_sampling(metric, 40);
  std::cout << L.landmarks.size() << " landmarks, the last one " << L.insertion_radii.back() << " from the others\n";

  // Lists of 3 nearest landmarks: enough for edges and triangles.
  WC::Nearest_landmark_table<WC::Distance_matrix_metric> table(metric, 3);
  for(std::size_t l : L.landmarks) table.insert(l);
  const SC::Abstract_simplicial_complex weak = WC::weak_witness_complex(table, 1);
  std::cout << "weak witness complex: " << weak.number_of_simplices(1) << " edges, Betti numbers";
  for(std::size_t b : SC::betti_numbers(weak)) std::cout << ' ' << b;

  // Relaxed, the witness complex gets triangles; the weights remove them (k = 1: every triangle is a sliver).
  // A relaxation on squared distances of a tenth of the squared landmark spacing.
  const WC::Weighted_witness_result w =
    WC::weighted_witness_complex(metric, L.landmarks, 1, WC::parameters::relaxation(0.002));
  std::cout << "\nweighted witness complex: slivers " << w.slivers_without_weights << " without weights, " << w.slivers
            << " with; Betti numbers";
  for(std::size_t b : SC::betti_numbers(w.complex)) std::cout << ' ' << b;
  std::cout << '\n';
  return 0;
}
