// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The regions of a set of inconsistent simplices: their vertex sets, joined
// where two simplices share a vertex. The repair works region by region; the
// warnings say how wide the widest one left is.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_INCONSISTENT_REGIONS_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_INCONSISTENT_REGIONS_H

#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>

#include <CGAL/Simplicial_complex_d/internal/Union_find.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// The vertex sets of the simplices `inconsistent` (flat, `width` ids each,
// over `points` points), each sorted, ordered by their smallest vertex (a
// deterministic order). With `in_region`, a simplex `s` brings only its
// vertices `v` for which `in_region(s, v)`: the repair's long simplices,
// only the vertices whose stars have them (internal/Star_repair.h).
inline std::vector<std::vector<std::uint32_t>>
inconsistent_regions(const std::vector<std::uint32_t>& inconsistent, std::size_t width, std::size_t points,
                     const std::function<bool(const std::uint32_t*, std::uint32_t)>& in_region = {})
{
  if(inconsistent.empty()) return {};
  Simplicial_complex_d::internal::Union_find<std::uint32_t> sets(points);
  std::vector<std::uint32_t> vertices;
  for(const std::uint32_t* s : Flat_simplices(inconsistent, width)) {
    const std::size_t first = vertices.size();
    for(std::size_t j = 0; j < width; ++j)
      if(!in_region || in_region(s, s[j])) vertices.push_back(s[j]);
    for(std::size_t j = first + 1; j < vertices.size(); ++j) sets.unite(vertices[first], vertices[j]);
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> by_root;
  for(std::uint32_t v : vertices) by_root.emplace_back(sets.root(v), v);
  std::sort(by_root.begin(), by_root.end());
  std::vector<std::vector<std::uint32_t>> regions;
  for(std::size_t i = 0; i < by_root.size(); ++i) {
    if(i == 0 || by_root[i].first != by_root[i - 1].first) regions.emplace_back();
    regions.back().push_back(by_root[i].second);
  }
  std::sort(regions.begin(), regions.end());
  return regions;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_INCONSISTENT_REGIONS_H
