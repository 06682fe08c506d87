// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Repair of the inconsistencies the weights and moves leave: each region of
// inconsistent simplices is cut out of the complex, and the hole is filled
// (internal/Hole_filling.h) with simplices that some of the stars proposed,
// or, failing that, with new ones on the hole's vertices, or the region is
// widened by a ring of simplices and tried again. The last try retriangulates
// the region: the kept simplices at its pinched vertices go too, and the hole
// is filled from the removed simplices and the local Delaunay faces
// (internal/Local_delaunay_faces.h), smallest circumradius first. The stars of
// the hole's vertices become their stars in the filled complex, so they
// agree, and the stars of all other points are untouched.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_REPAIR_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_REPAIR_H

#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Hole_filling.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Inconsistent_regions.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Local_delaunay_faces.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Projection_onto_simplex.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Removal_types.h>

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>
#include <CGAL/Simplicial_complex_d/internal/Union_find.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

struct Repair_settings
{
  // The manifold has no boundary: regions at the sample's boundary (with a
  // truncated star) are repaired too, and regions may be retriangulated.
  bool closed_manifold = false;
  const std::vector<char>* truncated = nullptr;  // stars with cells left out (nullptr: none)
};

class Star_repair
{
public:
  // `go_on` stops the repair (cancellation); `may_retriangulate`, if set, the
  // retriangulations (a time limit); `settings` say where it may close holes.
  Star_repair(const Simplicial_complex_d::Point_cloud_d& points, std::vector<std::vector<std::uint32_t>>& stars, int k,
              std::function<bool()> go_on, std::function<bool()> may_retriangulate, Repair_settings settings)
    : points_(points), stars_(stars), k_(k), width_(std::size_t(k) + 1), go_on_(std::move(go_on)),
      may_retriangulate_(std::move(may_retriangulate)), settings_(settings)
  {}

  // Repairs the regions of the inconsistent simplices `inconsistent` (flat),
  // one after the other, from the one with the smallest vertex.
  Repair_outcome run(const std::vector<std::uint32_t>& inconsistent)
  {
    Repair_outcome outcome;
    const std::vector<std::vector<std::uint32_t>> regions = inconsistent_regions(inconsistent, width_, points_.size());
    std::vector<char> handled(points_.size(), 0);
    for(const std::vector<std::uint32_t>& seed : regions) {
      if(std::all_of(seed.begin(), seed.end(), [&](std::uint32_t v) { return handled[v] != 0; })) continue;
      if(go_on_ && !go_on_()) {
        ++outcome.untried_regions;
        continue;
      }
      ++outcome.regions;
      std::vector<std::uint32_t> touched;
      if(repair(seed, outcome, touched)) ++outcome.repaired_regions;
      for(std::uint32_t v : touched) handled[v] = 1;
    }
    return outcome;
  }

private:
  // Fillings found on SO(3), the flat 3-torus and the bunny took at most 300
  // search nodes; a hole that needs more is rarely filled at all.
  static constexpr std::size_t node_limit = 2000;
  static constexpr std::size_t max_hole_vertices = 2000;
  // The bunny's ears are retriangulated as a hole of about 310 points; the
  // search's nodes cost more with the links checked, so larger holes are not tried.
  static constexpr std::size_t max_retriangulated_vertices = 1000;
  static constexpr int widenings = 2;

  Simplex_key simplex_at(const std::vector<std::uint32_t>& flat, std::size_t i) const
  {
    return Simplex_key(flat.begin() + std::ptrdiff_t(i), flat.begin() + std::ptrdiff_t(i + width_));
  }

  // Stars (of its vertices) that have s.
  std::size_t votes(const Simplex_key& s) const
  {
    std::size_t n = 0;
    for(std::uint32_t v : s) n += flat_contains(stars_[v], s.data(), width_) ? 1 : 0;
    return n;
  }

