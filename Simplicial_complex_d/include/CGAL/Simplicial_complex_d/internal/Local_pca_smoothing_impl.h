// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_LOCAL_PCA_SMOOTHING_IMPL_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_LOCAL_PCA_SMOOTHING_IMPL_H

// Definitions of Simplicial_complex_d/Local_pca_smoothing.h (see internal/Compiled_functions.h).
#include <CGAL/Simplicial_complex_d/Local_pca_smoothing.h>

namespace CGAL {
namespace Simplicial_complex_d {

CGAL_SIMPLICIAL_COMPLEX_D_INLINE Point_cloud_d smooth_by_local_pca(const Point_cloud_d& points, int k, std::size_t neighbors,
                                                                   int iterations)
{
  const std::size_t D = points.dimension();
  if(k < 1 || std::size_t(k) >= D)
    throw std::invalid_argument("smoothing needs 1 <= k < D, got k = " + std::to_string(k) + " in R^" + std::to_string(D));
  if(neighbors < std::size_t(k))
    throw std::invalid_argument("smoothing needs at least k neighbors, got " + std::to_string(neighbors));
  Point_cloud_d current = points;
  for(int it = 0; it < iterations && current.size() > std::size_t(k) + 1; ++it) {
    Neighbor_search_d search(current);
    Point_cloud_d next = current;
    Eigen::MatrixXd X;
    for(std::size_t i = 0; i < current.size(); ++i) {
      const std::vector<Neighbor> nn = search.nearest_neighbors(i, neighbors);
      X.resize(Eigen::Index(nn.size() + 1), Eigen::Index(D));
      X.row(0) = Eigen::Map<const Eigen::RowVectorXd>(current.point(i), Eigen::Index(D));
      for(std::size_t r = 0; r < nn.size(); ++r)
        X.row(Eigen::Index(r + 1)) = Eigen::Map<const Eigen::RowVectorXd>(current.point(nn[r].index), Eigen::Index(D));
      const Eigen::RowVectorXd centroid = X.colwise().mean();
      X.rowwise() -= centroid;
      internal::Principal_axes pca;
      internal::principal_axes_of_rows(X, pca, k);
      const Eigen::VectorXd offset = X.row(0).transpose();
      const Eigen::VectorXd projected = centroid.transpose() + pca.axes * (pca.axes.transpose() * offset);
      std::copy(projected.data(), projected.data() + D, next.point_data(i));
    }
    current.swap(next);
  }
  return current;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_LOCAL_PCA_SMOOTHING_IMPL_H
