// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_REPORT_H
#define CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_REPORT_H

#include <CGAL/Simplicial_complex_d/Connected_components.h>
#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Simplicial_complex_d/Manifold_checks.h>
#include <CGAL/Simplicial_complex_d/Orientability.h>
#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>

#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef
Everything the core says about a complex that should be a `k`-manifold.
*/
struct Manifold_report
{
  /// The intended dimension `k`.
  int intrinsic_dimension = 0;
  /// The f-vector.
  std::vector<std::size_t> f_vector;
  /// The Euler characteristic.
  long long euler_characteristic = 0;
  /// The Z/2 Betti numbers.
  std::vector<std::size_t> betti_numbers;
  /// Number of connected components.
  std::size_t connected_components = 0;
  /// Pure of dimension `k` (see `check_pure()`).
  Check_result pure;
  /// A `k`-pseudo-manifold, possibly with boundary (see `check_pseudomanifold()`).
  Check_result pseudomanifold;
  /// A combinatorial `k`-manifold, possibly with boundary (see `check_combinatorial_manifold()`).
  Check_result combinatorial_manifold;
  /// Orientable (see `check_orientable()`).
  Check_result orientable;
  /// The Z/2 Betti numbers of the boundary complex (the facets in a single top simplex and
  /// their faces); empty when there is no boundary.
  std::vector<std::size_t> boundary_betti_numbers;
  /// Connected components of the boundary complex (0 without boundary).
  std::size_t boundary_components = 0;

  /// Whether the complex is a combinatorial `k`-manifold (possibly with boundary).
  bool is_manifold() const { return combinatorial_manifold.passed && pseudomanifold.passed; }
  /// Whether it has boundary (facets in a single top simplex).
  bool has_boundary() const { return !pseudomanifold.boundary_facets.empty(); }
};

/*!
\ingroup PkgSimplicialComplexDRef
Runs all checks and invariants of the package on `complex` for dimension `k`.
With `CGAL::Parallel_tag` (which needs TBB) the homology, the
orientability and the links of the vertices are computed in parallel; the
report is the same as with `CGAL::Sequential_tag`.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag>
Manifold_report manifold_report(const Abstract_simplicial_complex& complex, int k)
{
  Manifold_report r;
  r.intrinsic_dimension = k;
  r.f_vector = complex.f_vector();
  r.euler_characteristic = complex.euler_characteristic();
  r.pure = check_pure(complex, k);
  // Three independent parts, each writing only its own fields.
  internal::parallel_for<ConcurrencyTag>(3, [&](std::size_t part) {
    if(part == 0) {
      r.betti_numbers = betti_numbers(complex);
      r.connected_components = connected_components(complex).count;
    } else if(part == 1) {
      r.pseudomanifold = internal::pseudomanifold_given_pure(complex, k, r.pure);
      r.orientable = internal::orientable_given_pseudomanifold(complex, k, r.pseudomanifold);
    } else {
      r.combinatorial_manifold = internal::combinatorial_manifold_given_pure<ConcurrencyTag>(complex, k, r.pure);
    }
  }, 1);
  if(r.has_boundary()) {
    Abstract_simplicial_complex boundary;
    for(const auto& f : r.pseudomanifold.boundary_facets) boundary.insert(f);
    r.boundary_betti_numbers = betti_numbers(boundary);
    r.boundary_components = connected_components(boundary).count;
  }
  return r;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_REPORT_H
