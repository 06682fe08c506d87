// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_WITNESS_SURFACE_H
#define CGAL_WITNESS_COMPLEX_WITNESS_SURFACE_H

#include <CGAL/Witness_complex/Weighted_witness_filtration.h>
#include <CGAL/Witness_complex/Witness_filtration.h>
#include <CGAL/Witness_complex/internal/Vertex_links.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>

#include <algorithm>
#include <array>
#include <set>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef
What `witness_surface()` returns.
*/
struct Witness_surface_result
{
  /// The surface: triangles with their edges and vertices (landmarks' point
  /// indices); a combinatorial 2-manifold, with boundary or not, unless some
  /// vertex's triangles never joined into one fan (`Simplicial_complex_d::manifold_report()` tells).
  Simplicial_complex_d::Abstract_simplicial_complex complex;
  /// Triangles of the witness filtration up to the relaxation given.
  std::size_t candidates = 0;
  /// Candidates left out: each would have given an edge a third triangle or
  /// a vertex a second fan.
  std::size_t refused = 0;
  /// Landmarks on no triangle of the surface (not in `complex`).
  std::size_t unused_landmarks = 0;
};

/*!
\ingroup PkgWitnessComplexRef

A surface (`k = 2`) extracted from a filtration of triangles on
`landmarks` (point indices): the triangles of `filtration` are taken in
the order they enter (by value, the thickest first among equals, then by
vertices), each kept when the triangles kept so far stay a surface: every
edge in at most two triangles, and around every vertex the triangles form
fans that may join into one but never close while another fan is there.
The filtration is `witness_filtration()` for `witness_surface()` and
`weighted_witness_filtration()` for `weighted_witness_surface()`; thickness
comes from the distances of `metric`. Simplices of other dimensions are
ignored.
\tparam Metric a model of `WitnessComplexTraits`.
*/
template <class Metric>
Witness_surface_result surface_from_filtration(const Metric& metric, const std::vector<std::size_t>& landmarks,
                                               const Simplicial_complex_d::Filtration& filtration)
{
  const Simplicial_complex_d::Abstract_simplicial_complex& all = filtration.complex();
  struct Candidate
  {
    double value, thickness;
    std::array<Simplicial_complex_d::Vertex_id, 3> vertices;
  };
  std::vector<Candidate> candidates;
  if(all.dimension() >= 2)
    for(Simplicial_complex_d::Simplex_handle s : all.simplices(2)) {
      const auto v = all.vertices(s);
      Candidate c{filtration.value(s), 0., {v[0], v[1], v[2]}};
      std::sort(c.vertices.begin(), c.vertices.end());
      c.thickness = Simplicial_complex_d::thickness_from_distances(
          2, [&](std::size_t a, std::size_t b) { return metric.distance(c.vertices[a], c.vertices[b]); });
      candidates.push_back(c);
    }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    if(x.value != y.value) return x.value < y.value;
    if(x.thickness != y.thickness) return x.thickness > y.thickness;
    return x.vertices < y.vertices;
  });
  Witness_surface_result result;
  result.candidates = candidates.size();
  internal::Vertex_links links;
  for(const Candidate& c : candidates) {
    const auto& [a, b, d] = c.vertices;
    if(!links.can_add(a, b, d)) {
      ++result.refused;
      continue;
    }
    links.add(a, b, d);
    result.complex.insert(std::vector<Simplicial_complex_d::Vertex_id>{a, b, d});
  }
  const std::size_t used = result.complex.dimension() >= 0 ? result.complex.number_of_simplices(0) : 0;
  result.unused_landmarks = std::set<std::size_t>(landmarks.begin(), landmarks.end()).size() - used;
  return result;
}

/*!
\ingroup PkgWitnessComplexRef

The surface `surface_from_filtration()` extracts from
`witness_filtration(metric, landmarks, 2, max_value)`.

On surfaces the weak witness complex is in the restricted Delaunay complex
and a relaxed one contains it (Guibas and Oudot) but also holds slivers,
thin tetrahedra whose four triangles are all witnessed. The order of
entry decides between them: the triangles of the restricted Delaunay
complex enter first, the diagonals of near-cocircular quadruples later,
when both sides of the quadruple are taken. The result is measured, not
proved: closed and bounded surfaces, orientable or not, with the plateau's
Betti numbers and boundary, at the landmarks of the multi-scale plateau
(see the manual); `Simplicial_complex_d::manifold_report()` of the result
says whether it is a manifold.

`max_value` is in the filtration's unit (squared distances); four times
the squared landmark spacing is enough (the triangles taken later are
refused). Only distances are used.
\tparam Metric a model of `WitnessComplexTraits`.
\throws std::invalid_argument when `max_value < 0` or a landmark is not a point.
*/
template <class Metric>
Witness_surface_result witness_surface(const Metric& metric, const std::vector<std::size_t>& landmarks, double max_value)
{
  return surface_from_filtration(metric, landmarks, witness_filtration(metric, landmarks, 2, max_value));
}

/*!
\ingroup PkgWitnessComplexRef

The surface `surface_from_filtration()` extracts from
`weighted_witness_filtration(metric, landmarks, weights, 2, max_value)`: the
weak condition on power distances, for weights given one per landmark
(those of `weighted_witness_complex()`, which remove slivers, or others).
`max_value` is on power distances (squared units). Measured at the
plateau's landmarks with the weights of `weighted_witness_complex()`, it
is right about as often as `witness_surface()`, and where that one fails
the weighted one is mostly right (see the manual).
\tparam Metric a model of `WitnessComplexTraits`.
\throws std::invalid_argument when `max_value < 0`, a landmark is not a point, or the weights are not
one per landmark or some is negative.
*/
template <class Metric>
Witness_surface_result weighted_witness_surface(const Metric& metric, const std::vector<std::size_t>& landmarks,
                                                const std::vector<double>& weights, double max_value)
{
  return surface_from_filtration(metric, landmarks, weighted_witness_filtration(metric, landmarks, weights, 2, max_value));
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_WITNESS_SURFACE_H
