// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_TANGENT_SPACE_ESTIMATION_IMPL_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_TANGENT_SPACE_ESTIMATION_IMPL_H

// Definitions of Tangential_complex_reconstruction/internal/Tangent_space_estimation.h (see internal/Compiled_functions.h).
#include <CGAL/Tangential_complex_reconstruction/internal/Tangent_space_estimation.h>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INLINE void estimate_tangent_space(const Simplicial_complex_d::Point_cloud_d& points, std::size_t p,
                                                                          const std::vector<Simplicial_complex_d::Neighbor>& neighbors, int k,
                                                                          Eigen::Ref<Eigen::MatrixXd> basis)
{
  const Eigen::Index D = Eigen::Index(points.dimension()), s = Eigen::Index(neighbors.size() + 1);
  Eigen::MatrixXd X(s, D);
  X.row(0) = Eigen::Map<const Eigen::RowVectorXd>(points.point(p), D);
  for(Eigen::Index r = 1; r < s; ++r) X.row(r) = Eigen::Map<const Eigen::RowVectorXd>(points.point(neighbors[r - 1].index), D);
  X.rowwise() -= X.colwise().mean();
  Simplicial_complex_d::internal::Principal_axes pca;
  Simplicial_complex_d::internal::principal_axes_of_rows(X, pca, k);
  // Orthonormal to the last bit, and of full rank even when the neighborhood
  // is degenerate (fewer axes than k, or a zero axis).
  Eigen::MatrixXd axes = Eigen::MatrixXd::Zero(D, k);
  axes.leftCols((std::min)(Eigen::Index(k), pca.axes.cols())) = pca.axes.leftCols((std::min)(Eigen::Index(k), pca.axes.cols()));
  for(Eigen::Index a = 0; a < k; ++a)
    if(axes.col(a).squaredNorm() == 0) axes(a % D, a) = 1;  // any direction; QR makes it orthogonal
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(axes);
  basis = qr.householderQ() * Eigen::MatrixXd::Identity(D, k);
  for(Eigen::Index a = 0; a < k; ++a)  // keep the principal directions' signs
    if(basis.col(a).dot(axes.col(a)) < 0) basis.col(a) = -basis.col(a);
}

CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INLINE bool orthonormalize(const Eigen::MatrixXd& spanning, Eigen::Ref<Eigen::MatrixXd> basis)
{
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(spanning);
  qr.setThreshold(1e-10);
  if(qr.rank() < spanning.cols()) return false;
  basis = qr.householderQ() * Eigen::MatrixXd::Identity(spanning.rows(), spanning.cols());
  return true;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_TANGENT_SPACE_ESTIMATION_IMPL_H
