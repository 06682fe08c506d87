// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The weight the skyline gives one point p (Boissonnat and Ghosh): its
// candidate configurations from the stars around it, each with the interval
// of p's weights over which the stars of its vertices disagree about it
// (internal/Flip_weight.h), and the highest point of their skyline
// (Simplicial_complex_d/internal/Skyline.h).

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_SKYLINE_WEIGHTS_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_SKYLINE_WEIGHTS_H

#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Flip_weight.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_set.h>
#include <CGAL/Simplicial_complex_d/internal/Skyline.h>

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// Writes the union of two sorted cells into tau when they share a facet
// (their union has k + 2 vertices).
inline bool union_of_adjacent(const std::uint32_t* a, const std::uint32_t* b, std::size_t width, std::uint32_t* tau)
{
  std::size_t i = 0, j = 0, t = 0;
  while(i < width || j < width) {
    if(t == width + 1) return false;
    if(j == width || (i < width && a[i] < b[j])) tau[t++] = a[i++];
    else if(i == width || b[j] < a[i]) tau[t++] = b[j++];
    else { tau[t++] = a[i++]; ++j; }
  }
  return t == width + 1;
}

// The configurations of k + 2 points, p among them, that the stars around
// p flip as p's weight varies: pairs of cells sharing a facet in the star
// of p or of a vertex of its link (a facet of a star cell opposite its
// point is shared in the stars of the facet's vertices). Sorted, flat.
inline std::vector<std::uint32_t> configurations_around(const Star_set& set, std::uint32_t p)
{
  const std::size_t width = set.width();
  std::vector<std::uint32_t> taus, around = set.link_of(p), tau(width + 1);
  if(around.empty()) around.push_back(p);
  for(std::uint32_t r : around) {
    const Flat_simplices star = set.star(r);
    for(std::size_t a = 0; a < star.size(); ++a)
      for(std::size_t b = a + 1; b < star.size(); ++b) {
        if(!union_of_adjacent(star[a], star[b], width, tau.data())) continue;
        if(std::binary_search(tau.begin(), tau.end(), p)) taus.insert(taus.end(), tau.begin(), tau.end());
      }
  }
  sort_flat_simplices(taus, width + 1);
  taus.erase(unique_flat(taus, width + 1), taus.end());
  return taus;
}

// The squared weight in [0, range] of p at the highest point of the skyline of its configurations.
inline double skyline_weight(const Star_set& set, std::uint32_t p, double range)
{
  const std::vector<std::uint32_t> taus = configurations_around(set, p);
  const std::size_t tau_width = set.width() + 1;
  std::vector<Simplicial_complex_d::internal::Weight_interval> intervals;
  for(const std::uint32_t* tau : Flat_simplices(taus, tau_width)) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for(std::size_t i = 0; i < tau_width; ++i) {
      auto flip = flip_weight(set.points, set.squared_weights, tau, set.k, p, set.points.point(tau[i]), set.basis(tau[i]));
      if(!flip) continue;
      low = (std::min)(low, *flip);
      high = (std::max)(high, *flip);
    }
    if(low < high)
      intervals.push_back({low, high, Simplicial_complex_d::simplex_shape(set.points, tau, tau + tau_width).thickness});
  }
  return Simplicial_complex_d::internal::highest_point_of_skyline(intervals, range).weight;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_SKYLINE_WEIGHTS_H
