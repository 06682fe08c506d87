// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_NOISE_ESTIMATE_H
#define CGAL_SIMPLICIAL_COMPLEX_D_NOISE_ESTIMATE_H

#include <CGAL/Simplicial_complex_d/internal/Compiled_functions.h>
#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef

How far the points of a sample of a `k`-manifold spread across it, relative
to the sample spacing: at each of at most `max_points` evenly spaced points,
the normal coordinates of the point and its nearest neighbors (in the frame
of their `k` principal axes) are fitted by quadratic functions of their
tangent coordinates, which absorbs the curvature; the root-mean-square
residual, over the distance from the point to its `max(2k, 6)`-th neighbor,
is the point's spread. The result is the median spread.

Measured on 2026-12-16: below 0.02 on clean samples (0.016 on the coarse
`tore3D_1307.off`, 0.015 on `Kl.off`, 0.001 on `SO3_10000.off`, 0 to 0.002 on
exact spheres, disks and Moebius bands), 0.055 on the scanned `bunny_5000.off`,
0.044 to 0.14 on spheres and tori with Gaussian noise of 0.3% to 1% of their
size, where the tangential complex needs smoothing from about 0.07 on.

Returns 0 when there are too few points for the fit (`3 (k+1)(k+2)/2 + 1`).
\throws std::invalid_argument when `k` is not in [1, D).
*/
CGAL_SIMPLICIAL_COMPLEX_D_INLINE double estimate_normal_spread(const Point_cloud_d& points, const Neighbor_search_d& search, int k,
                                                               std::size_t max_points = 300);

} // namespace Simplicial_complex_d
} // namespace CGAL

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED
#include <CGAL/Simplicial_complex_d/internal/Noise_estimate_impl.h>
#endif

#endif // CGAL_SIMPLICIAL_COMPLEX_D_NOISE_ESTIMATE_H
