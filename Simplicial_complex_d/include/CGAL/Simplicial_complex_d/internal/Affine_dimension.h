// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Dimension of the affine span of a point cloud, up to a bound, by greedy
// furthest-point Gram-Schmidt: O(n D bound^2), so that a reconstruction can
// refuse points that are all on a line (or in any flat thinner than k)
// before it projects them onto planes they do not span.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_AFFINE_DIMENSION_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_AFFINE_DIMENSION_H

#include <CGAL/Simplicial_complex_d/internal/Compiled_functions.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

// min(bound, dimension of the affine span), a direction counting when some
// point is further than `relative_tolerance` times the cloud's extent from the
// span of the directions before. Coordinates are scaled by the extent first,
// so that neither 1e300 nor 1e-300 overflows or underflows.
CGAL_SIMPLICIAL_COMPLEX_D_INLINE std::size_t affine_dimension(const Point_cloud_d& points, std::size_t bound, double relative_tolerance = 1e-10);

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED
#include <CGAL/Simplicial_complex_d/internal/Affine_dimension_impl.h>
#endif

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_AFFINE_DIMENSION_H
