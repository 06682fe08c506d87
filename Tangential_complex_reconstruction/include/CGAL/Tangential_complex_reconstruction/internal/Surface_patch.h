// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Triangulated patches of a surface (k = 2) that fill a hole of the repair
// (internal/Star_repair.h): the hole's rim as cycles, a polygon's triangles
// of shortest length, flips that shorten a patch, and whether a patch
// closes the hole into a manifold.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_SURFACE_PATCH_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_SURFACE_PATCH_H

#include <CGAL/Tangential_complex_reconstruction/internal/Hole_filling.h>

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Union_find.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

inline double patch_distance(const Simplicial_complex_d::Point_cloud_d& points, std::uint32_t a, std::uint32_t b)
{
  return std::sqrt(points.squared_distance(a, b));
}

// The rim of `hole` as cycles of vertices, the longest (in vertices) first;
// empty when a rim vertex is on more or fewer than two open faces.
inline std::vector<std::vector<std::uint32_t>> rim_cycles(const Hole& hole)
{
  std::map<std::uint32_t, std::vector<std::uint32_t>> next;
  for(const Simplex_key& e : hole.open_faces) {
    next[e[0]].push_back(e[1]);
    next[e[1]].push_back(e[0]);
  }
  for(const auto& v : next)
    if(v.second.size() != 2) return {};
  std::vector<std::vector<std::uint32_t>> cycles;
  std::set<std::uint32_t> seen;
  for(const auto& v : next) {
    if(seen.count(v.first)) continue;
    std::vector<std::uint32_t> cycle{v.first};
    seen.insert(v.first);
    std::uint32_t before = v.first, at = v.second[0];
    while(!seen.count(at)) {
      cycle.push_back(at);
      seen.insert(at);
      const std::vector<std::uint32_t>& n = next[at];
      const std::uint32_t after = n[0] == before ? n[1] : n[0];
      before = at;
      at = after;
    }
    cycles.push_back(cycle);
  }
  std::stable_sort(cycles.begin(), cycles.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return cycles;
}

// Into `chosen`, the triangles of shortest total edge length that fill the polygon `c`.
inline void add_polygon_triangles(const Simplicial_complex_d::Point_cloud_d& points, const std::vector<std::uint32_t>& c,
                                  std::vector<Simplex_key>& chosen)
{
  const std::size_t m = c.size();
  std::vector<double> cost(m * m, 0.);
  std::vector<std::size_t> apex(m * m, 0);
  for(std::size_t gap = 2; gap < m; ++gap)
    for(std::size_t a = 0; a + gap < m; ++a) {
      const std::size_t b = a + gap;
      cost[a * m + b] = std::numeric_limits<double>::infinity();
      for(std::size_t x = a + 1; x < b; ++x) {
        const double t =
          cost[a * m + x] + cost[x * m + b] + patch_distance(points, c[a], c[x]) + patch_distance(points, c[x], c[b]);
        if(t < cost[a * m + b]) {
          cost[a * m + b] = t;
          apex[a * m + b] = x;
        }
      }
    }
  std::vector<std::pair<std::size_t, std::size_t>> todo{{0, m - 1}};
  while(!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    if(b < a + 2) continue;
    const std::size_t x = apex[a * m + b];
    Simplex_key t{c[a], c[x], c[b]};
    std::sort(t.begin(), t.end());
    chosen.push_back(t);
    todo.emplace_back(a, x);
    todo.emplace_back(x, b);
  }
}

// Whether the segments ab and cd cross, in any dimension: their closest
// points are inside both (the quadrilateral acbd is convex, a flip of ab
// to cd folds nothing).
inline bool segments_cross(const Simplicial_complex_d::Point_cloud_d& points, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                           std::uint32_t d)
{
  double uu = 0, uv = 0, vv = 0, uw = 0, vw = 0;
  for(std::size_t i = 0; i < points.dimension(); ++i) {
    const double u = points.coordinate(b, i) - points.coordinate(a, i);
    const double v = points.coordinate(d, i) - points.coordinate(c, i);
    const double w = points.coordinate(a, i) - points.coordinate(c, i);
    uu += u * u; uv += u * v; vv += v * v; uw += u * w; vw += v * w;
  }
  const double det = uu * vv - uv * uv;
  if(!(det > 1e-12 * uu * vv)) return false;  // parallel
  const double s = (uv * vw - vv * uw) / det, t = (uu * vw - uv * uw) / det;
  return s > 0 && s < 1 && t > 0 && t < 1;
}

// Each edge inside `chosen` (in two of its triangles) is flipped while the
// other diagonal of its two triangles is shorter in space, not an edge yet
// (of `chosen` or of the kept triangles, counted by edge in `kept_on`), and
// crosses it. A chart's distortion (a strip laid on a disk) gives long
// chords, which this shortens.
inline void shorten_by_flips(const Simplicial_complex_d::Point_cloud_d& points, const std::map<Simplex_key, int>& kept_on,
                             std::vector<Simplex_key>& chosen)
{
  using Edge = std::pair<std::uint32_t, std::uint32_t>;
  std::map<Edge, std::vector<std::size_t>> at;  // chosen triangles on each edge
  auto edge = [](std::uint32_t a, std::uint32_t b) { return a < b ? Edge(a, b) : Edge(b, a); };
  auto edges_of = [&](const Simplex_key& t) {
    return std::array<Edge, 3>{edge(t[0], t[1]), edge(t[1], t[2]), edge(t[0], t[2])};
  };
  for(std::size_t i = 0; i < chosen.size(); ++i)
    for(const Edge& e : edges_of(chosen[i])) at[e].push_back(i);
  auto is_edge = [&](const Edge& e) {
    const auto a = at.find(e);
    return (a != at.end() && !a->second.empty()) || kept_on.count(Simplex_key{e.first, e.second});
  };
  auto other = [](const Simplex_key& t, const Edge& e) {
    for(std::uint32_t v : t)
      if(v != e.first && v != e.second) return v;
    return t[0];
  };
  const std::size_t limit = 20 * chosen.size();
  for(std::size_t flips = 0, round = 0; round < 50; ++round) {
    bool flipped = false;
    for(auto& entry : at) {
      if(entry.second.size() != 2 || flips >= limit) continue;
      const Edge e = entry.first;
      const std::size_t t1 = entry.second[0], t2 = entry.second[1];
      const std::uint32_t c = other(chosen[t1], e), d = other(chosen[t2], e);
      const Edge f = edge(c, d);
      if(c == d || is_edge(f) || !(patch_distance(points, c, d) < patch_distance(points, e.first, e.second)) ||
         !segments_cross(points, e.first, e.second, c, d))
        continue;
      for(const Edge& g : edges_of(chosen[t1])) { auto& v = at[g]; v.erase(std::find(v.begin(), v.end(), t1)); }
      for(const Edge& g : edges_of(chosen[t2])) { auto& v = at[g]; v.erase(std::find(v.begin(), v.end(), t2)); }
      chosen[t1] = Simplex_key{e.first, c, d};
      chosen[t2] = Simplex_key{e.second, c, d};
      std::sort(chosen[t1].begin(), chosen[t1].end());
      std::sort(chosen[t2].begin(), chosen[t2].end());
      for(const Edge& g : edges_of(chosen[t1])) at[g].push_back(t1);
      for(const Edge& g : edges_of(chosen[t2])) at[g].push_back(t2);
      flipped = true;
      ++flips;
    }
    if(!flipped) break;
  }
}

// The link edges of v (the triangles at it without v), each vertex on two
// of them (every edge is in two triangles), are one cycle when connected.
inline bool link_is_one_cycle(std::uint32_t v, const std::vector<Simplex_key>& triangles)
{
  std::map<std::uint32_t, std::size_t> at;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for(const Simplex_key& t : triangles) {
    std::vector<std::uint32_t> e;
    for(std::uint32_t w : t)
      if(w != v) e.push_back(w);
    edges.emplace_back(e[0], e[1]);
    at.emplace(e[0], at.size());
    at.emplace(e[1], at.size());
  }
  Simplicial_complex_d::internal::Union_find<std::size_t> parts(at.size());
  for(const auto& e : edges) parts.unite(at.at(e.first), at.at(e.second));
  for(const auto& w : at)
    if(parts.root(w.second) != parts.root(0)) return false;
  return edges.size() == at.size();
}

// Whether `chosen` closes the hole into a manifold (`kept_on`: the kept
// triangles on each edge): no simplex kept, every edge of a chosen triangle
// in two triangles, every open face in one chosen, the link of every vertex
// one cycle.
inline bool closes_hole(const Hole& hole, const std::map<Simplex_key, int>& kept_on, const std::vector<Simplex_key>& chosen)
{
  if(chosen.empty()) return false;
  const std::set<Simplex_key> kept(hole.kept.begin(), hole.kept.end());
  std::map<Simplex_key, int> on = kept_on;
  std::map<std::uint32_t, std::vector<Simplex_key>> link;
  for(const Simplex_key& s : chosen) {
    if(kept.count(s)) return false;
    for(const Simplex_key& e : facets_of(s)) ++on[e];
    for(std::uint32_t v : s) link[v].clear();
  }
  for(const Simplex_key& s : chosen)
    for(const Simplex_key& e : facets_of(s))
      if(on.at(e) != 2) return false;
  for(const Simplex_key& e : hole.open_faces)
    if(on.at(e) != 2) return false;
  for(const Simplex_key& s : hole.kept)
    for(std::uint32_t v : s)
      if(link.count(v)) link[v].push_back(s);
  for(const Simplex_key& s : chosen)
    for(std::uint32_t v : s) link[v].push_back(s);
  for(const auto& l : link)
    if(!link_is_one_cycle(l.first, l.second)) return false;
  return true;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_SURFACE_PATCH_H
