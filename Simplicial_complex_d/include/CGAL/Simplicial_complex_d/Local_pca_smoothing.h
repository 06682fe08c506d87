// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_LOCAL_PCA_SMOOTHING_H
#define CGAL_SIMPLICIAL_COMPLEX_D_LOCAL_PCA_SMOOTHING_H

#include <CGAL/Simplicial_complex_d/internal/Compiled_functions.h>
#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>

#include <Eigen/Dense>

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef
Denoises a sample of a `k`-manifold: each point moves to its projection onto
the affine `k`-plane of its `neighbors` nearest neighbors (through their
centroid, along their `k` principal axes), all from the positions of the
previous pass, `iterations` times. Noise across the manifold shrinks by about
the square root of the number of neighbors each pass; the price is a bias
towards the inside of curved parts, of the order of the squared radius of a
neighborhood over the radius of curvature.
\throws std::invalid_argument when `k` is not in [1, D) or `neighbors < k`.
*/
CGAL_SIMPLICIAL_COMPLEX_D_INLINE Point_cloud_d smooth_by_local_pca(const Point_cloud_d& points, int k, std::size_t neighbors = 30,
                                                                   int iterations = 2);

} // namespace Simplicial_complex_d
} // namespace CGAL

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED
#include <CGAL/Simplicial_complex_d/internal/Local_pca_smoothing_impl.h>
#endif

#endif // CGAL_SIMPLICIAL_COMPLEX_D_LOCAL_PCA_SMOOTHING_H