  // Tries the region of `seed` with star candidates, then new ones, then
  // widened, then retriangulated; on success, rewrites the stars of the hole's vertices.
  bool repair(const std::vector<std::uint32_t>& seed, Repair_outcome& outcome, std::vector<std::uint32_t>& touched)
  {
    const int retriangulation = widenings + 2;
    for(int level = 0; level <= retriangulation; ++level) {
      const bool last = level == retriangulation;
      if(go_on_ && !go_on_()) break;
      if(last && may_retriangulate_ && !may_retriangulate_()) break;
      std::set<std::uint32_t> vertices(seed.begin(), seed.end());
      std::set<Simplex_key> removed;
      Hole hole;
      if(!cut_out(vertices, removed, level < 2 || last ? 0 : level - 1, last, hole)) {
        if(last) break;
        level = retriangulation - 1;  // too large to widen: the retriangulation may still do
        continue;
      }
      if(level == 0) {
        touched = hole.vertices;
        if(!settings_.closed_manifold && at_sample_boundary(hole)) {
          ++outcome.boundary_regions;
          return false;
        }
      }
      if(last && !settings_.closed_manifold) break;
      std::vector<Simplex_key> from_stars(removed.begin(), removed.end());
      if(last) {
        hole.candidates = by_circumradius(from_stars);
        std::vector<Simplex_key> made = delaunay_candidates(hole, removed);
        hole.candidates.insert(hole.candidates.end(), made.begin(), made.end());
      } else {
        hole.candidates = by_preference(from_stars);
        if(level >= 1) {
          std::vector<Simplex_key> made = new_candidates(hole, removed);
          hole.candidates.insert(hole.candidates.end(), made.begin(), made.end());
        }
      }
      Hole_filling_options options;
      options.check_links_on_choice = options.allow_uncovered_vertices = last;
      // Asked at every node and open face: one filling of a large hole (k = 4) can take minutes.
      options.go_on = go_on_;
      if(last) options.go_on = [this] { return (!go_on_ || go_on_()) && (!may_retriangulate_ || may_retriangulate_()); };
      Hole_filler filler(hole, node_limit, options);
      if(!filler.solve()) continue;
      std::vector<Simplex_key> chosen;
      for(std::size_t c : filler.chosen()) chosen.push_back(hole.candidates[c]);
      if(!is_planar_filling(chosen, k_)) {
        ++outcome.refused_fillings;
        continue;
      }
      if(last) {
        cover_left_out_vertices(hole, chosen, outcome);
        ++outcome.retriangulated_regions;
      }
      apply(hole, chosen, removed, outcome);
      touched.insert(touched.end(), hole.vertices.begin(), hole.vertices.end());
      return true;
    }
    return false;
  }

  // The hole around `vertices`: the simplices of their stars that are
  // inconsistent, or in `rings` rings around them, are removed, and the
  // vertices grow until every open face and every removed simplex has all
  // its vertices in the hole. With `drop_pinched`, so do the kept simplices
  // of a hole vertex where they form several parts (a pinch: at most one
  // part can be right). False when the hole grows too large.
  bool cut_out(std::set<std::uint32_t>& vertices, std::set<Simplex_key>& removed, int rings, bool drop_pinched,
               Hole& hole) const
  {
    for(int r = 0; r < rings; ++r) {
      std::vector<std::uint32_t> ring(vertices.begin(), vertices.end());
      for(std::uint32_t v : ring)
        for(std::size_t i = 0; i < stars_[v].size(); i += width_) {
          Simplex_key s = simplex_at(stars_[v], i);
          removed.insert(s);
          vertices.insert(s.begin(), s.end());
        }
    }
    std::set<Simplex_key> kept;
    for(bool grew = true; grew;) {
      grew = false;
      if(vertices.size() > (drop_pinched ? max_retriangulated_vertices : max_hole_vertices)) return false;
      kept.clear();
      for(std::uint32_t v : vertices)
        for(std::size_t i = 0; i < stars_[v].size(); i += width_) {
          Simplex_key s = simplex_at(stars_[v], i);
          if(removed.count(s)) continue;
          if(votes(s) == width_) {
            kept.insert(s);
            continue;
          }
          removed.insert(s);
          for(std::uint32_t w : s) grew |= vertices.insert(w).second;
        }
      if(drop_pinched) {  // before the open faces, which it changes
        const std::vector<Simplex_key> pinched = kept_at_pinched_vertices(kept, vertices);
        for(const Simplex_key& s : pinched) {
          kept.erase(s);
          removed.insert(s);
          vertices.insert(s.begin(), s.end());
        }
        if(!pinched.empty()) {
          grew = true;
          continue;
        }
      }
      // Open faces of the kept simplices (a face with a vertex in the hole:
      // all the simplices on it were seen); their vertices join the hole.
      std::map<Simplex_key, int> degree;
      for(const Simplex_key& s : kept)
        for(const Simplex_key& f : facets_of(s))
          if(std::any_of(f.begin(), f.end(), [&](std::uint32_t w) { return vertices.count(w) != 0; })) ++degree[f];
      hole.open_faces.clear();
      for(const auto& f : degree)
        if(f.second == 1) {
          hole.open_faces.push_back(f.first);
          for(std::uint32_t w : f.first) grew |= vertices.insert(w).second;
        }
    }
    hole.k = k_;
    hole.vertices.assign(vertices.begin(), vertices.end());
    hole.kept.assign(kept.begin(), kept.end());
    return true;
  }

