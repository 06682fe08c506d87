// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tangent space at a point by local principal component analysis, in time
// linear in the ambient dimension D: the principal directions of the
// centered neighborhood come from its (K+1) x (K+1) Gram matrix, never from
// the D x D covariance matrix.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_TANGENT_SPACE_ESTIMATION_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_TANGENT_SPACE_ESTIMATION_H

#include <CGAL/Tangential_complex_reconstruction/internal/Compiled_functions.h>
#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>

#include <Eigen/Dense>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// Writes to `basis` (D x k, orthonormal columns) the k principal directions
// of point p and its neighbors.
CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INLINE void estimate_tangent_space(const Simplicial_complex_d::Point_cloud_d& points, std::size_t p,
                                                                          const std::vector<Simplicial_complex_d::Neighbor>& neighbors, int k,
                                                                          Eigen::Ref<Eigen::MatrixXd> basis);

// Orthonormal basis (D x k) of the span of the k given vectors (columns of
// `spanning`), or false when they do not span k dimensions.
CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INLINE bool orthonormalize(const Eigen::MatrixXd& spanning, Eigen::Ref<Eigen::MatrixXd> basis);

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED
#include <CGAL/Tangential_complex_reconstruction/internal/Tangent_space_estimation_impl.h>
#endif

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_TANGENT_SPACE_ESTIMATION_H
