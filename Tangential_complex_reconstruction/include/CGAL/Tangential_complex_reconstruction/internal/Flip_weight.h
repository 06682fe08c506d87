// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Where the star of a point r flips a configuration tau of k + 2 points, as
// a function of the weight of one of them, q: the weight w(q) at which the
// k + 2 weighted points have the same power from some point c of the plane
// of the star of r (T_r, or a chart). The k + 1 equations
// |c - v_i|^2 - w(v_i) = |c - v_0|^2 - w(v_0) are linear in (c, w(q)) once
// c = o_r + B_r y, so one (k+1) x (k+1) solve
// gives it. Two stars of tau's vertices that flip tau at different weights
// disagree for the weights in between: that is an inconsistent configuration.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_FLIP_WEIGHT_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_FLIP_WEIGHT_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <Eigen/Dense>

#include <cstdint>
#include <optional>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// Point v relative to the origin.
inline Eigen::VectorXd points_minus(const Simplicial_complex_d::Point_cloud_d& points, std::uint32_t v,
                                    const Eigen::Ref<const Eigen::VectorXd>& origin, Eigen::Index D)
{
  return Eigen::Map<const Eigen::VectorXd>(points.point(v), D) - origin;
}

// tau: k + 2 point ids, q among them; the star of r is computed in the
// plane through origin_r (D coordinates) spanned by basis_r (D x k orthonormal). Empty when the configuration does not flip at any single
// weight (degenerate system).
inline std::optional<double> flip_weight(const Simplicial_complex_d::Point_cloud_d& points,
                                         const std::vector<double>& squared_weights, const std::uint32_t* tau, int k,
                                         std::uint32_t q, const double* origin_r,
                                         const Eigen::Ref<const Eigen::MatrixXd>& basis_r)
{
  const Eigen::Index D = Eigen::Index(points.dimension());
  Eigen::Map<const Eigen::VectorXd> origin(origin_r, D);
  // The reference vertex v_0 is a vertex other than q.
  const std::uint32_t v0 = tau[0] != q ? tau[0] : tau[1];
  const Eigen::VectorXd x0 = points_minus(points, v0, origin, D);
  const double c0 = x0.squaredNorm() - squared_weights[v0];
  Eigen::MatrixXd A(k + 1, k + 1);
  Eigen::VectorXd b(k + 1);
  Eigen::Index row = 0;
  for(int i = 0; i < k + 2; ++i) {
    const std::uint32_t v = tau[i];
    if(v == v0) continue;
    const Eigen::VectorXd x = points_minus(points, v, origin, D);
    // 2 (x_0 - x) . B y + [v = q] (-w(q)) = |x_0|^2 - w_0 - |x|^2 + [v != q] w(v)
    A.row(row).head(k) = 2 * (basis_r.transpose() * (x0 - x)).transpose();
    A(row, k) = v == q ? -1. : 0.;
    b(row) = c0 - x.squaredNorm() + (v == q ? 0. : squared_weights[v]);
    ++row;
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
  if(!lu.isInvertible()) return std::nullopt;
  return lu.solve(b)(k);
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_FLIP_WEIGHT_H
