// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The orthogonal projection of a point of R^D onto the affine hull of a
// simplex, in barycentric coordinates: where it falls, and how far it is.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_PROJECTION_ONTO_SIMPLEX_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_PROJECTION_ONTO_SIMPLEX_H

#include <CGAL/Tangential_complex_reconstruction/internal/Compiled_functions.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <Eigen/Dense>

#include <cstdint>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

struct Projection_onto_simplex
{
  Eigen::VectorXd coordinates;  // barycentric, but for the first vertex's (1 - their sum)
  double distance = 0;          // from the point to its projection

  // Whether the projection lies in the simplex, up to `tolerance`.
  bool inside(double tolerance = 0) const
  {
    if(!coordinates.allFinite()) return false;
    return coordinates.size() == 0 || (coordinates.minCoeff() >= -tolerance && coordinates.sum() <= 1 + tolerance);
  }
};

// Projects x onto the affine hull of the points ids[0], ..., ids[m - 1].
CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INLINE Projection_onto_simplex project_onto_simplex(const Simplicial_complex_d::Point_cloud_d& points,
                                                                                           const std::uint32_t* ids, std::size_t m,
                                                                                           const Eigen::Ref<const Eigen::VectorXd>& x);

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED
#include <CGAL/Tangential_complex_reconstruction/internal/Projection_onto_simplex_impl.h>
#endif

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_PROJECTION_ONTO_SIMPLEX_H
