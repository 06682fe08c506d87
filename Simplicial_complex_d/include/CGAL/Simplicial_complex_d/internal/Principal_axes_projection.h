// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_PROJECTION_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_PROJECTION_H

#include <CGAL/Simplicial_complex_d/internal/Compiled_functions.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>

#include <Eigen/Dense>

#include <cmath>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

// The points expressed in R^m: for D <= m their coordinates padded with
// zeros, otherwise the coordinates of their centered projection onto the m
// principal axes (of largest variance first, computed on all points).
CGAL_SIMPLICIAL_COMPLEX_D_INLINE Point_cloud_d principal_axes_projection(const Point_cloud_d& points, std::size_t m);

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED
#include <CGAL/Simplicial_complex_d/internal/Principal_axes_projection_impl.h>
#endif

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_PROJECTION_H
