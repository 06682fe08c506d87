// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_POWER_CENTER_IMPL_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_POWER_CENTER_IMPL_H

// Definitions of Tangential_complex_reconstruction/internal/Power_center.h (see internal/Compiled_functions.h).
#include <CGAL/Tangential_complex_reconstruction/internal/Power_center.h>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INLINE Power_center power_center_on_plane(const Simplicial_complex_d::Point_cloud_d& points,
                                                                                 const std::vector<double>& squared_weights, const std::uint32_t* simplex,
                                                                                 int k, const double* origin, const Eigen::Ref<const Eigen::MatrixXd>& basis)
{
  const Eigen::Index D = Eigen::Index(points.dimension());
  Eigen::Map<const Eigen::VectorXd> o(origin, D);
  // c = o + B y, x_i = v_i - o: |B y - x_i|^2 - w_i is the same for all i, that is
  // 2 (x_i - x_0) . B y = |x_i|^2 - w_i - |x_0|^2 + w_0.
  const Eigen::VectorXd y0 = basis.transpose() * (Eigen::Map<const Eigen::VectorXd>(points.point(simplex[0]), D) - o);
  const double n0 = (Eigen::Map<const Eigen::VectorXd>(points.point(simplex[0]), D) - o).squaredNorm() - squared_weights[simplex[0]];
  Eigen::MatrixXd A(k, k);
  Eigen::VectorXd b(k);
  for(int i = 1; i <= k; ++i) {
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(points.point(simplex[i]), D) - o;
    A.row(i - 1) = 2 * (basis.transpose() * x - y0).transpose();
    b(i - 1) = x.squaredNorm() - squared_weights[simplex[i]] - n0;
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
  if(!lu.isInvertible()) return {};
  const Eigen::VectorXd y = lu.solve(b);
  Power_center result;
  result.center = o + basis * y;
  result.squared_radius = (result.center - Eigen::Map<const Eigen::VectorXd>(points.point(simplex[0]), D)).squaredNorm() -
                          squared_weights[simplex[0]];
  return result;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_POWER_CENTER_IMPL_H