  // The kept simplices at the vertices of the hole whose kept simplices form
  // several parts, connected through the ridges of the vertex's link.
  std::vector<Simplex_key> kept_at_pinched_vertices(const std::set<Simplex_key>& kept,
                                                    const std::set<std::uint32_t>& vertices) const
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

  std::vector<Simplex_key> by_circumradius(const std::vector<Simplex_key>& candidates) const
  {
    std::vector<std::pair<double, Simplex_key>> key;
    for(const Simplex_key& s : candidates) key.emplace_back(circumradius(s), s);
    std::sort(key.begin(), key.end());
    std::vector<Simplex_key> sorted;
    for(auto& e : key) sorted.push_back(std::move(e.second));
    return sorted;
  }

  // The local Delaunay faces of the hole's points and its kept simplices'
  // points, with all vertices in the hole, not kept or known; smallest circumradius first.
  std::vector<Simplex_key> delaunay_candidates(const Hole& hole, const std::set<Simplex_key>& known) const
  {
    std::set<std::uint32_t> around(hole.vertices.begin(), hole.vertices.end());
    for(const Simplex_key& s : hole.kept) around.insert(s.begin(), s.end());
    const std::set<Simplex_key> kept(hole.kept.begin(), hole.kept.end());
    std::vector<Simplex_key> faces;
    for(Simplex_key& f : local_delaunay_faces(points_, std::vector<std::uint32_t>(around.begin(), around.end()), k_, hole.vertices))
      if(!kept.count(f) && !known.count(f)) faces.push_back(std::move(f));
    return by_circumradius(faces);
  }

  // Whether a vertex of the hole has a truncated star (the hole reaches the
  // boundary of the sample).
  bool at_sample_boundary(const Hole& hole) const
  {
    if(!settings_.truncated) return false;
    return std::any_of(hole.vertices.begin(), hole.vertices.end(),
                       [&](std::uint32_t v) { return (*settings_.truncated)[v] != 0; });
  }

