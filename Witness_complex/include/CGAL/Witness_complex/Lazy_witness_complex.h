// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_LAZY_WITNESS_COMPLEX_H
#define CGAL_WITNESS_COMPLEX_LAZY_WITNESS_COMPLEX_H

#include <CGAL/Witness_complex/Witness_filtration.h>
#include <CGAL/Witness_complex/internal/Lazy_edges.h>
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
