// libFuzzer harness for both reconstructions on tiny inputs. Byte 0 picks
// the ambient dimension D in [2, 4], byte 1 the intrinsic dimension k in
// [1, D - 1], byte 2 the algorithm; the rest are coordinates on a coarse
// grid (k/16 for a signed byte k), so that duplicates, collinear and
// cospherical points are common. A run may only succeed or throw
// std::invalid_argument (a specific error); anything else is a finding.
#include <CGAL/Tangential_complex_reconstruction.h>
#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/Homology.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;
namespace WC = CGAL::Witness_complex;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 3) return 0;
  const std::size_t D = 2 + data[0] % 3;
  const int k = 1 + int(data[1] % (D - 1));
  const int algorithm = data[2] % 6;
  SC::Point_cloud_d points(D);
  std::vector<double> p(D);
  for(std::size_t at = 3; at + D <= size && points.size() < 48; at += D) {
    for(std::size_t c = 0; c < D; ++c) p[c] = double(std::int8_t(data[at + c])) / 16;
    points.push_back(p);
  }
  try {
    if(algorithm < 3) {
      const WC::Multiscale_complex kind = algorithm == 0   ? WC::Multiscale_complex::weak
                                          : algorithm == 1 ? WC::Multiscale_complex::strong
                                                           : WC::Multiscale_complex::lazy;
      const WC::Multiscale_result r = WC::multiscale_witness_reconstruction(
        WC::Euclidean_metric(points), 20, k + 1,
        WC::parameters::witness_complex_kind(kind).relaxation(algorithm == 1 ? 0.2 : 0.1));
      (void)SC::betti_numbers(r.complex);
    } else if(algorithm == 3) {
      const WC::Euclidean_metric metric(points);
      (void)WC::weighted_witness_complex(metric, WC::furthest_point_sampling(metric, 12).landmarks, k,
                                         WC::parameters::relaxation(0.01).number_of_passes(2));
    } else {
      TC::Tangential_complex<> tc(points, k);
      tc.compute_tangential_complex();
      if(algorithm == 5) tc.remove_inconsistencies(CGAL::parameters::number_of_iterations(5));
      (void)SC::betti_numbers(tc.complex());
    }
  } catch(const std::invalid_argument&) {
  }
  return 0;
}
