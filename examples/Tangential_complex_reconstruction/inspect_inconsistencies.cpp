// The stars of a tangential complex disagree before their inconsistencies
// are removed: this counts them, removes them with weights and moves only,
// looks at what is left, then lets the repair finish and reads its report.
#include <CGAL/Tangential_complex_reconstruction.h>

#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>
#include <CGAL/Simplicial_complex_d/Manifold_report.h>

#include <iostream>
#include <string>

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : "data/gudhi/Kl.off";  // a Klein bottle in R^5
  TC::Tangential_complex<> tc(SC::IO::read_point_file(input).points, 2);
  tc.compute_tangential_complex();
  std::cout << "stars computed: " << tc.number_of_inconsistent_simplices() << " inconsistent triangles, "
            << tc.number_of_inconsistent_configurations() << " inconsistent configurations\n";

  // Weights and moves alone (Boissonnat and Ghosh), a fixed number of rounds.
  tc.remove_inconsistencies(TC::parameters::repair_inconsistencies(false).number_of_iterations(3));
  const TC::Statistics& s = tc.statistics();
  std::cout << "after " << s.removal_rounds << " rounds of weights and moves: " << tc.number_of_inconsistent_simplices()
            << " inconsistent triangles in " << s.inconsistent_regions_left << " regions\n";
  for(const TC::Tangential_complex<>::Simplex& sigma : tc.inconsistent_simplices()) {
    std::cout << "  for instance the triangle " << sigma[0] << ' ' << sigma[1] << ' ' << sigma[2] << '\n';
    break;
  }

  // The repair cuts out what is left and fills it.
  const bool consistent = tc.remove_inconsistencies();
  std::cout << "with the repair: " << (consistent ? "consistent" : "still inconsistent") << ", "
            << s.repaired_regions << " of " << s.repair_regions << " regions repaired\n";
  for(const std::string& warning : s.warnings) std::cout << "warning: " << warning << '\n';
  const SC::Manifold_report report = SC::manifold_report(tc.complex(), 2);
  std::cout << "manifold: " << (report.is_manifold() ? "yes" : "no") << ", orientable: "
            << (report.orientable.passed ? "yes" : "no") << '\n';
  return consistent && report.is_manifold() ? 0 : 1;
}
