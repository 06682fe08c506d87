// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The geometry of the repair's holes (internal/Star_repair.h): the kept
// simplices at pinched vertices, the candidates that fill a hole (new ones
// on its open faces, local Delaunay faces), and the hole vertices a filling
// leaves out, put back into the simplex they project into.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_HOLE_CANDIDATES_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_HOLE_CANDIDATES_H

#include <CGAL/Tangential_complex_reconstruction/internal/Hole_filling.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Local_delaunay_faces.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Projection_onto_simplex.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Removal_types.h>

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>
#include <CGAL/Simplicial_complex_d/internal/Union_find.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// The kept simplices at the vertices of the hole whose kept simplices form
// several parts, connected through the ridges of the vertex's link.
inline std::vector<Simplex_key> kept_at_pinched_vertices(const std::set<Simplex_key>& kept,
                                                  const std::set<std::uint32_t>& vertices)
{
  std::map<std::uint32_t, std::vector<const Simplex_key*>> at;
  for(const Simplex_key& s : kept)
    for(std::uint32_t v : s)
      if(vertices.count(v)) at[v].push_back(&s);
  std::set<Simplex_key> result;
  for(const auto& e : at) {
    Simplicial_complex_d::internal::Union_find<std::size_t> parts(e.second.size());
    std::map<Simplex_key, std::size_t> owner;  // ridge of the link -> a simplex that has it
    for(std::size_t i = 0; i < e.second.size(); ++i) {
      Simplex_key link;
      for(std::uint32_t w : *e.second[i])
        if(w != e.first) link.push_back(w);
      for(const Simplex_key& r : facets_of(link)) parts.unite(i, owner.emplace(r, i).first->second);
    }
    bool several = false;
    for(std::size_t i = 1; i < e.second.size(); ++i) several |= parts.root(i) != parts.root(0);
    if(several)
      for(const Simplex_key* s : e.second) result.insert(*s);
  }
  return std::vector<Simplex_key>(result.begin(), result.end());
}

inline double circumradius(const Simplicial_complex_d::Point_cloud_d& points, const Simplex_key& s)
{
  return Simplicial_complex_d::simplex_shape(points, s.begin(), s.end()).circumradius;
}


// The candidates, smallest circumradius first.
inline std::vector<Simplex_key> by_circumradius(const Simplicial_complex_d::Point_cloud_d& points, const std::vector<Simplex_key>& candidates)
{
  std::vector<std::pair<double, Simplex_key>> key;
  for(const Simplex_key& s : candidates) key.emplace_back(circumradius(points, s), s);
  std::sort(key.begin(), key.end());
  std::vector<Simplex_key> sorted;
  for(auto& e : key) sorted.push_back(std::move(e.second));
  return sorted;
}

// The local Delaunay faces of the hole's points and its kept simplices'
// points, with all vertices in the hole, not kept or known; smallest circumradius first.
inline std::vector<Simplex_key> delaunay_candidates(const Simplicial_complex_d::Point_cloud_d& points, const Hole& hole,
                                                    const std::set<Simplex_key>& known)
{
  std::set<std::uint32_t> around(hole.vertices.begin(), hole.vertices.end());
  for(const Simplex_key& s : hole.kept) around.insert(s.begin(), s.end());
  const std::set<Simplex_key> kept(hole.kept.begin(), hole.kept.end());
  std::vector<Simplex_key> faces;
  for(Simplex_key& f : local_delaunay_faces(points, std::vector<std::uint32_t>(around.begin(), around.end()), hole.k, hole.vertices))
    if(!kept.count(f) && !known.count(f)) faces.push_back(std::move(f));
  return by_circumradius(points, faces);
}

// Whether v's orthogonal projection onto the affine hull of s lies in s
// (all barycentric coordinates at least -1e-9).
inline bool projects_into(const Simplicial_complex_d::Point_cloud_d& points, std::uint32_t v, const Simplex_key& s)
{
  const Eigen::Map<const Eigen::VectorXd> x(points.point(v), Eigen::Index(points.dimension()));
  return project_onto_simplex(points, s.data(), s.size(), x).inside(1e-9);
}


