// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_INTRINSIC_DIMENSION_IMPL_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_INTRINSIC_DIMENSION_IMPL_H

// Definitions of Simplicial_complex_d/Intrinsic_dimension.h (see internal/Compiled_functions.h).
#include <CGAL/Simplicial_complex_d/Intrinsic_dimension.h>

namespace CGAL {
namespace Simplicial_complex_d {

CGAL_SIMPLICIAL_COMPLEX_D_INLINE Intrinsic_dimension_estimate estimate_intrinsic_dimension(const Point_cloud_d& points,
                                                                                           const Neighbor_search_d& search,
                                                                                           std::size_t neighbors,
                                                                                           double explained_variance,
                                                                                           std::size_t max_points)
{
  const std::size_t n = points.size(), D = points.dimension();
  if(neighbors < 1 || max_points < 1) throw std::invalid_argument("the dimension estimate needs neighbors and points");
  if(n < neighbors + 1)
    throw std::invalid_argument("estimating the intrinsic dimension needs at least " + std::to_string(neighbors + 1) +
                                " points, there are " + std::to_string(n));
  const std::size_t used = (std::min)(n, max_points);
  std::vector<std::size_t> votes(D + 1, 0);
  double sum = 0;
  Eigen::MatrixXd X(Eigen::Index(neighbors + 1), Eigen::Index(D));
  internal::Principal_axes pca;
  for(std::size_t s = 0; s < used; ++s) {
    std::size_t i = used == n ? s : s * n / used;
    std::vector<Neighbor> nn = search.nearest_neighbors(i, neighbors);
    X.row(0) = Eigen::Map<const Eigen::RowVectorXd>(points.point(i), Eigen::Index(D));
    for(std::size_t r = 0; r < nn.size(); ++r)
      X.row(Eigen::Index(r + 1)) = Eigen::Map<const Eigen::RowVectorXd>(points.point(nn[r].index), Eigen::Index(D));
    X.rowwise() -= X.colwise().mean();
    internal::principal_axes_of_rows(X, pca, 0);  // the variances suffice
    double total = pca.variances.sum(), cumulated = 0;
    std::size_t d = 0;
    while(d < std::size_t(pca.variances.size()) && cumulated < explained_variance * total) cumulated += pca.variances(Eigen::Index(d++));
    d = (std::max<std::size_t>)(d, 1);
    ++votes[d];
    sum += double(d);
  }
  std::size_t best = std::size_t(std::max_element(votes.begin(), votes.end()) - votes.begin());
  return {int(best), sum / double(used), double(votes[best]) / double(used), used, neighbors};
}

CGAL_SIMPLICIAL_COMPLEX_D_INLINE Intrinsic_dimension_across_scales estimate_intrinsic_dimension_across_scales(const Point_cloud_d& points,
                                                                                                              const Neighbor_search_d& search,
                                                                                                              int max_dimension)
{
  std::vector<std::size_t> sizes;
  for(std::size_t n : {10, 20, 40})
    if(n < points.size() || sizes.empty()) sizes.push_back(n);
  Intrinsic_dimension_across_scales r;
  for(std::size_t n : sizes) r.by_scale.push_back(estimate_intrinsic_dimension(points, search, n));
  r.estimate = r.by_scale[(r.by_scale.size() - 1) / 2 + (r.by_scale.size() == 2 ? 1 : 0)];
  bool differ = false;
  for(const Intrinsic_dimension_estimate& e : r.by_scale) differ = differ || e.dimension != r.estimate.dimension;
  if(differ) {
    r.warning = "the estimated dimension differs between scales:";
    for(std::size_t i = 0; i < r.by_scale.size(); ++i)
      r.warning += (i == 0 ? " " : ", ") + std::to_string(r.by_scale[i].dimension) + " with " +
                   std::to_string(r.by_scale[i].neighbors) + (i == 0 ? " neighbors" : "");
    r.warning += " (k = " + std::to_string(r.estimate.dimension) + ", the estimate at " +
                 std::to_string(r.estimate.neighbors) + " neighbors, is used)";
  }
  r.uncapped_dimension = r.estimate.dimension;
  if(max_dimension > 0 && r.estimate.dimension > max_dimension) {
    r.estimate.dimension = max_dimension;
    r.warning += std::string(r.warning.empty() ? "" : "; ") + "the estimated dimension is " +
                 std::to_string(r.uncapped_dimension) + ", at most " + std::to_string(max_dimension) +
                 " is possible here: k = " + std::to_string(max_dimension) +
                 " is used (a part whose thickness the sample resolves looks full-dimensional)";
  }
  return r;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_INTRINSIC_DIMENSION_IMPL_H
