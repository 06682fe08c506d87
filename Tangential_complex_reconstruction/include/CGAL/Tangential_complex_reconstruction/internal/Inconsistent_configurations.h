// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Boissonnat and Ghosh's inconsistent configurations: an inconsistent
// simplex sigma is in the star of p, not in that of its vertex q; the point
// u of the star of q with the least power from the center of sigma on T_q is
// the one whose cell T_q crosses instead, and sigma + u is a (k+1)-simplex
// witnessed by the two stars: the configuration that makes them disagree.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_INCONSISTENT_CONFIGURATIONS_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_INCONSISTENT_CONFIGURATIONS_H

#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Power_center.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_set.h>

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// The distinct inconsistent configurations (k + 2 sorted ids each, flat, sorted).
inline std::vector<std::uint32_t> inconsistent_configurations(const Star_set& set)
{
  const std::size_t D = set.dimension(), width = set.width();
  const Simplicial_complex_d::Point_cloud_d& points = set.points;
  const std::vector<double>& squared_weights = set.squared_weights;
  const std::vector<std::vector<std::uint32_t>>& stars = set.stars;
  std::vector<std::uint32_t> found;
  for(const std::uint32_t* sigma : set.inconsistent_simplices()) {
    for(std::size_t i = 0; i < width; ++i) {
      const std::uint32_t q = sigma[i];
      if(flat_contains(stars[q], sigma, width)) continue;
      const Power_center c = power_center_on_plane(points, squared_weights, sigma, set.k, points.point(q), set.basis(q));
      if(!std::isfinite(c.squared_radius)) continue;
      std::uint32_t best = std::uint32_t(-1);
      double best_power = c.squared_radius;
      for(std::uint32_t u : stars[q]) {
        if(std::find(sigma, sigma + width, u) != sigma + width) continue;
        const double power =
          (Eigen::Map<const Eigen::VectorXd>(points.point(u), Eigen::Index(D)) - c.center).squaredNorm() - squared_weights[u];
        if(power < best_power) { best_power = power; best = u; }
      }
      if(best == std::uint32_t(-1)) continue;
      std::vector<std::uint32_t> tau(sigma, sigma + width);
      tau.push_back(best);
      std::sort(tau.begin(), tau.end());
      found.insert(found.end(), tau.begin(), tau.end());
    }
  }
  sort_flat_simplices(found, width + 1);
  found.erase(unique_flat(found, width + 1), found.end());
  return found;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_INCONSISTENT_CONFIGURATIONS_H
