// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_LOCAL_PCA_SMOOTHING_H
#define CGAL_SIMPLICIAL_COMPLEX_D_LOCAL_PCA_SMOOTHING_H

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>

#include <Eigen/Dense>

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef
Denoises a sample of a `k`-manifold: each point moves to its projection onto
the affine `k`-plane of its `neighbors` nearest neighbours (through their
centroid, along their `k` principal axes), all from the positions of the
previous pass, `iterations` times. Noise across the manifold shrinks by about
the square root of the number of neighbours each pass; the price is a bias
towards the inside of curved parts, of the order of the squared radius of a
neighbourhood over the radius of curvature.
\throws std::invalid_argument when `k` is not in [1, D) or `neighbors < k`.
*/
inline Point_cloud_d smooth_by_local_pca(const Point_cloud_d& points, int k, std::size_t neighbors = 30,
                                         int iterations = 2)
{
  const std::size_t D = points.dimension();
  if(k < 1 || std::size_t(k) >= D)
    throw std::invalid_argument("smoothing needs 1 <= k < D, got k = " + std::to_string(k) + " in R^" + std::to_string(D));
  if(neighbors < std::size_t(k))
    throw std::invalid_argument("smoothing needs at least k neighbours, got " + std::to_string(neighbors));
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

#endif // CGAL_SIMPLICIAL_COMPLEX_D_LOCAL_PCA_SMOOTHING_H
