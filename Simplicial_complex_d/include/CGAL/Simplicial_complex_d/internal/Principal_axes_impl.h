// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_IMPL_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_IMPL_H

// Definitions of internal/Principal_axes.h (see internal/Compiled_functions.h).
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>

#include <Eigen/Eigenvalues>

#include <algorithm>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

CGAL_SIMPLICIAL_COMPLEX_D_INLINE void principal_axes_of_rows(const Eigen::MatrixXd& X, Principal_axes& result, Eigen::Index max_axes)
{
  const Eigen::Index s = X.rows(), D = X.cols();
  Eigen::MatrixXd axes;
  Eigen::VectorXd variances;
  if(s < D) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(X * X.transpose());
    Eigen::Index r = (std::min)(s, max_axes);
    axes.resize(D, r);
    variances.resize(s);
    for(Eigen::Index a = 0; a < s; ++a)
      variances(a) = (std::max)(0., solver.eigenvalues()(s - 1 - a)) / double((std::max<Eigen::Index>)(s, 1));
    for(Eigen::Index a = 0; a < r; ++a) {
      Eigen::VectorXd axis = X.transpose() * solver.eigenvectors().col(s - 1 - a);
      double norm = axis.norm();
      axes.col(a) = norm > 0 ? Eigen::VectorXd(axis / norm) : Eigen::VectorXd(Eigen::VectorXd::Zero(D));
    }
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(X.transpose() * X);
    Eigen::Index r = (std::min)(D, max_axes);
    axes.resize(D, r);
    variances.resize(D);
    for(Eigen::Index a = 0; a < D; ++a) variances(a) = (std::max)(0., solver.eigenvalues()(D - 1 - a)) / double(s);
    for(Eigen::Index a = 0; a < r; ++a) axes.col(a) = solver.eigenvectors().col(D - 1 - a);
  }
  for(Eigen::Index a = 0; a < axes.cols(); ++a) {
    Eigen::Index largest;
    axes.col(a).cwiseAbs().maxCoeff(&largest);
    if(axes(largest, a) < 0) axes.col(a) = -axes.col(a);
  }
  result.axes = std::move(axes);
  result.variances = std::move(variances);
}

CGAL_SIMPLICIAL_COMPLEX_D_INLINE Principal_axes principal_axes(const Point_cloud_d& points, std::size_t sample_size)
{
  const std::size_t n = points.size(), D = points.dimension();
  const std::size_t s = (std::min)(n, sample_size);
  Eigen::MatrixXd X(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(D));
  for(std::size_t i = 0; i < s; ++i) {
    std::size_t p = s == n ? i : i * n / s;
    for(std::size_t j = 0; j < D; ++j) X(Eigen::Index(i), Eigen::Index(j)) = points.coordinate(p, j);
  }
  Principal_axes result;
  result.mean = X.colwise().mean().transpose();
  X.rowwise() -= result.mean.transpose();
  principal_axes_of_rows(X, result);
  return result;
}

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_IMPL_H
