// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Whether a simplex is long: an edge longer than `factor` times the local
// spacing of its vertices (the largest of their distances to their m-th
// nearest neighbor, Star_set::squared_spacing). The warnings count them;
// the repair refuses a retriangulation that joins two rims with them.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LONG_SIMPLEX_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LONG_SIMPLEX_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

inline bool is_long_simplex(const Simplicial_complex_d::Point_cloud_d& points, const std::vector<double>& squared_spacing,
                            const std::uint32_t* s, std::size_t width, double factor)
{
  const std::size_t D = points.dimension();
  double spacing2 = 0, longest2 = 0;
  for(std::size_t a = 0; a < width; ++a) {
    spacing2 = (std::max)(spacing2, squared_spacing[s[a]]);
    for(std::size_t b = a + 1; b < width; ++b) {
      double d2 = 0;
      for(std::size_t c = 0; c < D; ++c) {
        const double x = points.coordinate(s[a], c) - points.coordinate(s[b], c);
        d2 += x * x;
      }
      longest2 = (std::max)(longest2, d2);
    }
  }
  return longest2 > factor * factor * spacing2;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LONG_SIMPLEX_H
