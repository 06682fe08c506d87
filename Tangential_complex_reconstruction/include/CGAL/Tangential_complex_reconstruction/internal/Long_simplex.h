// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Whether a simplex is long: an edge longer than `factor` times the local
// spacing of its vertices (the largest of their distances to their m-th
// nearest neighbor, Star_set::squared_spacing). The warnings count them;
// the repair refuses a retriangulation that joins two rims with them; the
// consistent part cuts them out, with (k = 2) the shorter ones that span a
// hole (every vertex on its rim) or a gap between two rims (cut_simplex_flags()).

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LONG_SIMPLEX_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LONG_SIMPLEX_H

#include <CGAL/Tangential_complex_reconstruction/Statistics.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Rim_evidence.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_set.h>

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <CGAL/assertions.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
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

// A triangle spans a gap between two rims (a slit between two parts, a
// slot, a notch of the boundary) when one of its edges, longer than this
// many local spacings, leaves the sample at both its ends: each end looks
// like a boundary point, one at least on a long rim (Rim_evidence), and the
// edge is within 60 degrees of their directions out of the sample.
// blobby_3cc's three parts, 3.4 and 4.8 spacings apart (10^4 points), were
// joined by 31 such triangles of 2 to 3 local spacings; a slot 5 spacings
// wide (1,900 points) was made two holes by a bridge of 1.5 to 2.
constexpr double gap_spanning_factor = 1.5;

inline bool spans_gap(const Star_set& set, Rim_evidence& rims, const std::uint32_t* s)
{
  const std::size_t D = set.dimension(), w = set.width();
  double spacing2 = 0;
  for(std::size_t a = 0; a < w; ++a) spacing2 = (std::max)(spacing2, set.squared_spacing[s[a]]);
  const Simplicial_complex_d::Point_cloud_d& points = set.original();
  Eigen::VectorXd edge(D);
  for(std::size_t a = 0; a < w; ++a)
    for(std::size_t b = a + 1; b < w; ++b) {
      for(std::size_t c = 0; c < D; ++c) edge[Eigen::Index(c)] = points.coordinate(s[b], c) - points.coordinate(s[a], c);
      const double length2 = edge.squaredNorm();
      if(length2 <= gap_spanning_factor * gap_spanning_factor * spacing2) continue;
      if(!rims.looks_like_boundary(s[a]) || !rims.looks_like_boundary(s[b]) ||
         (!rims.on_long_rim(s[a]) && !rims.on_long_rim(s[b])))
        continue;
      const double half_length = std::sqrt(length2) / 2;  // cos 60 degrees
      if(rims.outward(s[a]).dot(edge) > half_length && -rims.outward(s[b]).dot(edge) > half_length) return true;
    }
  return false;
}

// Of the triangles (k = 2) `candidate` flags in `flat`, those reached from the
// boundary of the complex (an edge in no other triangle) or from a triangle
// `cut` flags, through edges they share with each other. A void of the
// sample beside a rim has points that look like the rim around it: its
// triangles, alone among kept ones, would open a new hole (a sphere without
// 8 caps, 10^4 points, got a ninth).
inline std::vector<char> reached_from_boundary(const std::vector<std::uint32_t>& flat, const std::vector<char>& cut,
                                               const std::vector<char>& candidate)
{
  CGAL_precondition(flat.size() == 3 * cut.size() && candidate.size() == cut.size());
  struct Edge_of { std::uint32_t a, b; std::size_t triangle; };
  std::vector<Edge_of> edges;
  for(std::size_t t = 0; t < cut.size(); ++t)
    for(std::size_t i = 0; i < 3; ++i) {
      const std::uint32_t a = flat[3 * t + i], b = flat[3 * t + (i + 1) % 3];
      edges.push_back({(std::min)(a, b), (std::max)(a, b), t});
    }
  std::sort(edges.begin(), edges.end(), [](const Edge_of& x, const Edge_of& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.triangle < y.triangle;
  });
  std::vector<std::vector<std::size_t>> across(cut.size());  // the candidates beside each triangle
  std::vector<char> reached(cut.size(), 0);
  std::vector<std::size_t> todo;
  for(std::size_t first = 0, last; first < edges.size(); first = last) {
    for(last = first + 1; last < edges.size() && edges[last].a == edges[first].a && edges[last].b == edges[first].b;)
      ++last;
    bool from_cut = last - first == 1;
    for(std::size_t e = first; e < last; ++e) from_cut = from_cut || cut[edges[e].triangle];
    for(std::size_t e = first; e < last; ++e) {
      const std::size_t t = edges[e].triangle;
      if(!candidate[t] || cut[t]) continue;
      if(from_cut && !reached[t]) { reached[t] = 1; todo.push_back(t); }
      for(std::size_t f = first; f < last; ++f)
        if(f != e) across[edges[f].triangle].push_back(t);
    }
  }
  while(!todo.empty()) {
    const std::size_t t = todo.back();
    todo.pop_back();
    for(const std::size_t u : across[t])
      if(!reached[u]) { reached[u] = 1; todo.push_back(u); }
  }
  return reached;
}

// Why the consistent part cuts a simplex (cut_simplex_flags()): long, or
// spanning a hole or a gap at the sample's rims.
constexpr char cut_as_long = 1, cut_as_span = 2;

// For each simplex of `flat` (width k + 1), whether the consistent part
// cuts it (0: no; otherwise why, above): long, spanning a hole or a gap.
inline std::vector<char> cut_simplex_flags(const Star_set& set, const std::vector<std::uint32_t>& flat)
{
  const std::size_t w = set.width();
  std::vector<char> cut, gap;
  cut.reserve(flat.size() / w);
  Rim_evidence rims(set.original());  // asked of the vertices of simplices long enough only
  bool any_gap = false;
  for(const std::uint32_t* s : Flat_simplices(flat, w)) {
    bool spans = set.k == 2 && is_long_simplex(set.points, set.squared_spacing, s, w, hole_spanning_factor);
    for(std::size_t a = 0; a < w && spans; ++a) spans = rims.looks_like_boundary(s[a]);
    cut.push_back(spans ? cut_as_span
                        : is_long_simplex(set.points, set.squared_spacing, s, w, Statistics::long_simplex_factor) ? cut_as_long
                                                                                                                 : 0);
    gap.push_back(set.k == 2 && !cut.back() && is_long_simplex(set.points, set.squared_spacing, s, w, gap_spanning_factor) &&
                  spans_gap(set, rims, s));
    any_gap = any_gap || gap.back();
  }
  if(!any_gap) return cut;
  const std::vector<char> reached = reached_from_boundary(flat, cut, gap);
  for(std::size_t t = 0; t < cut.size(); ++t)
    if(reached[t]) cut[t] = cut_as_span;
  return cut;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LONG_SIMPLEX_H
