// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_PROJECTION_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_PROJECTION_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <Eigen/Dense>

#include <cmath>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

// The points expressed in R^m: for D <= m their coordinates padded with
// zeros, otherwise the coordinates of their centred projection onto the m
// principal axes (of largest variance first). Each axis is signed so that its
// largest entry is positive, which makes the result deterministic.
inline Point_cloud_d principal_axes_projection(const Point_cloud_d& points, std::size_t m)
{
  const std::size_t D = points.dimension(), n = points.size();
  Point_cloud_d result(m);
  result.reserve(n);
  std::vector<double> row(m, 0.);
  if(D <= m) {
    for(std::size_t i = 0; i < n; ++i) {
      for(std::size_t j = 0; j < D; ++j) row[j] = points.coordinate(i, j);
      result.push_back(row);
    }
    return result;
  }
  Eigen::Map<const Eigen::MatrixXd> X(points.coordinates().data(), static_cast<Eigen::Index>(D), static_cast<Eigen::Index>(n));
  Eigen::VectorXd mean = X.rowwise().mean();
  Eigen::MatrixXd centred = X.colwise() - mean;
  Eigen::MatrixXd covariance = centred * centred.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  Eigen::MatrixXd axes(static_cast<Eigen::Index>(D), static_cast<Eigen::Index>(m));
  for(std::size_t a = 0; a < m; ++a) {
    Eigen::VectorXd axis = solver.eigenvectors().col(Eigen::Index(D - 1 - a));
    Eigen::Index largest;
    axis.cwiseAbs().maxCoeff(&largest);
    axes.col(static_cast<Eigen::Index>(a)) = axis(largest) < 0 ? Eigen::VectorXd(-axis) : axis;
  }
  Eigen::MatrixXd projected = axes.transpose() * centred;
  for(std::size_t i = 0; i < n; ++i) {
    for(std::size_t a = 0; a < m; ++a) row[a] = projected(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i));
    result.push_back(row);
  }
  return result;
}

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_PROJECTION_H
