// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_VERTEX_LINKS_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_VERTEX_LINKS_H

#include <CGAL/Simplicial_complex_d/Simplex_handle.h>

#include <cstddef>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Witness_complex {
namespace internal {

// The links of the vertices of a set of triangles, kept such that every link
// is a disjoint union of paths or a single cycle: the triangles then form a
// surface whose edges have at most two triangles and whose vertices are
// regular once their paths have joined.
class Vertex_links
{
  using Vertex = Simplicial_complex_d::Vertex_id;
  struct Link
  {
    std::unordered_map<Vertex, std::vector<Vertex>> neighbors;  // at most two each
    std::size_t edges = 0;
  };

public:
  // Whether triangle abc can be added without breaking the rule at a, b or c.
  bool can_add(Vertex a, Vertex b, Vertex c) const
  {
    return can_add_at(a, b, c) && can_add_at(b, a, c) && can_add_at(c, a, b);
  }

  void add(Vertex a, Vertex b, Vertex c)
  {
    add_at(a, b, c);
    add_at(b, a, c);
    add_at(c, a, b);
  }

private:
  static std::size_t degree(const Link& l, Vertex v)
  {
    const auto it = l.neighbors.find(v);
    return it == l.neighbors.end() ? 0 : it->second.size();
  }

  // The number of edges of the path of `l` from its end `from` to its other
  // end, and whether that end is `to`.
  static std::size_t path_to(const Link& l, Vertex from, Vertex to, bool& reaches)
  {
    Vertex previous = from, current = l.neighbors.at(from).front();
    std::size_t length = 1;
    for(;;) {
      const std::vector<Vertex>& next = l.neighbors.at(current);
      if(next.size() == 1) break;
      const Vertex following = next[0] == previous ? next[1] : next[0];
      previous = current;
      current = following;
      ++length;
    }
    reaches = current == to;
    return length;
  }

  // Link edge bc at a.
  bool can_add_at(Vertex a, Vertex b, Vertex c) const
  {
    const auto it = links_.find(a);
    if(it == links_.end()) return true;
    const Link& l = it->second;
    const std::size_t db = degree(l, b), dc = degree(l, c);
    if(db >= 2 || dc >= 2) return false;  // an edge ab or ac with a third triangle
    const bool closed = l.edges > 0 && l.edges == l.neighbors.size();  // a cycle: all degrees 2
    if(closed) return false;
    if(db == 0 || dc == 0) return true;
    bool same_path = false;
    const std::size_t length = path_to(l, b, c, same_path);
    return !same_path || length == l.edges;  // close the path only if it is the whole link
  }

  void add_at(Vertex a, Vertex b, Vertex c)
  {
    Link& l = links_[a];
    l.neighbors[b].push_back(c);
    l.neighbors[c].push_back(b);
    ++l.edges;
  }

  std::unordered_map<Vertex, Link> links_;
};

} // namespace internal
} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_VERTEX_LINKS_H
