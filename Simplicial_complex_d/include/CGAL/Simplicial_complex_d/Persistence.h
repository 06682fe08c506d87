// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_PERSISTENCE_H
#define CGAL_SIMPLICIAL_COMPLEX_D_PERSISTENCE_H

#include <CGAL/Simplicial_complex_d/Filtration.h>
#include <CGAL/Simplicial_complex_d/internal/Z2_column_reduction.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef
One bar of a persistence barcode: a homology class of dimension `dimension`
born at filtration value `birth` and dying at `death` (infinity when it never dies).
*/
struct Persistence_interval
{
  /// Homology dimension.
  int dimension;
  /// Filtration value at which the class appears.
  double birth;
  /// Filtration value at which it dies, or infinity.
  double death;
  /// The simplex whose insertion creates the class.
  Simplex_handle creator;
};

/*!
\ingroup PkgSimplicialComplexDRef

Computes the Z/2 persistence barcode of `filtration` by column reduction with
clearing. Intervals of length at most `min_persistence` are left out (so, by
default, the empty intervals of simplices paired at the same value); the
intervals come sorted by dimension, then by decreasing length.
*/
inline std::vector<Persistence_interval> persistence_barcode(const Filtration& filtration,
                                                             double min_persistence = 0.)
{
  using Position = internal::Z2_column_reduction::Position;
  const Abstract_simplicial_complex& complex = filtration.complex();
  std::vector<Simplex_handle> order = filtration.ordered_simplices();

  std::vector<std::vector<Position>> position(complex.dimension() + 1);
  for(int d = 0; d <= complex.dimension(); ++d) position[d].resize(complex.number_of_simplices(d));
  std::vector<int> dimension_of(order.size());
  for(Position j = 0; j < Position(order.size()); ++j) {
    position[order[j].dimension][order[j].index] = j;
    dimension_of[j] = order[j].dimension;
  }

  std::vector<Simplex_handle> facets;
  internal::Z2_column_reduction reduction;
  reduction.run(dimension_of, [&](Position j, std::vector<Position>& column) {
    facets.clear();
    complex.facets(order[j], std::back_inserter(facets));
    for(Simplex_handle f : facets) column.push_back(position[f.dimension][f.index]);
    std::sort(column.begin(), column.end());
  });

  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<Persistence_interval> bars;
  for(Position j = 0; j < Position(order.size()); ++j) {
    if(reduction.pivot_of(j) != reduction.none) continue;  // j destroys
    Position killer = reduction.destroyer_of(j);
    double birth = filtration.value(order[j]);
    double death = killer == reduction.none ? infinity : filtration.value(order[killer]);
    if(killer != reduction.none && !(death - birth > min_persistence)) continue;
    bars.push_back({dimension_of[j], birth, death, order[j]});
  }
  std::stable_sort(bars.begin(), bars.end(), [](const Persistence_interval& a, const Persistence_interval& b) {
    return a.dimension < b.dimension || (a.dimension == b.dimension && a.death - a.birth > b.death - b.birth);
  });
  return bars;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_PERSISTENCE_H
