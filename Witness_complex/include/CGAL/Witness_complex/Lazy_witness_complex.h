// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_LAZY_WITNESS_COMPLEX_H
#define CGAL_WITNESS_COMPLEX_LAZY_WITNESS_COMPLEX_H

#include <CGAL/Witness_complex/Witness_filtration.h>
#include <CGAL/Witness_complex/internal/Witnessed_simplices.h>

#include <CGAL/Simplicial_complex_d/Filtration.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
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

/*!
\ingroup PkgWitnessComplexRef

The lazy witness filtration of de Silva and Carlsson up to dimension
`max_dimension`: an edge `[a, b]` enters at the smallest `R` such that some
witness `w` has `f(max(d(w, a), d(w, b))) <= f(m_nu(w)) + R`, where
`m_nu(w)` is the distance from `w` to its `nu`-th nearest landmark (`m_0 =
0`) and `f` the identity or the square (`measure`); every landmark is a
vertex at 0, and a larger simplex enters with its last edge (the flag
complex of the 1-skeleton). With `nu = 2` and `R = 0`, the 1-skeleton is
the weak witness complex's. Edges beyond `max_value` are left out.
\tparam Metric a model of `WitnessComplexTraits`.
\throws std::invalid_argument when `nu` is not 0, 1 or 2, `max_dimension < 0` or `max_value < 0`.
*/
template <class Metric>
Simplicial_complex_d::Filtration lazy_witness_filtration(const Metric& metric, const std::vector<std::size_t>& landmarks,
                                                         int max_dimension, int nu, double max_value,
                                                         Relaxation_measure measure = Relaxation_measure::distance)
{
  if(nu < 0 || nu > 2) throw std::invalid_argument("the lazy witness complex takes nu = 0, 1 or 2, got " + std::to_string(nu));
  if(max_dimension < 0) throw std::invalid_argument("max_dimension must be at least 0, got " + std::to_string(max_dimension));
  internal::check_relaxation(max_value);
  const std::size_t first = std::size_t((std::max)(nu, 2));
  const auto lists = internal::landmarks_within(metric, landmarks, first, [&](const std::vector<Landmark_distance>& list) {
    return internal::unmeasured(internal::measured(internal::lazy_reference(list, nu), measure) + max_value, measure);
  });
  internal::Witnessed_simplices edges;
  const double infinity = std::numeric_limits<double>::infinity();
  auto vertex_of = [&](std::uint32_t position) { return Simplicial_complex_d::Vertex_id(landmarks[position]); };
  for(const std::vector<Landmark_distance>& list : lists)
    internal::for_each_lazy_edge(list, vertex_of, nu, measure, max_value,
                                 [&](std::size_t, const Simplicial_complex_d::Vertex_id* e, double value) {
                                   double& smallest = edges.number(e, 2, infinity);
                                   smallest = (std::min)(smallest, value);
                                 });
  std::vector<Simplicial_complex_d::Vertex_id> vertices;
  for(std::size_t l : landmarks) vertices.push_back(Simplicial_complex_d::Vertex_id(l));
  return internal::flag_filtration(edges, vertices, max_dimension);
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_LAZY_WITNESS_COMPLEX_H
