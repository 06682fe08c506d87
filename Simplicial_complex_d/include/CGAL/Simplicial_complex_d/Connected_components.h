// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_CONNECTED_COMPONENTS_H
#define CGAL_SIMPLICIAL_COMPLEX_D_CONNECTED_COMPONENTS_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/internal/Union_find.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef
The connected components of a complex.
*/
struct Connected_components
{
  /// Number of components.
  std::size_t count = 0;
  /// Component (in `[0, count)`) of each vertex, indexed by the vertex's
  /// 0-simplex index; components are numbered in order of their first vertex.
  std::vector<std::size_t> component_of_vertex;
};

/*!
\ingroup PkgSimplicialComplexDRef
Computes the connected components of the 1-skeleton of `complex`.
*/
inline Connected_components connected_components(const Abstract_simplicial_complex& complex)
{
  std::size_t n = complex.number_of_vertices();
  internal::Union_find<std::size_t> sets(n);
  std::vector<Simplex_handle> ends;
  for(Simplex_handle e : complex.simplices(1)) {
    ends.clear();
    complex.facets(e, std::back_inserter(ends));
    sets.unite(ends[0].index, ends[1].index);
  }
  Connected_components result;
  result.component_of_vertex.assign(n, 0);
  std::vector<std::size_t> label(n, std::size_t(-1));
  for(std::size_t i = 0; i < n; ++i) {
    std::size_t r = sets.root(i);
    if(label[r] == std::size_t(-1)) label[r] = result.count++;
    result.component_of_vertex[i] = label[r];
  }
  return result;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_CONNECTED_COMPONENTS_H
