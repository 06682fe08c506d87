// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_PROJECTION_ONTO_SIMPLEX_IMPL_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_PROJECTION_ONTO_SIMPLEX_IMPL_H

// Definitions of Tangential_complex_reconstruction/internal/Projection_onto_simplex.h (see internal/Compiled_functions.h).
#include <CGAL/Tangential_complex_reconstruction/internal/Projection_onto_simplex.h>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INLINE Projection_onto_simplex project_onto_simplex(const Simplicial_complex_d::Point_cloud_d& points,
                                                                                           const std::uint32_t* ids, std::size_t m,
                                                                                           const Eigen::Ref<const Eigen::VectorXd>& x)
{
  const Eigen::Index D = Eigen::Index(points.dimension()), j = Eigen::Index(m) - 1;
  Eigen::Map<const Eigen::VectorXd> v0(points.point(ids[0]), D);
  Projection_onto_simplex p;
  if(j == 0) {
    p.distance = (x - v0).norm();
    return p;
  }
  Eigen::MatrixXd E(D, j);
  for(Eigen::Index c = 0; c < j; ++c) E.col(c) = Eigen::Map<const Eigen::VectorXd>(points.point(ids[c + 1]), D) - v0;
  p.coordinates = E.colPivHouseholderQr().solve(x - v0);
  p.distance = (x - v0 - E * p.coordinates).norm();
  return p;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_PROJECTION_ONTO_SIMPLEX_IMPL_H