// A hole vertex the filling leaves out goes into the chosen simplex it
// projects into (the nearest centroid among them), which it subdivides
// (the complex stays a manifold); with none, it stays out and is counted.
inline void cover_left_out_vertices(const Simplicial_complex_d::Point_cloud_d& points, const Hole& hole, std::vector<Simplex_key>& chosen,
                                    Repair_outcome& outcome)
{
  std::set<std::uint32_t> covered;
  for(const Simplex_key& s : hole.kept) covered.insert(s.begin(), s.end());
  for(const Simplex_key& s : chosen) covered.insert(s.begin(), s.end());
  const std::size_t D = points.dimension();
  for(std::uint32_t v : hole.vertices) {
    if(covered.count(v)) continue;
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t at = 0;
    for(std::size_t i = 0; i < chosen.size(); ++i) {
      if(!projects_into(points, v, chosen[i])) continue;
      double d2 = 0;
      for(std::size_t c = 0; c < D; ++c) {
        double m = 0;
        for(std::uint32_t w : chosen[i]) m += points.coordinate(w, c);
        m = m / double(chosen[i].size()) - points.coordinate(v, c);
        d2 += m * m;
      }
      if(d2 < nearest) { nearest = d2; at = i; }
    }
    if(!(nearest < std::numeric_limits<double>::infinity())) {
      ++outcome.left_out_vertices;
      continue;
    }
    ++outcome.reinserted_vertices;
    const Simplex_key split = chosen[at];
    chosen.erase(chosen.begin() + std::ptrdiff_t(at));
    for(Simplex_key f : facets_of(split)) {
      f.insert(std::upper_bound(f.begin(), f.end(), v), v);
      chosen.push_back(f);
    }
    covered.insert(v);
  }
}

// New simplices: each open face with each of the hole vertices nearest
// to its centroid, smallest circumradius first.
inline std::vector<Simplex_key> new_candidates(const Simplicial_complex_d::Point_cloud_d& points, const Hole& hole, const std::set<Simplex_key>& known)
{
  const std::set<Simplex_key> kept(hole.kept.begin(), hole.kept.end());
  const std::size_t D = points.dimension(), apexes = 4 * (std::size_t(hole.k) + 1);
  std::vector<std::pair<double, Simplex_key>> made;
  std::set<Simplex_key> seen;
  for(const Simplex_key& face : hole.open_faces) {
    std::vector<double> centroid(D, 0.);
    for(std::uint32_t v : face)
      for(std::size_t c = 0; c < D; ++c) centroid[c] += points.coordinate(v, c) / double(face.size());
    std::vector<std::pair<double, std::uint32_t>> near;
    for(std::uint32_t w : hole.vertices) {
      if(std::binary_search(face.begin(), face.end(), w)) continue;
      double d2 = 0;
      for(std::size_t c = 0; c < D; ++c) d2 += (points.coordinate(w, c) - centroid[c]) * (points.coordinate(w, c) - centroid[c]);
      near.emplace_back(d2, w);
    }
    const std::size_t m = (std::min)(apexes, near.size());
    std::partial_sort(near.begin(), near.begin() + std::ptrdiff_t(m), near.end());
    for(std::size_t a = 0; a < m; ++a) {
      Simplex_key s = face;
      s.insert(std::upper_bound(s.begin(), s.end(), near[a].second), near[a].second);
      if(kept.count(s) || known.count(s) || !seen.insert(s).second) continue;
      const double r = circumradius(points, s);
      if(r < std::numeric_limits<double>::infinity()) made.emplace_back(r, s);
    }
  }
  std::sort(made.begin(), made.end());
  std::vector<Simplex_key> result;
  for(auto& e : made) result.push_back(std::move(e.second));
  return result;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_HOLE_CANDIDATES_H
