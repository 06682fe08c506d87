// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The consistent part of a tangential complex: every simplex with a vertex
// of an inconsistent simplex is cut out (the stars of those vertices
// disagree, so none of their simplices is trusted; of a long one, cut out
// anyway, only the vertices whose stars have it), then, until the rest is
// a manifold with boundary, the simplices at the vertices whose link is
// neither a sphere nor a ball and at the facets in more than two simplices
// (pinches where two cuts nearly meet), but a triangle left hanging at a
// hole's rim by the cut of its span goes with the span (trim_hanging()).
// The cut simplices are grouped into
// regions joined by shared vertices, for the report.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_CONSISTENT_PART_EXTRACTION_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_CONSISTENT_PART_EXTRACTION_H

#include <CGAL/Tangential_complex_reconstruction/Consistent_part.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Long_simplex.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_set.h>

#include <CGAL/Simplicial_complex_d/Manifold_checks.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Union_find.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// The vertices whose stars are not trusted: those of the inconsistent
// simplices of `set`, but, of one that `cut` flags in `all` (cut_simplex_flags();
// empty: none), only those whose stars have a long one, and none for a span of
// a hole or gap at the sample's rims. A vertex at the end of another's fan of
// long triangles across a crease (the femur's, 10^4 points) has a star of its
// own that agrees with its neighbors': cutting it out made regions of 6
// vertices around it. The stars of two rims facing each other across a gap
// cover it, and may disagree only over the span, cut out anyway: cutting
// their stars out made a region 10 spacings across at the gap of
// `blobby_3cc` (seed 2).
inline std::vector<std::uint32_t> distrusted_vertices(const Star_set& set, const std::vector<std::uint32_t>& all,
                                                      const std::vector<char>& cut)
{
  const std::size_t w = set.width();
  std::map<std::vector<std::uint32_t>, char> cut_ones;
  for(std::size_t i = 0; i < cut.size(); ++i)
    if(cut[i]) cut_ones.emplace(std::vector<std::uint32_t>(all.data() + i * w, all.data() + (i + 1) * w), cut[i]);
  std::vector<std::uint32_t> result;
  for(const std::uint32_t* s : Flat_simplices(set.inconsistent, w)) {
    const auto found = cut_ones.empty() ? cut_ones.end() : cut_ones.find(std::vector<std::uint32_t>(s, s + w));
    const char why = found == cut_ones.end() ? 0 : found->second;
    if(why == cut_as_span) continue;
    for(std::size_t j = 0; j < w; ++j)
      if(why != cut_as_long || flat_contains(set.stars[s[j]], s, w)) result.push_back(s[j]);
  }
  return result;
}

