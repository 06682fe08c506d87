// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Filling a hole of a k-dimensional complex: among candidate k-simplices, in
// order of preference, choose a set that closes every open (k-1)-face of the
// hole (a face of a single kept k-simplex, all of whose vertices are in the
// hole), puts no face in three k-simplices, and gives every vertex of the
// hole a link that is a (k-1)-sphere. A depth-first search, always on the
// open face with the fewest usable candidates, with a limit on its nodes.
// Two options for the hardest holes: a candidate is usable only if, once
// chosen, every link it touches can still close into a sphere; and vertices
// of the hole may be left out (the caller puts them back). A callback can
// stop the search (a time limit).

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_HOLE_FILLING_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_HOLE_FILLING_H

#include <CGAL/Simplicial_complex_d/internal/Union_find.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

using Simplex_key = std::vector<std::uint32_t>;  // sorted vertex ids

struct Hole
{
  int k = 0;
  std::vector<std::uint32_t> vertices;   // sorted: the vertices whose stars may change
  std::vector<Simplex_key> kept;         // the k-simplices that stay and have a vertex in the hole
  std::vector<Simplex_key> open_faces;   // faces of a single kept simplex, all vertices in the hole
  std::vector<Simplex_key> candidates;   // by decreasing preference, all vertices in the hole, none kept
};

// The faces of `s` without one of its vertices.
inline std::vector<Simplex_key> facets_of(const Simplex_key& s)
{
  std::vector<Simplex_key> facets;
  for(std::size_t j = 0; j < s.size(); ++j) {
    Simplex_key f;
    for(std::size_t t = 0; t < s.size(); ++t)
      if(t != j) f.push_back(s[t]);
    facets.push_back(f);
  }
  return facets;
}

struct Hole_filling_options
{
  bool check_links_on_choice = false;
  bool allow_uncovered_vertices = false;
  std::function<bool()> go_on;  // if set, the search stops when it says no
};

// For k = 2: whether the chosen triangles form planar surfaces (Euler
// characteristic 2 - b for each part with b boundary cycles): a filling
// with a handle or a cross-cap changes the topology and is refused. With
// `disks_only`, every part must be a disk (one boundary cycle): an annulus
// would join two rims, which may be two sheets the region spans (a handle
// made) as well as the two sides of a band around a tube.
inline bool is_planar_filling(const std::vector<Simplex_key>& chosen, int k, bool disks_only = false)
{
  if(k != 2 || chosen.empty()) return true;
  std::map<Simplex_key, int> edges;
  std::set<std::uint32_t> vertices;
  for(const Simplex_key& t : chosen) {
    vertices.insert(t.begin(), t.end());
    for(const Simplex_key& e : facets_of(t)) ++edges[e];
  }
  std::vector<std::uint32_t> ids(vertices.begin(), vertices.end());
  auto index = [&](std::uint32_t v) { return std::size_t(std::lower_bound(ids.begin(), ids.end(), v) - ids.begin()); };
  Simplicial_complex_d::internal::Union_find<std::size_t> parts(ids.size()), rims(ids.size());
  std::set<std::uint32_t> on_rim;
  std::size_t rim_edges = 0;
  for(const auto& e : edges) {
    parts.unite(index(e.first[0]), index(e.first[1]));
    if(e.second == 1) {
      rims.unite(index(e.first[0]), index(e.first[1]));
      on_rim.insert(e.first.begin(), e.first.end());
      ++rim_edges;
    }
  }
  std::set<std::size_t> part_roots, rim_roots;
  for(std::size_t i = 0; i < ids.size(); ++i) part_roots.insert(parts.root(i));
  for(std::uint32_t v : on_rim) rim_roots.insert(rims.root(index(v)));
  // Cycles of the rim graph: a pinched rim (a vertex on two cycles) counts them all.
  const long cycles = long(rim_edges) - long(on_rim.size()) + long(rim_roots.size());
  const long euler = long(ids.size()) - long(edges.size()) + long(chosen.size());
  const long components = long(part_roots.size());
  return euler == 2 * components - cycles && (!disks_only || cycles == components);
}

