// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What one witness witnesses under a Witness_condition: the sets of positions
// in its list of nearest landmarks, enumerated depth-first, and the same as
// sorted vertex ids; the engine of the witness complexes and filtrations.

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_WITNESSED_POSITIONS_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_WITNESSED_POSITIONS_H

#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/Witness_relaxation.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {
namespace internal {

inline double measured(double d, Relaxation_measure m) { return m == Relaxation_measure::squared_distance ? d * d : d; }

inline void check_relaxation(double max_value)
{
  if(!(max_value >= 0)) throw std::invalid_argument("the relaxation must be at least 0, got " + std::to_string(max_value));
}

// The sets of positions in witness `list` (its sorted nearest landmarks)
// that it witnesses with value at most `max_value`, of at most
// `max_dimension + 1` landmarks: `out(size, increasing positions, value)`. A
// list must hold every landmark that can qualify (all those within the bound
// of the largest size) and one more for `weak`, or all the landmarks; a
// shorter one truncates what its witness witnesses. Depth-first over subsets
// of positions in increasing order; a branch stops once no superset can be
// within the relaxation.
template <class Output>
void for_each_witnessed_positions(const std::vector<Landmark_distance>& list, int max_dimension, Witness_condition condition,
                                  Relaxation_measure measure, double max_value, Output out)
{
  const double infinity = std::numeric_limits<double>::infinity();
  const std::size_t n = list.size(), top = (std::min)(std::size_t(max_dimension) + 1, n);
  if(top == 0) return;
  boost::container::small_vector<double, 32> phi(n);
  for(std::size_t i = 0; i < n; ++i) phi[i] = measured(list[i].distance, measure);
  // Guibas-Oudot: the reference of any size is at most that of the largest.
  const double widest_reference = condition == Witness_condition::strong ? phi[0] : phi[top - 1];
  boost::container::small_vector<std::uint32_t, 8> chosen;
  // `gap`: the first position not chosen (n while the chosen ones are 0, 1, ...).
  auto visit = [&](auto& self, std::size_t from, std::size_t gap) -> void {
    const std::size_t size = chosen.size() + 1;
    for(std::size_t p = from; p < n; ++p) {
      const std::size_t new_gap = gap < n ? gap : (p == chosen.size() ? n : chosen.size());
      double reference;
      if(condition == Witness_condition::weak) reference = new_gap < n ? phi[new_gap] : (size < n ? phi[size] : infinity);
      else if(condition == Witness_condition::guibas_oudot) reference = phi[size - 1];
      else reference = phi[0];
      const double value = reference == infinity ? 0. : (std::max)(0., phi[p] - reference);
      if(condition == Witness_condition::guibas_oudot) {
        if(phi[p] - widest_reference > max_value) break;  // nor any larger set
      } else if(value > max_value) {
        break;  // the reference stays, the farthest vertex only grows
      }
      chosen.push_back(std::uint32_t(p));
      if(value <= max_value) out(size, chosen.data(), value);
      if(size < top) self(self, p + 1, new_gap);
      chosen.pop_back();
    }
  };
  visit(visit, 0, n);
}

// `out(size, sorted vertices, value)` for an enumeration of positions in
// `list`, landmark positions mapped to vertex ids by `vertex_of`.
template <class VertexOf, class Output>
auto as_sorted_vertices(const std::vector<Landmark_distance>& list, const VertexOf& vertex_of, Output& out)
{
  return [&list, &vertex_of, &out](std::size_t size, const std::uint32_t* positions, double value) {
    boost::container::small_vector<Simplicial_complex_d::Vertex_id, 8> sorted(size);
    for(std::size_t i = 0; i < size; ++i) sorted[i] = vertex_of(list[positions[i]].landmark);
    std::sort(sorted.begin(), sorted.end());
    out(size, sorted.data(), value);
  };
}

// The simplices `for_each_witnessed_positions()` finds, as `out(size, sorted vertices, value)`.
template <class VertexOf, class Output>
void for_each_witnessed(const std::vector<Landmark_distance>& list, const VertexOf& vertex_of, int max_dimension,
                        Witness_condition condition, Relaxation_measure measure, double max_value, Output out)
{
  for_each_witnessed_positions(list, max_dimension, condition, measure, max_value, as_sorted_vertices(list, vertex_of, out));
}

} // namespace internal

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_WITNESSED_POSITIONS_H
