// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_COORDINATE_CHECKS_H
#define CGAL_SIMPLICIAL_COMPLEX_D_COORDINATE_CHECKS_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef

The largest absolute value of a coordinate for which squared distances
between points of R^`dimension` cannot overflow a double: `1e150 / sqrt(D)`.
*/
inline double largest_safe_coordinate(std::size_t dimension)
{
  return 1e150 / std::sqrt(double((std::max)(std::size_t(1), dimension)));
}

/*!
\ingroup PkgSimplicialComplexDRef

Checks that every coordinate is finite and at most
`largest_safe_coordinate(D)` in absolute value, so that the squared distances
the reconstructions compare are finite.

\throws std::invalid_argument naming the first point that fails, with its coordinate.
*/
inline void check_coordinates_for_squared_distances(const Point_cloud_d& points)
{
  const double limit = largest_safe_coordinate(points.dimension());
  for(std::size_t i = 0; i < points.size(); ++i)
    for(std::size_t c = 0; c < points.dimension(); ++c) {
      const double x = points.point(i)[c];
      if(!std::isfinite(x)) throw std::invalid_argument("point " + std::to_string(i) + " has a coordinate that is not finite");
      if(std::fabs(x) > limit) {
        char v[32], l[32];
        std::snprintf(v, sizeof v, "%g", x);
        std::snprintf(l, sizeof l, "%g", limit);
        throw std::invalid_argument("point " + std::to_string(i) + " has the coordinate " + v +
                                    ": squared distances overflow beyond " + l + "; rescale the points");
      }
    }
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_COORDINATE_CHECKS_H