class Hole_filler
{
  struct Face
  {
    int degree = 0;                        // kept and chosen k-simplices on it
    std::vector<std::size_t> candidates;   // those that have it
  };

public:
  Hole_filler(const Hole& hole, std::size_t node_limit, Hole_filling_options options = {})
    : hole_(hole), options_(options), node_limit_(node_limit), chosen_(hole.candidates.size(), 0),
      links_close_(hole.candidates.size(), -1), facets_(hole.candidates.size())
  {
    for(const Simplex_key& s : hole.kept)
      for(const Simplex_key& f : facets_of(s))
        if(in_hole(f)) ++faces_[f].degree;
    for(std::size_t c = 0; c < hole.candidates.size(); ++c) {
      // A large hole's faces take seconds to gather (k = 4): go_on is asked on the way.
      if(c % 1024 == 1023 && stopped()) return;
      for(const Simplex_key& f : facets_of(hole.candidates[c])) {
        CGAL_assertion(in_hole(f));
        auto it = faces_.emplace(f, Face()).first;
        it->second.candidates.push_back(c);
        facets_[c].push_back(&*it);
      }
    }
    for(const auto& f : faces_)
      if(f.second.degree == 1) open_.insert(f.first);
    for(std::size_t i = 0; i < hole.kept.size(); ++i)
      for(std::uint32_t v : hole.kept[i]) kept_at_[v].push_back(i);
    for(std::size_t c = 0; c < hole.candidates.size(); ++c)
      for(std::uint32_t v : hole.candidates[c]) candidates_at_[v].push_back(c);
  }

  // Whether a filling was found within the node limit; then `chosen()` has it.
  bool solve()
  {
    if(nodes_ > node_limit_) return false;  // stopped while gathering the faces
    return search();
  }

  std::vector<std::size_t> chosen() const
  {
    std::vector<std::size_t> c;
    for(std::size_t i = 0; i < chosen_.size(); ++i)
      if(chosen_[i]) c.push_back(i);
    return c;
  }

  std::size_t nodes() const { return nodes_; }

private:
  bool in_hole(const Simplex_key& f) const
  {
    for(std::uint32_t v : f)
      if(!std::binary_search(hole_.vertices.begin(), hole_.vertices.end(), v)) return false;
    return true;
  }

  bool usable(std::size_t c)
  {
    if(chosen_[c]) return false;
    for(const auto* f : facets_[c])
      if(f->second.degree >= 2) return false;
    if(!options_.check_links_on_choice) return true;
    // Cached: only a choice at one of c's vertices changes the answer (see set_chosen()).
    if(links_close_[c] < 0) {
      set_chosen(c, true, false);
      links_close_[c] = links_can_close(c) ? 1 : 0;
      set_chosen(c, false, false);
    }
    return links_close_[c] == 1;
  }

  // Whether the links of c's vertices can still become spheres: a part of a
  // link with no open ridge can no longer grow, so it must be the whole link.
  bool links_can_close(std::size_t c) const
  {
    if(hole_.k < 2) return true;
    for(std::uint32_t v : hole_.candidates[c]) {
      std::vector<Simplex_key> link;
      auto add = [&](const Simplex_key& s) {
        Simplex_key l;
        for(std::uint32_t w : s)
          if(w != v) l.push_back(w);
        link.push_back(l);
      };
      auto kept = kept_at_.find(v);
      if(kept != kept_at_.end())
        for(std::size_t i : kept->second) add(hole_.kept[i]);
      for(std::size_t d : candidates_at_.at(v))
        if(chosen_[d]) add(hole_.candidates[d]);
      Simplicial_complex_d::internal::Union_find<std::size_t> parts(link.size());
      std::map<Simplex_key, std::pair<std::size_t, int>> ridges;  // owner, count
      for(std::size_t i = 0; i < link.size(); ++i)
        for(const Simplex_key& r : facets_of(link[i])) {
          auto e = ridges.emplace(r, std::make_pair(i, 0)).first;
          parts.unite(i, e->second.first);
          ++e->second.second;
        }
      std::map<std::size_t, bool> closed;
      for(std::size_t i = 0; i < link.size(); ++i) closed.emplace(parts.root(i), true);
      for(const auto& r : ridges)
        if(r.second.second == 1) closed[parts.root(r.second.first)] = false;
      const bool any_closed = std::any_of(closed.begin(), closed.end(), [](const auto& e) { return e.second; });
      if(any_closed && (closed.size() > 1 || !is_sphere(link))) return false;
    }
    return true;
  }

  // With `forget`, the cached answers of links_can_close() at c's vertices
  // are dropped (not for the trial choices of usable(), undone at once).
  void set_chosen(std::size_t c, bool on, bool forget = true)
  {
    chosen_[c] = on;
    if(forget && options_.check_links_on_choice)
      for(std::uint32_t v : hole_.candidates[c])
        for(std::size_t d : candidates_at_.at(v)) links_close_[d] = -1;
    for(auto* f : facets_[c]) {
      int& d = f->second.degree;
      d += on ? 1 : -1;
      if(d == 1) open_.insert(f->first);
      else open_.erase(f->first);
    }
  }

