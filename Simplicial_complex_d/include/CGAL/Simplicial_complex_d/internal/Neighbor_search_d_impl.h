// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_NEIGHBOR_SEARCH_D_IMPL_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_NEIGHBOR_SEARCH_D_IMPL_H

// Definitions of Neighbor_search_d.h (see internal/Compiled_functions.h).
#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/internal/Hilbert_order.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>

#include <CGAL/Euclidean_distance.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_incremental_neighbor_search.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits.h>

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

// Projected squared distances are computed in another basis: allow for
// their rounding, so that a point exactly at the limit is never missed.
constexpr double neighbor_search_slack = 1. + 1e-10;

struct Neighbor_search_tree_point
{
  const double* begin;
  const double* end;
  std::uint32_t index;
  bool operator==(const Neighbor_search_tree_point& o) const { return index == o.index; }
  bool operator!=(const Neighbor_search_tree_point& o) const { return index != o.index; }
};

// Point i of the searched coordinates (its projection, or itself), as the tree holds it.
inline Neighbor_search_tree_point neighbor_search_tree_point(const double* base, std::size_t m, std::size_t i)
{
  return {base + i * m, base + (i + 1) * m, std::uint32_t(i)};
}

struct Neighbor_search_construct_iterator
{
  using result_type = const double*;
  const double* operator()(const Neighbor_search_tree_point& p) const { return p.begin; }
  const double* operator()(const Neighbor_search_tree_point& p, int) const { return p.end; }
};

using Neighbor_search_traits = CGAL::Search_traits<double, Neighbor_search_tree_point, const double*,
                                                   Neighbor_search_construct_iterator, CGAL::Dynamic_dimension_tag>;
using Neighbor_search_distance = CGAL::Euclidean_distance<Neighbor_search_traits>;
using Neighbor_incremental_search = CGAL::Orthogonal_incremental_neighbor_search<Neighbor_search_traits, Neighbor_search_distance>;
using Neighbor_search_kd_tree = typename Neighbor_incremental_search::Tree;
using Neighbor_search_sphere = CGAL::Fuzzy_sphere<Neighbor_search_traits>;
using Neighbor_k_search = CGAL::Orthogonal_k_neighbor_search<Neighbor_search_traits, Neighbor_search_distance,
                                                             CGAL::Sliding_midpoint<Neighbor_search_traits>, Neighbor_search_kd_tree>;

} // namespace internal

struct Neighbor_search_d::Tree
{
  internal::Neighbor_search_kd_tree tree;
};

CGAL_SIMPLICIAL_COMPLEX_D_INLINE Neighbor_search_d::Neighbor_search_d(const Point_cloud_d& points,
                                                                      std::size_t max_projection_dimension)
  : points_(points), tree_(new Tree)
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
    // never lengthens a distance by more than rounding; points centered, so
    // that rounding is relative to the cloud's extent, not to its offset.
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(pca.axes.leftCols(Eigen::Index(m_)));
    const Eigen::MatrixXd projection =
      (qr.householderQ() * Eigen::MatrixXd::Identity(Eigen::Index(D), Eigen::Index(m_))).transpose();
    projected_.resize(n * m_);
    Eigen::Map<const Eigen::MatrixXd> X(points.coordinates().data(), Eigen::Index(D), Eigen::Index(n));
    Eigen::Map<Eigen::MatrixXd> Y(projected_.data(), Eigen::Index(m_), Eigen::Index(n));
    Y.noalias() = projection * (X.colwise() - pca.mean);
    absolute_slack_ = 1e-12 * Y.colwise().squaredNorm().maxCoeff();
    base_ = projected_.data();
  } else {
    m_ = D;
    base_ = points.coordinates().data();
  }
  std::vector<internal::Neighbor_search_tree_point> tree_points;
  tree_points.reserve(n);
  for(std::size_t i = 0; i < n; ++i)
    tree_points.push_back(internal::neighbor_search_tree_point(base_, m_, i));
  tree_->tree.insert(tree_points.begin(), tree_points.end());
  tree_->tree.build();  // so that concurrent queries never trigger the lazy build
}

CGAL_SIMPLICIAL_COMPLEX_D_INLINE Neighbor_search_d::~Neighbor_search_d() = default;

CGAL_SIMPLICIAL_COMPLEX_D_INLINE std::vector<Neighbor> Neighbor_search_d::nearest_neighbors(std::size_t i, std::size_t k) const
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
  const internal::Neighbor_search_tree_point q = internal::neighbor_search_tree_point(base_, m_, i);
  for(std::size_t wanted = (std::min)(k + 2, points_.size());; wanted = (std::min)(2 * wanted, points_.size())) {
    internal::Neighbor_k_search search(tree_->tree, q, unsigned(wanted));
    result.clear();
    double farthest_projected = 0;
    for(auto it = search.begin(); it != search.end(); ++it) {
      farthest_projected = (std::max)(farthest_projected, it->second);
      if(it->first.index != i) result.push_back({it->first.index, squared_distance(i, it->first.index)});
    }
    std::sort(result.begin(), result.end());
    if(wanted == points_.size() ||
       farthest_projected > internal::neighbor_search_slack * result[k - 1].squared_distance + absolute_slack_) {
      result.resize(k);
      return result;
    }
  }
}

CGAL_SIMPLICIAL_COMPLEX_D_INLINE std::vector<Neighbor> Neighbor_search_d::neighbors_within_squared_radius(std::size_t i,
                                                                                                          double r2) const
{
  // A range query (no priority queue, unlike an incremental search) in the
  // searched coordinates, widened by their rounding; exact distances decide.
  std::vector<internal::Neighbor_search_tree_point> inside;
  const internal::Neighbor_search_tree_point q = internal::neighbor_search_tree_point(base_, m_, i);
  tree_->tree.search(std::back_inserter(inside),
                     internal::Neighbor_search_sphere(q, std::sqrt(internal::neighbor_search_slack * r2 + absolute_slack_)));
  std::vector<Neighbor> result;
  for(const internal::Neighbor_search_tree_point& p : inside) {
    if(p.index == i) continue;
    const double d2 = squared_distance(i, p.index);
    if(d2 <= r2) result.push_back({p.index, d2});
  }
  std::sort(result.begin(), result.end());
  return result;
}

CGAL_SIMPLICIAL_COMPLEX_D_INLINE std::vector<std::uint32_t> Neighbor_search_d::spatial_order() const
{
  return internal::hilbert_order(base_, points_.size(), int(m_));
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_NEIGHBOR_SEARCH_D_IMPL_H
