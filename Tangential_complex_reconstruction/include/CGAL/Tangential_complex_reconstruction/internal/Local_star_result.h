// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LOCAL_STAR_RESULT_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LOCAL_STAR_RESULT_H

#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// What one star computation found.
struct Local_star_result
{
  // The k-simplices of the star, (k+1) sorted vertex ids each, sorted.
  std::vector<std::uint32_t> simplices;
  // The neighbors used span T_p and the star is bounded.
  bool complete = false;
  // Cells were left out: unbounded, or with their power center farther from
  // p than the reach (a point at the boundary of the sample).
  bool truncated = false;
  // Distance from p within which every point must have been used for the
  // star to be the one of all points (valid when complete).
  double certified_radius = 0;
  // Largest squared power radius of a cell (infinite for a cell too flat to
  // solve, or an incomplete star): the certified radius for a weight bound W
  // is sqrt(r2 + w_p) + sqrt(r2 + W).
  double max_squared_radius = std::numeric_limits<double>::infinity();
};

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LOCAL_STAR_RESULT_H
