// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "Projection.h"

#include <Eigen/Dense>

namespace Lab {

void Projection::use_coordinates(std::size_t dimension, const std::array<std::size_t, 3>& c)
{
  origin_.assign(dimension, 0.);
  for(std::size_t a = 0; a < 3; ++a) {
    axes_[a].assign(dimension, 0.);
    if(c[a] < dimension) axes_[a][c[a]] = 1.;
  }
  description_ = QString("coordinates %1 %2 %3").arg(c[0] + 1).arg(c[1] + 1).arg(c[2] + 1);
}

void Projection::fit(const CGAL::Simplicial_complex_d::Point_cloud_d& points)
{
  const std::size_t D = points.dimension(), n = points.size();
  if(D <= 3 || n == 0) {
    use_coordinates(D, {0, 1, 2});
    return;
  }
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(Eigen::Index(D));
  for(std::size_t i = 0; i < n; ++i) mean += Eigen::Map<const Eigen::VectorXd>(points.point(i), Eigen::Index(D));
  mean /= double(n);
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(Eigen::Index(D), Eigen::Index(D));
  for(std::size_t i = 0; i < n; ++i) {
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(points.point(i), Eigen::Index(D)) - mean;
    covariance.noalias() += x * x.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);  // increasing eigenvalues
  origin_.assign(mean.data(), mean.data() + D);
  for(std::size_t a = 0; a < 3; ++a) {
    const Eigen::VectorXd axis = solver.eigenvectors().col(Eigen::Index(D - 1 - a));
    axes_[a].assign(axis.data(), axis.data() + D);
  }
  description_ = QString("3 principal axes of R^%1").arg(D);
}

QVector3D Projection::operator()(const double* p, std::size_t dimension) const
{
  float c[3] = {0, 0, 0};
  if(dimension != origin_.size()) return QVector3D();  // an item of another dimension than the fitted one
  for(std::size_t a = 0; a < 3; ++a) {
    double s = 0;
    for(std::size_t j = 0; j < dimension; ++j) s += (p[j] - origin_[j]) * axes_[a][j];
    c[a] = float(s);
  }
  return QVector3D(c[0], c[1], c[2]);
}

} // namespace Lab