  // A hole vertex the filling leaves out goes into the chosen simplex it
  // projects into (the nearest centroid among them), which it subdivides
  // (the complex stays a manifold); with none, it stays out and is counted.
  void cover_left_out_vertices(const Hole& hole, std::vector<Simplex_key>& chosen, Repair_outcome& outcome) const
  {
    std::set<std::uint32_t> covered;
    for(const Simplex_key& s : hole.kept) covered.insert(s.begin(), s.end());
    for(const Simplex_key& s : chosen) covered.insert(s.begin(), s.end());
    const std::size_t D = points_.dimension();
    for(std::uint32_t v : hole.vertices) {
      if(covered.count(v)) continue;
      double nearest = std::numeric_limits<double>::infinity();
      std::size_t at = 0;
      for(std::size_t i = 0; i < chosen.size(); ++i) {
        if(!projects_into(v, chosen[i])) continue;
        double d2 = 0;
        for(std::size_t c = 0; c < D; ++c) {
          double m = 0;
          for(std::uint32_t w : chosen[i]) m += points_.coordinate(w, c);
          m = m / double(width_) - points_.coordinate(v, c);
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

  // Candidates from the stars: the most votes first, then the smallest circumradius.
  std::vector<Simplex_key> by_preference(std::vector<Simplex_key> candidates) const
  {
    std::vector<std::pair<std::pair<long, double>, std::size_t>> key;
    for(std::size_t i = 0; i < candidates.size(); ++i)
      key.push_back({{-long(votes(candidates[i])), circumradius(candidates[i])}, i});
    std::sort(key.begin(), key.end());
    std::vector<Simplex_key> sorted;
    for(const auto& e : key) sorted.push_back(candidates[e.second]);
    return sorted;
  }

  double circumradius(const Simplex_key& s) const
  {
    return Simplicial_complex_d::simplex_shape(points_, s.begin(), s.end()).circumradius;
  }

  // New simplices: each open face with each of the hole vertices nearest
  // to its centroid, smallest circumradius first.
  std::vector<Simplex_key> new_candidates(const Hole& hole, const std::set<Simplex_key>& known) const
  {
    const std::set<Simplex_key> kept(hole.kept.begin(), hole.kept.end());
    const std::size_t D = points_.dimension(), apexes = 4 * width_;
    std::vector<std::pair<double, Simplex_key>> made;
    std::set<Simplex_key> seen;
    for(const Simplex_key& face : hole.open_faces) {
      std::vector<double> centroid(D, 0.);
      for(std::uint32_t v : face)
        for(std::size_t c = 0; c < D; ++c) centroid[c] += points_.coordinate(v, c) / double(face.size());
      std::vector<std::pair<double, std::uint32_t>> near;
      for(std::uint32_t w : hole.vertices) {
        if(std::binary_search(face.begin(), face.end(), w)) continue;
        double d2 = 0;
        for(std::size_t c = 0; c < D; ++c) d2 += (points_.coordinate(w, c) - centroid[c]) * (points_.coordinate(w, c) - centroid[c]);
        near.emplace_back(d2, w);
      }
      const std::size_t m = (std::min)(apexes, near.size());
      std::partial_sort(near.begin(), near.begin() + std::ptrdiff_t(m), near.end());
      for(std::size_t a = 0; a < m; ++a) {
        Simplex_key s = face;
        s.insert(std::upper_bound(s.begin(), s.end(), near[a].second), near[a].second);
        if(kept.count(s) || known.count(s) || !seen.insert(s).second) continue;
        const double r = circumradius(s);
        if(r < std::numeric_limits<double>::infinity()) made.emplace_back(r, s);
      }
    }
    std::sort(made.begin(), made.end());
    std::vector<Simplex_key> result;
    for(auto& e : made) result.push_back(std::move(e.second));
    return result;
  }

  void apply(const Hole& hole, const std::vector<Simplex_key>& chosen, const std::set<Simplex_key>& removed,
             Repair_outcome& outcome)
  {
    for(const Simplex_key& s : chosen) outcome.added_simplices += removed.count(s) ? 0 : 1;
    const std::set<Simplex_key> chosen_set(chosen.begin(), chosen.end());
    for(const Simplex_key& s : removed) outcome.removed_simplices += chosen_set.count(s) ? 0 : 1;
    for(std::uint32_t v : hole.vertices) stars_[v].clear();
    auto add = [&](const Simplex_key& s) {
      for(std::uint32_t v : s)
        if(std::binary_search(hole.vertices.begin(), hole.vertices.end(), v)) stars_[v].insert(stars_[v].end(), s.begin(), s.end());
    };
    for(const Simplex_key& s : hole.kept) add(s);
    for(const Simplex_key& s : chosen) add(s);
    for(std::uint32_t v : hole.vertices) sort_flat_simplices(stars_[v], width_);
  }

  // Whether v's orthogonal projection onto the affine hull of s lies in s
  // (all barycentric coordinates at least -1e-9).
  bool projects_into(std::uint32_t v, const Simplex_key& s) const
  {
    const Eigen::Map<const Eigen::VectorXd> x(points_.point(v), Eigen::Index(points_.dimension()));
    return project_onto_simplex(points_, s.data(), s.size(), x).inside(1e-9);
  }

  const Simplicial_complex_d::Point_cloud_d& points_;
  std::vector<std::vector<std::uint32_t>>& stars_;
  int k_;
  std::size_t width_;
  std::function<bool()> go_on_, may_retriangulate_;
  Repair_settings settings_;
};

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_REPAIR_H
