// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_PROJECTION_IMPL_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_PROJECTION_IMPL_H

// Definitions of Simplicial_complex_d/internal/Principal_axes_projection.h (see internal/Compiled_functions.h).
#include <CGAL/Simplicial_complex_d/internal/Principal_axes_projection.h>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

CGAL_SIMPLICIAL_COMPLEX_D_INLINE Point_cloud_d principal_axes_projection(const Point_cloud_d& points, std::size_t m)
{
  const std::size_t D = points.dimension(), n = points.size();
  Point_cloud_d result(m);
  result.reserve(n);
  std::vector<double> row(m, 0.);
  if(D <= m) {
    for(std::size_t i = 0; i < n; ++i) {
      for(std::size_t j = 0; j < D; ++j) row[j] = points.coordinate(i, j);
      result.push_back(row);
    }
    return result;
  }
  Principal_axes pca = principal_axes(points, n);
  Eigen::Map<const Eigen::MatrixXd> X(points.coordinates().data(), static_cast<Eigen::Index>(D),
                                      static_cast<Eigen::Index>(n));
  // Fewer points than axes: the missing axes get zero coordinates.
  const Eigen::Index used = (std::min)(static_cast<Eigen::Index>(m), pca.axes.cols());
  Eigen::MatrixXd projected = pca.axes.leftCols(used).transpose() * (X.colwise() - pca.mean);
  for(std::size_t i = 0; i < n; ++i) {
    for(std::size_t a = 0; a < std::size_t(used); ++a) row[a] = projected(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i));
    result.push_back(row);
  }
  return result;
}

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PRINCIPAL_AXES_PROJECTION_IMPL_H
