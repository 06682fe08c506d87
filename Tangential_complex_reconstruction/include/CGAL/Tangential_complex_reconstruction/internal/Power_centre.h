// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The power centre on the tangent plane T_p of a k-simplex of a star of p:
// the point c of T_p with the same power |c - v|^2 - w(v) from all vertices
// v, and that power r2. A point q whose power |c - q|^2 - w(q) is smaller
// breaks the cell: this is how a new weight or position of q is checked
// against the stars it might change.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_POWER_CENTRE_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_POWER_CENTRE_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <Eigen/Dense>

#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

struct Power_centre
{
  Eigen::VectorXd centre;  // in R^D
  double squared_radius = std::numeric_limits<double>::infinity();  // infinite when degenerate
};

// `simplex`: k + 1 point ids; the plane passes through `origin` (D
// coordinates) and `basis` (D x k orthonormal) spans it.
inline Power_centre power_centre_on_plane(const Simplicial_complex_d::Point_cloud_d& points,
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
  Power_centre result;
  result.centre = o + basis * y;
  result.squared_radius = (result.centre - Eigen::Map<const Eigen::VectorXd>(points.point(simplex[0]), D)).squaredNorm() -
                          squared_weights[simplex[0]];
  return result;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_POWER_CENTRE_H
