// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What a user should read before trusting a tangential complex: the plain
// sentences of Statistics::warnings, each with its number, and the count of
// simplices much longer than the local sample spacing.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_RECONSTRUCTION_WARNINGS_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_RECONSTRUCTION_WARNINGS_H

#include <CGAL/Tangential_complex_reconstruction/Statistics.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Inconsistent_regions.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Long_simplex.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_set.h>

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <algorithm>
#include <cstdio>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// The k-simplices of the union of the stars with an edge longer than
// `factor` times the largest local spacing of their vertices. Each is counted
// once: from the star of its smallest vertex, or from `inconsistent` (flat)
// when that star lacks it.
inline std::size_t count_long_simplices(const Star_set& set, double factor)
{
  const std::size_t w = set.width();
  auto is_long = [&](const std::uint32_t* s) { return is_long_simplex(set.points, set.squared_spacing, s, w, factor); };
  std::size_t count = 0;
  for(std::uint32_t p = 0; p < set.size(); ++p)
    for(const std::uint32_t* s : set.star(p))
      if(s[0] == p) count += is_long(s);
  for(const std::uint32_t* s : set.inconsistent_simplices())
    if(!flat_contains(set.stars[s[0]], s, w)) count += is_long(s);
  return count;
}

// The number of regions of the inconsistent simplices `inconsistent` (flat,
// `width` ids each) and the vertices of the largest, into `s`.
inline void count_inconsistent_regions(const std::vector<std::uint32_t>& inconsistent, std::size_t width,
                                       std::size_t points, Statistics& s)
{
  const std::vector<std::vector<std::uint32_t>> regions = inconsistent_regions(inconsistent, width, points);
  s.inconsistent_regions_left = regions.size();
  s.largest_inconsistent_region_vertices = 0;
  for(const std::vector<std::uint32_t>& r : regions)
    s.largest_inconsistent_region_vertices = (std::max)(s.largest_inconsistent_region_vertices, r.size());
}

// The sentences of Statistics::warnings for `s`, with `inconsistent_left`
// inconsistent simplices.
inline std::vector<std::string> reconstruction_warnings(const Statistics& s, std::size_t inconsistent_left,
                                                        std::size_t points)
{
  auto n = [](std::size_t x) { return std::to_string(x); };
  std::vector<std::string> w;
  if(s.normal_spread > Statistics::noisy_spread) {
    char spread[32];
    std::snprintf(spread, sizeof spread, "%.3f", s.normal_spread);
    w.push_back(std::string("the sample looks noisy: its points spread across the manifold by ") + spread +
                " times the local spacing (median, after a quadratic fit; clean samples stay below 0.02); "
                "consider denoising it (Simplicial_complex_d::smooth_by_local_pca(), the tool's --smooth)");
  }
  if(inconsistent_left > 0)
    w.push_back(n(inconsistent_left) + " inconsistent simplices are left: the stars of their vertices disagree, "
                "and the complex is not a manifold there");
  if(inconsistent_left > 0 && double(s.largest_inconsistent_region_vertices) > Statistics::wide_region_share * double(points))
    w.push_back("one inconsistent region spans " + n(s.largest_inconsistent_region_vertices) + " of the " + n(points) +
                " points, too wide to repair: the sample is probably too sparse for its intrinsic dimension "
                "(more time for the removal rarely helps, a denser sample does)");
  if(s.repair_boundary_regions > 0)
    w.push_back(n(s.repair_boundary_regions) + " inconsistent regions at the boundary of the sample were left as they "
                "are; if the manifold has no boundary, say so (closed_manifold, the tool's --closed)");
  if(s.repair_retriangulated_regions > 0)
    w.push_back(n(s.repair_retriangulated_regions) + " regions were retriangulated from local Delaunay faces "
                "(inside the sample, or anywhere with closed_manifold): there the complex is not the tangential complex (vertices put back by "
                "subdivision: " + n(s.repair_reinserted_vertices) + ", left out: " + n(s.repair_left_out_vertices) + ")");
  if(s.long_simplices > 0)
    w.push_back(n(s.long_simplices) + " simplices have an edge longer than " +
                n(std::size_t(Statistics::long_simplex_factor)) + " times the local sample spacing: they may span "
                "holes or gaps of the sample, and the Betti numbers be those of the shape with them filled");
  if(s.repair_untried_regions > 0)
    w.push_back("the inconsistency removal stopped at its time limit, " + n(s.repair_untried_regions) +
                " inconsistent regions were not tried by the repair");
  else if(s.removal_time_limit_reached)
    w.push_back("the inconsistency removal stopped at its time limit");
  return w;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_RECONSTRUCTION_WARNINGS_H
