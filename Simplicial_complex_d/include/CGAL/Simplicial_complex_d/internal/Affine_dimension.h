// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Dimension of the affine span of a point cloud, up to a bound, by greedy
// furthest-point Gram-Schmidt: O(n D bound^2), so that a reconstruction can
// refuse points that are all on a line (or in any flat thinner than k)
// before it projects them onto planes they do not span.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_AFFINE_DIMENSION_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_AFFINE_DIMENSION_H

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
inline std::size_t affine_dimension(const Point_cloud_d& points, std::size_t bound, double relative_tolerance = 1e-10)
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

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_AFFINE_DIMENSION_H
