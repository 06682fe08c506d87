// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTRINSIC_DIMENSION_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTRINSIC_DIMENSION_H

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef
An estimate of the dimension of the manifold a point cloud was sampled from.
*/
struct Intrinsic_dimension_estimate
{
  /// The most frequent local dimension: the estimate.
  int dimension;
  /// The mean local dimension over the points examined.
  double mean_local_dimension;
  /// Fraction of the points examined whose local dimension is `dimension`.
  double agreement;
  /// Number of points examined.
  std::size_t points_used;
};

/*!
\ingroup PkgSimplicialComplexDRef

Estimates the intrinsic dimension of `points` by local principal component
analysis: at each of at most `max_points` evenly spaced points, the local
dimension is the number of principal axes of the point and its `neighbors`
nearest neighbours needed to explain `explained_variance` of their variance;
the estimate is the most frequent local dimension.

This is robust to structured samples (grids), on which the
maximum-likelihood estimator of Levina and Bickel, which assumes a Poisson
process, goes wrong (it gives 2.5 for the grid-like torus `tore3D_1307.off`
and 3.7 for `SO3_10000.off`). Like every estimator it answers at the scale of
the neighbourhood: a curve that winds more tightly than the sampling step
looks two-dimensional.

\throws std::invalid_argument when there are fewer than `neighbors + 1` points.
*/
inline Intrinsic_dimension_estimate estimate_intrinsic_dimension(const Point_cloud_d& points,
                                                                 const Neighbor_search_d& search,
                                                                 std::size_t neighbors = 20,
                                                                 double explained_variance = 0.9,
                                                                 std::size_t max_points = 1000)
{
  const std::size_t n = points.size(), D = points.dimension();
  if(neighbors < 1 || max_points < 1) throw std::invalid_argument("the dimension estimate needs neighbours and points");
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
  return {int(best), sum / double(used), double(votes[best]) / double(used), used};
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTRINSIC_DIMENSION_H
