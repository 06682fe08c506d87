// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_CONNECTED_COMPONENTS_H
#define CGAL_SIMPLICIAL_COMPLEX_D_CONNECTED_COMPONENTS_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <cstddef>
#include <numeric>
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
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto root = [&](std::size_t i) {
    while(parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<Simplex_handle> ends;
  for(Simplex_handle e : complex.simplices(1)) {
    ends.clear();
    complex.facets(e, std::back_inserter(ends));
    std::size_t a = root(ends[0].index), b = root(ends[1].index);
    if(a != b) parent[(std::max)(a, b)] = (std::min)(a, b);
  }
  Connected_components result;
  result.component_of_vertex.assign(n, 0);
  std::vector<std::size_t> label(n, std::size_t(-1));
  for(std::size_t i = 0; i < n; ++i) {
    std::size_t r = root(i);
    if(label[r] == std::size_t(-1)) label[r] = result.count++;
    result.component_of_vertex[i] = label[r];
  }
  return result;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_CONNECTED_COMPONENTS_H
