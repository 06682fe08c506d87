// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Principal axes of a point cloud, in time linear in the ambient dimension D:
// on at most `sample_size` evenly spaced points, from the s x s Gram matrix
// when s < D (cost s^2 D), from the D x D covariance otherwise (cost s D^2).

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Compiled_functions.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

struct Principal_axes
{
  Eigen::VectorXd mean;       // D
  Eigen::MatrixXd axes;       // D x r, orthonormal columns, largest variance first
  Eigen::VectorXd variances;  // r, decreasing
};

// Orthonormal axes of the centered rows of `X` (s x D), largest variance first,
// each signed so that its largest entry is positive (deterministic output);
// all the variances, but only the first `max_axes` axes.
CGAL_SIMPLICIAL_COMPLEX_D_INLINE void principal_axes_of_rows(const Eigen::MatrixXd& X, Principal_axes& result,
                                                             Eigen::Index max_axes = std::numeric_limits<Eigen::Index>::max());

// The principal axes of (a regular subsample of at most `sample_size` of) the points.
CGAL_SIMPLICIAL_COMPLEX_D_INLINE Principal_axes principal_axes(const Point_cloud_d& points, std::size_t sample_size = 2000);

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED
#include <CGAL/Simplicial_complex_d/internal/Principal_axes_impl.h>
#endif

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_H
