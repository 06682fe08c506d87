// Betti numbers over Z/2 and manifold checks of a few standard triangulations.
#include <CGAL/Simplicial_complex_d.h>

#include <iostream>

namespace SC = CGAL::Simplicial_complex_d;

void describe(const char* name, const SC::Abstract_simplicial_complex& complex, int k)
{
  SC::Manifold_report report = SC::manifold_report(complex, k);
  std::cout << name << ": Betti numbers";
  for(std::size_t b : report.betti_numbers) std::cout << ' ' << b;
  std::cout << ", Euler characteristic " << report.euler_characteristic << ", "
            << (report.is_manifold() ? "a combinatorial manifold" : "not a manifold") << ", "
            << (report.orientable.passed ? "orientable" : "not orientable") << '\n';
}

int main()
{
  describe("torus (8 x 8 grid)", SC::triangulated_torus(8, 8), 2);
  describe("Klein bottle (8 x 8 grid)", SC::triangulated_klein_bottle(8, 8), 2);
  describe("3-sphere (boundary of the 4-simplex)", SC::boundary_of_simplex(4), 3);

  // Two triangles sharing only a vertex: a pseudo-manifold with boundary, not a manifold.
  SC::Abstract_simplicial_complex bowtie;
  bowtie.insert({0, 1, 2});
  bowtie.insert({0, 3, 4});
  describe("bowtie", bowtie, 2);
  std::cout << "  why: " << SC::check_combinatorial_manifold(bowtie, 2).reason << '\n';
  return 0;
}
