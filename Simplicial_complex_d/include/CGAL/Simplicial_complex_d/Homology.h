// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_HOMOLOGY_H
#define CGAL_SIMPLICIAL_COMPLEX_D_HOMOLOGY_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/internal/Z2_column_reduction.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef

Returns the Betti numbers over Z/2 of `complex`: entry `d` is the rank of its
`d`-th homology group, for `d` in `[0, complex.dimension()]` (empty for an
empty complex).
*/
inline std::vector<std::size_t> betti_numbers(const Abstract_simplicial_complex& complex)
{
  using Position = internal::Z2_column_reduction::Position;
  int top = complex.dimension();
  // Filtration by dimension then index: position = offset of its dimension + index.
  std::vector<Position> offset(top + 2, 0);
  for(int d = 0; d <= top; ++d) offset[d + 1] = offset[d] + Position(complex.number_of_simplices(d));
  std::vector<int> dimension_of(offset[top + 1]);
  for(int d = 0; d <= top; ++d)
    std::fill(dimension_of.begin() + offset[d], dimension_of.begin() + offset[d + 1], d);

  std::vector<Simplex_handle> facets;
  internal::Z2_column_reduction reduction;
  reduction.run(dimension_of, [&](Position j, std::vector<Position>& column) {
    int d = dimension_of[j];
    facets.clear();
    complex.facets(Simplex_handle{d, Simplex_handle::Index(j - offset[d])}, std::back_inserter(facets));
    for(Simplex_handle f : facets) column.push_back(offset[d - 1] + f.index);
    std::sort(column.begin(), column.end());
  });

  std::vector<std::size_t> betti(top + 1, 0);
  for(Position j = 0; j < Position(dimension_of.size()); ++j)
    if(reduction.pivot_of(j) == reduction.none && reduction.destroyer_of(j) == reduction.none)
      ++betti[dimension_of[j]];
  return betti;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_HOMOLOGY_H
