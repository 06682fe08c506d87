// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The power center on the tangent plane T_p of a k-simplex of a star of p:
// the point c of T_p with the same power |c - v|^2 - w(v) from all vertices
// v, and that power r2. A point q whose power |c - q|^2 - w(q) is smaller
// breaks the cell: this is how a new weight or position of q is checked
// against the stars it might change.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_POWER_CENTER_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_POWER_CENTER_H

#include <CGAL/Tangential_complex_reconstruction/internal/Compiled_functions.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <Eigen/Dense>

#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

struct Power_center
{
  Eigen::VectorXd center;  // in R^D
  double squared_radius = std::numeric_limits<double>::infinity();  // infinite when degenerate
};

// `simplex`: k + 1 point ids; the plane passes through `origin` (D
// coordinates) and `basis` (D x k orthonormal) spans it.
CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INLINE Power_center power_center_on_plane(const Simplicial_complex_d::Point_cloud_d& points,
                                                                                 const std::vector<double>& squared_weights, const std::uint32_t* simplex,
                                                                                 int k, const double* origin, const Eigen::Ref<const Eigen::MatrixXd>& basis);

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED
#include <CGAL/Tangential_complex_reconstruction/internal/Power_center_impl.h>
#endif

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_POWER_CENTER_H
