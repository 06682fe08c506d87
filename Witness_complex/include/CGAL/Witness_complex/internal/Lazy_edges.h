// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The edges one witness gives in the lazy witness complex, and the flag
// filtration they span.

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_LAZY_EDGES_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_LAZY_EDGES_H

#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/Witness_relaxation.h>
#include <CGAL/Witness_complex/internal/Witnessed_positions.h>
#include <CGAL/Witness_complex/internal/Witnessed_simplices.h>

#include <CGAL/Simplicial_complex_d/Filtration.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Witness_complex {
namespace internal {

// The value of edges and vertices a witness gives in the lazy witness complex.
inline double lazy_reference(const std::vector<Landmark_distance>& list, int nu)
{
  return nu == 0 ? 0. : list[std::size_t(nu) - 1].distance;
}

// The edges witness `list` gives in the lazy witness complex with value at
// most `max_value`, as positions in the list: `out(2, increasing positions, value)`.
template <class Output>
void for_each_lazy_edge_positions(const std::vector<Landmark_distance>& list, int nu, Relaxation_measure measure,
                                  double max_value, Output out)
{
  if(list.size() < std::size_t(nu)) return;
  const double reference = measured(lazy_reference(list, nu), measure);
  std::uint32_t e[2];
  for(std::size_t b = 1; b < list.size(); ++b) {
    // Sorted by distance: b is the farther vertex of [a, b] for every a before it.
    const double value = (std::max)(0., measured(list[b].distance, measure) - reference);
    if(value > max_value) break;
    e[1] = std::uint32_t(b);
    for(e[0] = 0; e[0] < b; ++e[0]) out(2, e, value);
  }
}

// The same edges as `out(2, sorted vertices, value)`.
template <class VertexOf, class Output>
void for_each_lazy_edge(const std::vector<Landmark_distance>& list, const VertexOf& vertex_of, int nu,
                        Relaxation_measure measure, double max_value, Output out)
{
  for_each_lazy_edge_positions(list, nu, measure, max_value, as_sorted_vertices(list, vertex_of, out));
}

// The flag filtration of the edges (sorted pairs, by number) on the vertices
// `vertices` at value 0, up to `max_dimension`: a clique enters at its largest edge value.
inline Simplicial_complex_d::Filtration flag_filtration(const Witnessed_simplices& edges,
                                                        const std::vector<Simplicial_complex_d::Vertex_id>& vertices,
                                                        int max_dimension)
{
  using Vertex = Simplicial_complex_d::Vertex_id;
  Simplicial_complex_d::Filtration f;
  std::vector<Vertex> sorted(vertices);
  std::sort(sorted.begin(), sorted.end());
  for(Vertex v : sorted) f.insert({v}, 0.);
  if(edges.dimensions() < 2 || max_dimension < 1) return f;
  // Neighbors of higher id, sorted, with the edge values.
  std::vector<std::vector<std::pair<Vertex, double>>> up(sorted.empty() ? 0 : sorted.back() + 1);
  const auto& table = edges.table(1);
  for(std::size_t i = 0; i < table.size(); ++i) {
    const Vertex* e = table.vertices(Witnessed_simplices::Table::Index(i));
    up[e[0]].push_back({e[1], edges.number_at(1, i)});
  }
  for(auto& n : up) std::sort(n.begin(), n.end());
  std::vector<Vertex> clique;
  // Extends `clique` (of value `value`) by the common higher neighbors `candidates`.
  auto expand = [&](auto& self, const std::vector<std::pair<Vertex, double>>& candidates, double value) -> void {
    for(std::size_t c = 0; c < candidates.size(); ++c) {
      const Vertex v = candidates[c].first;
      const double with_v = (std::max)(value, candidates[c].second);
      clique.push_back(v);
      f.insert(clique, with_v);
      if(int(clique.size()) <= max_dimension) {
        // Common neighbors: higher than v, adjacent to v and to the clique.
        std::vector<std::pair<Vertex, double>> next;
        const auto& nv = up[v];
        std::size_t a = c + 1, b = 0;
        while(a < candidates.size() && b < nv.size()) {
          if(candidates[a].first < nv[b].first) ++a;
          else if(nv[b].first < candidates[a].first) ++b;
          else { next.push_back({nv[b].first, (std::max)(candidates[a].second, nv[b].second)}); ++a; ++b; }
        }
        if(!next.empty()) self(self, next, with_v);
      }
      clique.pop_back();
    }
  };
  for(Vertex v : sorted) {
    if(v >= up.size() || up[v].empty()) continue;
    clique.assign(1, v);
    expand(expand, up[v], 0.);
  }
  return f;
}

} // namespace internal

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_LAZY_EDGES_H
