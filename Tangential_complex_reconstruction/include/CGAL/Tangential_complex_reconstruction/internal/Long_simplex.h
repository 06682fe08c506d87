// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Whether a simplex is long: an edge longer than `factor` times the local
// spacing of its vertices (the largest of their distances to their m-th
// nearest neighbor, Star_set::squared_spacing). The warnings count them;
// the repair refuses a retriangulation that joins two rims with them; the
// consistent part cuts them out, with (k = 2) the shorter ones that span a
// hole: every vertex on its rim (cut_simplex_flags()).

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LONG_SIMPLEX_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LONG_SIMPLEX_H

#include <CGAL/Tangential_complex_reconstruction/Statistics.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_set.h>

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/internal/Angular_gap.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <algorithm>
#include <memory>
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

// A simplex of a surface (k = 2) spans a hole when its edges reach over
// this many local spacings and all its vertices look like boundary points
// (the core's boundary evidence: their neighbors leave an angular gap).
// The stars of a hole's rim span a hole up to about 8 spacings across with
// simplices shorter than Statistics::long_simplex_factor: a sphere without
// 20 caps 4 spacings in radius (10^4 points) kept 7 of them filled.
constexpr double hole_spanning_factor = 3.;

// For each simplex of `flat` (width k + 1), whether the consistent part
// cuts it: long, or spanning a hole (see above).
inline std::vector<char> cut_simplex_flags(const Star_set& set, const std::vector<std::uint32_t>& flat)
{
  const std::size_t w = set.width();
  std::vector<char> cut;
  cut.reserve(flat.size() / w);
  // The angular gap is asked of the vertices of simplices long enough to span a hole, once each.
  std::unique_ptr<Simplicial_complex_d::Neighbor_search_d> search;
  std::vector<signed char> on_rim(set.k == 2 ? set.size() : 0, -1);
  auto rim = [&](std::uint32_t v) {
    if(on_rim[v] < 0) {
      if(!search) search = std::make_unique<Simplicial_complex_d::Neighbor_search_d>(set.original());
      on_rim[v] = Simplicial_complex_d::internal::looks_like_boundary_point(set.original(), *search, v) ? 1 : 0;
    }
    return on_rim[v] == 1;
  };
  for(const std::uint32_t* s : Flat_simplices(flat, w)) {
    bool spans = set.k == 2 && is_long_simplex(set.points, set.squared_spacing, s, w, hole_spanning_factor);
    for(std::size_t a = 0; a < w && spans; ++a) spans = rim(s[a]);
    cut.push_back(spans || is_long_simplex(set.points, set.squared_spacing, s, w, Statistics::long_simplex_factor));
  }
  return cut;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LONG_SIMPLEX_H
