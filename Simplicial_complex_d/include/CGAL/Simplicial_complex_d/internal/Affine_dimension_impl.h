// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_AFFINE_DIMENSION_IMPL_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_AFFINE_DIMENSION_IMPL_H

// Definitions of Simplicial_complex_d/internal/Affine_dimension.h (see internal/Compiled_functions.h).
#include <CGAL/Simplicial_complex_d/internal/Affine_dimension.h>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

CGAL_SIMPLICIAL_COMPLEX_D_INLINE std::size_t affine_dimension(const Point_cloud_d& points, std::size_t bound, double relative_tolerance)
{
  const std::size_t n = points.size(), D = points.dimension();
  if(n == 0) return 0;
  const double* origin = points.point(0);
  double extent = 0;
  for(std::size_t i = 1; i < n; ++i)
    for(std::size_t c = 0; c < D; ++c) extent = (std::max)(extent, std::fabs(points.point(i)[c] - origin[c]));
  if(extent == 0) return 0;
  std::vector<std::vector<double>> basis;  // orthonormal, in scaled coordinates
  std::vector<double> v(D), best(D);
  const double tolerance = relative_tolerance * relative_tolerance;  // on squared norms, where the extent is about 1
  while(basis.size() < bound) {
    double furthest = 0;
    for(std::size_t i = 1; i < n; ++i) {
      for(std::size_t c = 0; c < D; ++c) v[c] = (points.point(i)[c] - origin[c]) / extent;
      for(const auto& b : basis) {
        double dot = 0;
        for(std::size_t c = 0; c < D; ++c) dot += v[c] * b[c];
        for(std::size_t c = 0; c < D; ++c) v[c] -= dot * b[c];
      }
      double squared = 0;
      for(double x : v) squared += x * x;
      if(squared > furthest) {
        furthest = squared;
        best = v;
      }
    }
    if(!(furthest > tolerance)) break;
    const double norm = std::sqrt(furthest);
    for(double& x : best) x /= norm;
    basis.push_back(best);
  }
  return basis.size();
}

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_AFFINE_DIMENSION_IMPL_H
