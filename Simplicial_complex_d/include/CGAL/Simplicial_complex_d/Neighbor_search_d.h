// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_NEIGHBOR_SEARCH_D_H
#define CGAL_SIMPLICIAL_COMPLEX_D_NEIGHBOR_SEARCH_D_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Compiled_functions.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/// \ingroup PkgSimplicialComplexDRef
/// A neighbor found by `Neighbor_search_d`: its index and squared distance.
struct Neighbor
{
  /// Index of the point.
  std::uint32_t index;
  /// Squared Euclidean distance in R^D to the query.
  double squared_distance;
  /// Order by distance, then index.
  friend bool operator<(const Neighbor& a, const Neighbor& b)
  { return a.squared_distance < b.squared_distance || (a.squared_distance == b.squared_distance && a.index < b.index); }
};

/*!
\ingroup PkgSimplicialComplexDRef

Exact nearest-neighbor and range queries among the points of a cloud in
R^D, at a cost that stays low when D is large and the data is close to a
low-dimensional subspace (a k-manifold embedded in R^D).

A kd-tree over all D coordinates degrades quickly as D grows. Here the tree
(CGAL's `Kd_tree`) holds the points' projections onto their first `m`
principal axes (`m` at most `max_projection_dimension`, fewer when fewer carry
variance). An orthogonal projection never lengthens a distance, so the
candidates met in increasing projected distance can be ranked by their exact
distance in R^D and the search stops as soon as the projected distance passes
the answer's: results are exact. Building costs `O(nDm)` plus a principal
component analysis on at most 2000 points, linear in D; each candidate costs
`O(D)`.

Queries are thread safe.
*/
class Neighbor_search_d
{
public:
  /// Prepares the search over `points`, which must outlive this object.
  CGAL_SIMPLICIAL_COMPLEX_D_INLINE explicit Neighbor_search_d(const Point_cloud_d& points,
                                                              std::size_t max_projection_dimension = 10);
  CGAL_SIMPLICIAL_COMPLEX_D_INLINE ~Neighbor_search_d();

  /// Not from a temporary: the search keeps a reference to the points.
  explicit Neighbor_search_d(Point_cloud_d&&, std::size_t = 10) = delete;

  /// Number of coordinates the tree searches in (D when no projection is used).
  std::size_t projection_dimension() const { return m_; }

  /// The `k` points nearest to point `i` (`i` excluded), by increasing distance then index.
  CGAL_SIMPLICIAL_COMPLEX_D_INLINE std::vector<Neighbor> nearest_neighbors(std::size_t i, std::size_t k) const;

  /// The points at squared distance at most `r2` from point `i` (`i` excluded), by increasing distance then index.
  CGAL_SIMPLICIAL_COMPLEX_D_INLINE std::vector<Neighbor> neighbors_within_squared_radius(std::size_t i, double r2) const;

  /// The point indices along a Hilbert curve through the searched
  /// coordinates: queries made in this order reuse the tree nodes and points
  /// the previous ones brought into the cache. Deterministic.
  CGAL_SIMPLICIAL_COMPLEX_D_INLINE std::vector<std::uint32_t> spatial_order() const;

  /// Squared distance in R^D between points `i` and `j`.
  double squared_distance(std::size_t i, std::size_t j) const { return points_.squared_distance(i, j); }

private:
  // CGAL's kd-tree and its searches, in Neighbor_search_d_impl.h: the units
  // that only query do not instantiate them.
  struct Tree;

  const Point_cloud_d& points_;
  std::size_t m_ = 0;
  std::vector<double> projected_;
  const double* base_ = nullptr;
  double absolute_slack_ = 0;  // rounding of projected squared distances, relative to the extent
  std::unique_ptr<Tree> tree_;
};

} // namespace Simplicial_complex_d
} // namespace CGAL

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED
#include <CGAL/Simplicial_complex_d/internal/Neighbor_search_d_impl.h>
#endif

#endif // CGAL_SIMPLICIAL_COMPLEX_D_NEIGHBOR_SEARCH_D_H
