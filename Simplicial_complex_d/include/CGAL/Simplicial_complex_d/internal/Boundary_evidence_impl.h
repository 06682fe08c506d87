// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_BOUNDARY_EVIDENCE_IMPL_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_BOUNDARY_EVIDENCE_IMPL_H

// Definitions of Simplicial_complex_d/Boundary_evidence.h (see internal/Compiled_functions.h).
#include <CGAL/Simplicial_complex_d/Boundary_evidence.h>
#include <CGAL/Simplicial_complex_d/internal/Angular_gap.h>
#include <CGAL/Simplicial_complex_d/internal/Union_find.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Simplicial_complex_d {

CGAL_SIMPLICIAL_COMPLEX_D_INLINE Boundary_point_chains boundary_point_chains(const Point_cloud_d& points,
                                                                            const Neighbor_search_d& search,
                                                                            std::size_t neighbors, double gap_degrees,
                                                                            std::size_t min_chain)
{
  Boundary_point_chains result;
  const std::size_t n = points.size(), D = points.dimension();
  if(n <= neighbors || neighbors < 3 || D < 2) return result;
  const double max_gap = gap_degrees * std::acos(-1.) / 180;
  std::vector<char> boundary(n, 0);
  for(std::size_t i = 0; i < n; ++i)
    boundary[i] = internal::neighbors_leave_angular_gap(points, i, search.nearest_neighbors(i, neighbors), max_gap);
  // Chains: boundary points joined to the boundary points among their 8 nearest neighbors.
  internal::Union_find<std::size_t> chains(n);
  for(std::size_t i = 0; i < n; ++i) {
    if(!boundary[i]) continue;
    ++result.boundary_points;
    for(const Neighbor& q : search.nearest_neighbors(i, (std::min)(std::size_t(8), n - 1)))
      if(boundary[q.index]) chains.unite(i, q.index);
  }
  std::vector<std::size_t> size(n, 0);
  for(std::size_t i = 0; i < n; ++i)
    if(boundary[i]) ++size[chains.root(i)];
  for(std::size_t s : size)
    if(s > 0 && s >= min_chain) result.chains.push_back(s);
  std::sort(result.chains.rbegin(), result.chains.rend());
  return result;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_BOUNDARY_EVIDENCE_IMPL_H