// At the rim of a hole whose span was cut out (k = 2), a vertex `v` whose
// kept triangles form one fan and one more triangle, alone, left hanging
// there by the cut (a sphere without 20 caps, 10^4 points), keeps the fan:
// the other goes with the span (flagged in `hanging`, its vertices in
// `touched`). False, and nothing changed, for any other vertex.
inline bool trim_hanging(const std::vector<std::uint32_t>& all, std::vector<char>& kept, std::size_t width,
                         std::uint32_t v, std::vector<char>& hanging, std::vector<char>& touched)
{
  if(width != 3) return false;
  std::vector<std::size_t> at_v;
  std::map<std::uint32_t, std::uint32_t> parent;  // union-find over the other vertices
  auto root = [&](std::uint32_t a) {
    while(parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for(std::size_t i = 0; i < kept.size(); ++i) {
    const std::uint32_t* s = all.data() + i * width;
    if(!kept[i] || (s[0] != v && s[1] != v && s[2] != v)) continue;
    at_v.push_back(i);
    std::uint32_t ends[2], e = 0;
    for(std::size_t j = 0; j < width; ++j)
      if(s[j] != v) ends[e++] = s[j];
    for(std::uint32_t a : ends) parent.emplace(a, a);
    parent[root(ends[0])] = root(ends[1]);
  }
  std::map<std::uint32_t, std::size_t> fan_size;
  auto fan_of = [&](std::size_t i) {
    const std::uint32_t* s = all.data() + i * width;
    return root(s[0] != v ? s[0] : s[1]);
  };
  for(std::size_t i : at_v) ++fan_size[fan_of(i)];
  if(fan_size.size() < 2) return false;
  const auto largest = std::max_element(fan_size.begin(), fan_size.end(),
                                        [](const auto& a, const auto& b) { return a.second < b.second; })->first;
  std::size_t others = 0;
  for(const auto& f : fan_size) others += f.first == largest ? 0 : f.second;
  if(others > 1 || fan_size[largest] <= others) return false;
  for(std::size_t i : at_v)
    if(fan_of(i) != largest) {
      kept[i] = 0;
      hanging[i] = 1;
      for(std::size_t j = 0; j < width; ++j) touched[all[i * width + j]] = 1;
    }
  return true;
}

// `all`: the simplices of the stars, each once, flat; `distrusted_ones`: the
// vertices whose stars are not trusted (above); `points`: the input positions.
// `is_long` (empty: none) flags the simplices of `all` that span holes: they are cut out too.
template <class ConcurrencyTag>
Consistent_part consistent_part_of(const std::vector<std::uint32_t>& all, const std::vector<std::uint32_t>& distrusted_ones,
                                   std::size_t width, const Simplicial_complex_d::Point_cloud_d& points,
                                   const std::vector<char>& is_long = {})
{
  namespace SC = Simplicial_complex_d;
  const int k = int(width) - 1;
  const std::size_t n = points.size(), count = all.size() / width;
  Consistent_part part;
  auto build = [&](const std::vector<char>& kept) {
    SC::Abstract_simplicial_complex c;
    for(std::size_t i = 0; i < count; ++i)
      if(kept[i]) c.insert(SC::Vertex_range(all.data() + i * width, all.data() + (i + 1) * width));
    return c;
  };
  auto spans_hole = [&](std::size_t i) { return !is_long.empty() && is_long[i] != 0; };
  std::vector<char> kept(count, 1);
  for(std::size_t i = 0; i < count; ++i)
    if(spans_hole(i)) { kept[i] = 0; ++part.long_simplices_cut; }
  if(distrusted_ones.empty() && part.long_simplices_cut == 0) {
    part.complex = build(kept);
    return part;
  }
  std::vector<char> distrusted(n, 0);
  for(std::uint32_t v : distrusted_ones) distrusted[v] = 1;
  auto cut_at_distrusted = [&] {
    bool cut = false;
    for(std::size_t i = 0; i < count; ++i)
      if(kept[i])
        for(std::size_t j = 0; j < width; ++j)
          if(distrusted[all[i * width + j]]) { kept[i] = 0; cut = true; break; }
    return cut;
  };
  cut_at_distrusted();
  std::vector<char> at_span(n, 0), hanging(count, 0);
  for(std::size_t i = 0; i < count; ++i)
    if(spans_hole(i))
      for(std::size_t j = 0; j < width; ++j) at_span[all[i * width + j]] = 1;
  // Each pass cuts a ring around the failures; a few passes settle it.
  for(int pass = 0; pass < 32; ++pass) {
    part.complex = build(kept);
    if(part.complex.number_of_vertices() == 0) break;
    const SC::Check_result pseudo = SC::check_pseudomanifold(part.complex, k);
    const SC::Check_result links = SC::check_combinatorial_manifold<ConcurrencyTag>(part.complex, k);
    bool any = false;
    std::vector<char> touched(n, 0);  // vertices of the triangles trimmed in this pass
    bool trimmed = false;
    for(const SC::Check_result* r : {&pseudo, &links})
      for(const auto& s : r->failing_simplices) {
        const std::size_t v = std::size_t(s[0]);
        // A vertex whose star a trim of this pass changed is checked again in the next pass.
        if(r == &links && s.size() == 1 &&
           (touched[v] || (at_span[v] && !distrusted[v] && trim_hanging(all, kept, width, std::uint32_t(v), hanging, touched)))) {
          any = trimmed = true;
          continue;
        }
        for(auto w : s) { distrusted[std::size_t(w)] = 1; any = true; }
      }
    if(!any) break;
    if(!cut_at_distrusted() && !trimmed) break;
  }
  for(std::size_t i = 0; i < count; ++i) part.long_simplices_cut += hanging[i] != 0 ? 1 : 0;
  // The regions: the cut simplices joined by shared vertices.
  SC::internal::Union_find<std::size_t> regions(n);
  std::vector<char> in_cut(n, 0), in_kept(n, 0);
  for(std::size_t i = 0; i < count; ++i) {
    const std::uint32_t* s = all.data() + i * width;
    if(kept[i]) {
      for(std::size_t j = 0; j < width; ++j) in_kept[s[j]] = 1;
      continue;
    }
    if(spans_hole(i) || hanging[i]) continue;  // a hole's span, not a disagreement
    ++part.cut_simplices;
    for(std::size_t j = 0; j < width; ++j) {
      in_cut[s[j]] = 1;
      regions.unite(s[0], s[j]);
    }
  }
  std::map<std::size_t, std::size_t> index;  // root -> region
  std::vector<std::vector<std::uint32_t>> vertices;
  for(std::uint32_t v = 0; v < n; ++v) {
    if(!in_cut[v]) continue;
    if(!in_kept[v]) ++part.cut_vertices;
    auto it = index.emplace(regions.root(v), vertices.size()).first;
    if(it->second == vertices.size()) vertices.emplace_back();
    vertices[it->second].push_back(v);
  }
  std::vector<std::size_t> simplices(vertices.size(), 0);
  for(std::size_t i = 0; i < count; ++i)
    if(!kept[i] && !spans_hole(i) && !hanging[i]) ++simplices[index[regions.root(all[i * width])]];
  const std::size_t D = points.dimension();
  for(std::size_t r = 0; r < vertices.size(); ++r) {
    Cut_region region;
    region.simplices = simplices[r];
    region.vertices = vertices[r].size();
    region.center.assign(D, 0.);
    for(std::uint32_t v : vertices[r])
      for(std::size_t c = 0; c < D; ++c) region.center[c] += points.point(v)[c] / double(vertices[r].size());
    for(std::uint32_t v : vertices[r]) {
      double d2 = 0;
      for(std::size_t c = 0; c < D; ++c) d2 += (points.point(v)[c] - region.center[c]) * (points.point(v)[c] - region.center[c]);
      region.radius = (std::max)(region.radius, std::sqrt(d2));
    }
    part.regions.push_back(std::move(region));
  }
  std::stable_sort(part.regions.begin(), part.regions.end(),
                   [](const Cut_region& a, const Cut_region& b) { return a.simplices > b.simplices; });
  part.complete = part.cut_simplices == 0;
  return part;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_CONSISTENT_PART_EXTRACTION_H
