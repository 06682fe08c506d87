// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_NEIGHBOR_SEARCH_D_H
#define CGAL_SIMPLICIAL_COMPLEX_D_NEIGHBOR_SEARCH_D_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Hilbert_order.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>

#include <CGAL/Euclidean_distance.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_incremental_neighbor_search.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/// \ingroup PkgSimplicialComplexDRef
/// A neighbour found by `Neighbor_search_d`: its index and squared distance.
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

Exact nearest-neighbour and range queries among the points of a cloud in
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
  struct Tree_point
  {
    const double* begin;
    const double* end;
    std::uint32_t index;
    bool operator==(const Tree_point& o) const { return index == o.index; }
    bool operator!=(const Tree_point& o) const { return index != o.index; }
  };
  struct Construct_iterator
  {
    using result_type = const double*;
    const double* operator()(const Tree_point& p) const { return p.begin; }
    const double* operator()(const Tree_point& p, int) const { return p.end; }
  };
  using Traits = CGAL::Search_traits<double, Tree_point, const double*, Construct_iterator, CGAL::Dynamic_dimension_tag>;
  using Distance = CGAL::Euclidean_distance<Traits>;
  using Search = CGAL::Orthogonal_incremental_neighbor_search<Traits, Distance>;
  using Tree = typename Search::Tree;
  using K_search = CGAL::Orthogonal_k_neighbor_search<Traits, Distance, CGAL::Sliding_midpoint<Traits>, Tree>;

public:
  /// Prepares the search over `points`, which must outlive this object.
  explicit Neighbor_search_d(const Point_cloud_d& points, std::size_t max_projection_dimension = 10)
    : points_(points)
  {
    const std::size_t n = points.size(), D = points.dimension();
    m_ = (std::min)(D, max_projection_dimension);
    if(m_ < D && n > 1) {
      internal::Principal_axes pca = internal::principal_axes(points);
      // Keep the axes that carry variance, up to m_.
      double total = pca.variances.sum(), rest = total;
      std::size_t keep = 0;
      while(keep < m_ && keep < std::size_t(pca.variances.size()) && rest > 1e-12 * total)
        rest -= pca.variances(Eigen::Index(keep++));
      m_ = (std::max<std::size_t>)(keep, 1);
      // Orthonormal to the last bit (Householder), so that the projection
      // never lengthens a distance by more than rounding; points centred, so
      // that rounding is relative to the cloud's extent, not to its offset.
      Eigen::HouseholderQR<Eigen::MatrixXd> qr(pca.axes.leftCols(Eigen::Index(m_)));
      projection_ = (qr.householderQ() * Eigen::MatrixXd::Identity(Eigen::Index(D), Eigen::Index(m_))).transpose();
      projected_.resize(n * m_);
      Eigen::Map<const Eigen::MatrixXd> X(points.coordinates().data(), Eigen::Index(D), Eigen::Index(n));
      Eigen::Map<Eigen::MatrixXd> Y(projected_.data(), Eigen::Index(m_), Eigen::Index(n));
      Y.noalias() = projection_ * (X.colwise() - pca.mean);
      absolute_slack_ = 1e-12 * Y.colwise().squaredNorm().maxCoeff();
      base_ = projected_.data();
    } else {
      m_ = D;
      base_ = points.coordinates().data();
    }
    std::vector<Tree_point> tree_points;
    tree_points.reserve(n);
    for(std::size_t i = 0; i < n; ++i)
      tree_points.push_back({base_ + i * m_, base_ + (i + 1) * m_, std::uint32_t(i)});
    tree_.insert(tree_points.begin(), tree_points.end());
    tree_.build();  // so that concurrent queries never trigger the lazy build
  }

  /// Not from a temporary: the search keeps a reference to the points.
  explicit Neighbor_search_d(Point_cloud_d&&, std::size_t = 10) = delete;

  /// Number of coordinates the tree searches in (D when no projection is used).
  std::size_t projection_dimension() const { return m_; }

  /// The `k` points nearest to point `i` (`i` excluded), by increasing distance then index.
  std::vector<Neighbor> nearest_neighbors(std::size_t i, std::size_t k) const
  {
    std::vector<Neighbor> result;
    k = (std::min)(k, points_.size() - 1);
    if(k == 0) return result;
    // The k' nearest in the projection (i among them), ranked by exact
    // distance, hold the k nearest, ties at the k-th distance included, when
    // the k'-th projected distance exceeds the k-th exact one (no point left
    // out can be as close); otherwise try again with twice as many. With ties
    // all included, the answer (by distance, then index) does not depend on
    // the tree: a longer query's answer starts with a shorter one's.
    Tree_point q = tree_point(i);
    for(std::size_t wanted = (std::min)(k + 2, points_.size());; wanted = (std::min)(2 * wanted, points_.size())) {
      K_search search(tree_, q, unsigned(wanted));
      result.clear();
      double farthest_projected = 0;
      for(auto it = search.begin(); it != search.end(); ++it) {
        farthest_projected = (std::max)(farthest_projected, it->second);
        if(it->first.index != i) result.push_back({it->first.index, squared_distance(i, it->first.index)});
      }
      std::sort(result.begin(), result.end());
      if(wanted == points_.size() || farthest_projected > slack * result[k - 1].squared_distance + absolute_slack_) {
        result.resize(k);
        return result;
      }
    }
  }

  /// The points at squared distance at most `r2` from point `i` (`i` excluded), by increasing distance then index.
  std::vector<Neighbor> neighbors_within_squared_radius(std::size_t i, double r2) const
  {
    std::vector<Neighbor> result;
    Tree_point q = tree_point(i);
    Search search(tree_, q);
    for(auto it = search.begin(); it != search.end() && it->second <= slack * r2 + absolute_slack_; ++it) {
      if(it->first.index == i) continue;
      double d2 = squared_distance(i, it->first.index);
      if(d2 <= r2) result.push_back({it->first.index, d2});
    }
    std::sort(result.begin(), result.end());
    return result;
  }

  /// The point indices along a Hilbert curve through the searched
  /// coordinates: queries made in this order reuse the tree nodes and points
  /// the previous ones brought into the cache. Deterministic.
  std::vector<std::uint32_t> spatial_order() const
  {
    return internal::hilbert_order(base_, points_.size(), int(m_));
  }

  /// Squared distance in R^D between points `i` and `j`.
  double squared_distance(std::size_t i, std::size_t j) const
  {
    const double *a = points_.point(i), *b = points_.point(j);
    double s = 0;
    for(std::size_t c = 0; c < points_.dimension(); ++c) s += (a[c] - b[c]) * (a[c] - b[c]);
    return s;
  }

private:
  // Projected squared distances are computed in another basis: allow for
  // their rounding, so that a point exactly at the limit is never missed.
  static constexpr double slack = 1. + 1e-10;

  Tree_point tree_point(std::size_t i) const { return {base_ + i * m_, base_ + (i + 1) * m_, std::uint32_t(i)}; }

  const Point_cloud_d& points_;
  std::size_t m_ = 0;
  Eigen::MatrixXd projection_;
  std::vector<double> projected_;
  const double* base_ = nullptr;
  double absolute_slack_ = 0;  // rounding of projected squared distances, relative to the extent
  Tree tree_;
};

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_NEIGHBOR_SEARCH_D_H