  // Whether go_on says stop; the search then unwinds as at the node limit.
  bool stopped()
  {
    if(!options_.go_on || options_.go_on()) return false;
    nodes_ = node_limit_ + 1;
    return true;
  }

  bool search()
  {
    if(++nodes_ > node_limit_ || stopped()) return false;
    if(open_.empty()) return links_are_spheres();
    // The open face with the fewest usable candidates (the first in key order on ties).
    std::vector<std::size_t> best;
    bool found = false;
    const std::vector<Simplex_key> open_now(open_.begin(), open_.end());  // usable() may touch open_
    for(const Simplex_key& f : open_now) {
      if(stopped()) return false;  // one node of a large hole can take long: asked at each face
      std::vector<std::size_t> usable_here;
      for(std::size_t c : faces_.at(f).candidates)
        if(usable(c)) usable_here.push_back(c);
      if(!found || usable_here.size() < best.size()) {
        best.swap(usable_here);
        found = true;
        if(best.empty()) return false;
      }
    }
    for(std::size_t c : best) {
      set_chosen(c, true);
      if(search()) return true;
      set_chosen(c, false);
      if(nodes_ > node_limit_) return false;
    }
    return false;
  }

  // Every vertex of the hole: a nonempty link, connected through its
  // (k-2)-faces, with the Euler characteristic of the (k-1)-sphere. Every
  // (k-2)-face of the link is then in exactly two of its simplices (no face
  // of the complex is open or in three k-simplices), so for k <= 3 the link
  // is a sphere.
  bool links_are_spheres() const
  {
    std::map<std::uint32_t, std::vector<Simplex_key>> links;
    auto add = [&](const Simplex_key& s) {
      for(std::uint32_t v : s)
        if(std::binary_search(hole_.vertices.begin(), hole_.vertices.end(), v)) {
          Simplex_key l;
          for(std::uint32_t w : s)
            if(w != v) l.push_back(w);
          links[v].push_back(l);
        }
    };
    for(const Simplex_key& s : hole_.kept) add(s);
    for(std::size_t c = 0; c < chosen_.size(); ++c)
      if(chosen_[c]) add(hole_.candidates[c]);
    if(links.size() != hole_.vertices.size() && !options_.allow_uncovered_vertices) return false;  // a vertex would leave the complex
    for(const auto& l : links)
      if(!is_sphere(l.second)) return false;
    return true;
  }

  bool is_sphere(const std::vector<Simplex_key>& link) const
  {
    Simplicial_complex_d::internal::Union_find<std::size_t> sets(link.size());  // connected through ridges
    std::map<Simplex_key, std::size_t> ridge_owner;
    std::set<Simplex_key> faces;  // all nonempty faces of the link, for the Euler characteristic
    for(std::size_t i = 0; i < link.size(); ++i) {
      const Simplex_key& s = link[i];
      for(const Simplex_key& r : facets_of(s)) {
        if(r.empty()) continue;
        sets.unite(i, ridge_owner.emplace(r, i).first->second);
      }
      const std::size_t m = s.size();
      for(std::uint32_t mask = 1; mask < (1u << m); ++mask) {
        Simplex_key f;
        for(std::size_t t = 0; t < m; ++t)
          if(mask & (1u << t)) f.push_back(s[t]);
        faces.insert(f);
      }
    }
    if(hole_.k >= 2)  // S^0 is two points, not connected
      for(std::size_t i = 0; i < link.size(); ++i)
        if(sets.root(i) != 0) return false;
    long euler = 0;
    for(const Simplex_key& f : faces) euler += (f.size() % 2 == 1) ? 1 : -1;
    const long sphere = (hole_.k - 1) % 2 == 0 ? 2 : 0;  // chi(S^(k-1))
    return euler == sphere;
  }

  const Hole& hole_;
  Hole_filling_options options_;
  std::size_t node_limit_, nodes_ = 0;
  std::vector<char> chosen_;
  std::vector<signed char> links_close_;  // links_can_close() of each candidate: -1 not known
  std::map<Simplex_key, Face> faces_;  // the faces with all their vertices in the hole
  std::vector<std::vector<std::pair<const Simplex_key, Face>*>> facets_;  // of each candidate
  std::set<Simplex_key> open_;         // faces in exactly one k-simplex
  std::map<std::uint32_t, std::vector<std::size_t>> kept_at_, candidates_at_;  // by vertex
};

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_HOLE_FILLING_H
