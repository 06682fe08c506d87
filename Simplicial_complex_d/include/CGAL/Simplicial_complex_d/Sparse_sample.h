// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_SPARSE_SAMPLE_H
#define CGAL_SIMPLICIAL_COMPLEX_D_SPARSE_SAMPLE_H

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef
An epsilon-net of `points`: the indices, increasing, of a subset in which
no two points are closer than `radius` and every point of `points` is
within `radius` of one of them. Greedy in index order (a point is kept
unless a kept point is within `radius`), so the result is deterministic;
one range query a kept point.
\throws std::invalid_argument when `radius` is negative or not finite.
*/
inline std::vector<std::uint32_t> epsilon_net(const Point_cloud_d& points, double radius)
{
  if(!(radius >= 0) || !std::isfinite(radius))
    throw std::invalid_argument("the sparsification radius must be finite and non-negative, got " + std::to_string(radius));
  const std::size_t n = points.size();
  std::vector<std::uint32_t> kept;
  if(n == 0) return kept;
  Neighbor_search_d search(points);
  std::vector<char> covered(n, 0);
  for(std::uint32_t i = 0; i < n; ++i) {
    if(covered[i]) continue;
    kept.push_back(i);
    // Points at exactly `radius` are covered, and not kept: the net is radius-sparse.
    for(const Neighbor& nb : search.neighbors_within_squared_radius(i, radius * radius))
      covered[nb.index] = 1;
  }
  return kept;
}

/*!
\ingroup PkgSimplicialComplexDRef
The median distance from a point to its nearest neighbor (0 for fewer than 2 points).
*/
inline double median_nearest_neighbor_distance(const Point_cloud_d& points)
{
  if(points.size() < 2) return 0;
  Neighbor_search_d search(points);
  std::vector<double> d(points.size());
  for(std::size_t i = 0; i < points.size(); ++i) d[i] = search.nearest_neighbors(i, 1).front().squared_distance;
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
  return std::sqrt(d[d.size() / 2]);
}

/*!
\ingroup PkgSimplicialComplexDRef
The points of `points` whose indices are `indices`.
*/
inline Point_cloud_d subset_of(const Point_cloud_d& points, const std::vector<std::uint32_t>& indices)
{
  Point_cloud_d out(points.dimension());
  out.reserve(indices.size());
  for(std::uint32_t i : indices) out.push_back(points.point(i));
  return out;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_SPARSE_SAMPLE_H
