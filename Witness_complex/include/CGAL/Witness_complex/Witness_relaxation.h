// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_WITNESS_RELAXATION_H
#define CGAL_WITNESS_COMPLEX_WITNESS_RELAXATION_H

#include <CGAL/Witness_complex/Nearest_landmarks.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef

How a witness `w` witnesses a simplex `s` of landmarks with relaxation `r`:
every vertex `l` of `s` satisfies `f(d(w, l)) <= f(d_ref) + r`, where `f` is
the identity or the square (`Relaxation_measure`) and the reference distance
`d_ref` depends on the condition. The smallest such `r` is the value of `s`
at `w`; the value of `s` in a witness filtration is the smallest value over
the witnesses, raised to the values of its faces.
*/
enum class Witness_condition
{
  /// de Silva and Carlsson's weak witness, relaxed as in GUDHI's relaxed
  /// witness complex: `d_ref` is the distance to the nearest landmark not in
  /// `s`. With `r = 0` it is the weak witness complex.
  weak,
  /// Guibas and Oudot's nu-witness: `d_ref` is the distance to the `|s|`-th
  /// nearest landmark. It witnesses more than `weak` for the same `r`, and is
  /// the weak witness complex at `r = 0` as well.
  guibas_oudot,
  /// Strong witness: `d_ref` is the distance to the nearest landmark. At
  /// `r = 0` it gives the vertices only.
  strong
};

/*!
\ingroup PkgWitnessComplexRef
What a relaxation adds to: distances (nu, additive) or squared distances
(alpha^2, as GUDHI's filtration values).
*/
enum class Relaxation_measure
{
  /// `d(w, l) <= d_ref + r`.
  distance,
  /// `d(w, l)^2 <= d_ref^2 + r`.
  squared_distance
};

/// The name used in reports and on command lines: `weak`, `guibas-oudot` or `strong`.
inline const char* condition_name(Witness_condition c)
{
  switch(c) {
  case Witness_condition::weak: return "weak";
  case Witness_condition::guibas_oudot: return "guibas-oudot";
  default: return "strong";
  }
}

namespace internal {

inline double measured(double d, Relaxation_measure m) { return m == Relaxation_measure::squared_distance ? d * d : d; }

inline void check_relaxation(double max_value)
{
  if(!(max_value >= 0)) throw std::invalid_argument("the relaxation must be at least 0, got " + std::to_string(max_value));
}

// The simplices witness `list` (sorted nearest landmarks, landmark positions
// mapped to vertex ids by `vertex_of`) witnesses with value at most
// `max_value`, of at most `max_dimension + 1` vertices: `out(size, sorted
// vertices, value)`. A list must hold every landmark that can qualify (all
// those within the bound of the largest size) and one more for `weak`, or
// all the landmarks; a shorter one truncates what its witness witnesses.
template <class VertexOf, class Output>
void for_each_witnessed(const std::vector<Landmark_distance>& list, const VertexOf& vertex_of, int max_dimension,
                        Witness_condition condition, Relaxation_measure measure, double max_value, Output out)
{
  const double infinity = std::numeric_limits<double>::infinity();
  const std::size_t top = (std::min)(std::size_t(max_dimension) + 1, list.size());
  std::vector<std::size_t> pick;
  std::vector<Simplicial_complex_d::Vertex_id> vertices;
  for(std::size_t s = 1; s <= top; ++s) {
    // The largest reference distance any s-subset can have bounds its vertices.
    const double widest = condition == Witness_condition::weak
                              ? (s < list.size() ? list[s].distance : infinity)
                              : condition == Witness_condition::guibas_oudot ? list[s - 1].distance : list[0].distance;
    const double limit = measured(widest, measure) + max_value;
    std::size_t candidates = 0;
    while(candidates < list.size() && measured(list[candidates].distance, measure) <= limit) ++candidates;
    if(candidates < s) break;  // strong: the s-th nearest is already too far
    pick.resize(s);
    for(std::size_t i = 0; i < s; ++i) pick[i] = i;
    for(;;) {
      double reference = widest;
      if(condition == Witness_condition::weak) {
        std::size_t first_out = 0;
        while(first_out < s && pick[first_out] == first_out) ++first_out;
        if(first_out < s) reference = list[first_out].distance;
      }
      const double far = list[pick[s - 1]].distance;
      const double value =
          reference == infinity ? 0. : (std::max)(0., measured(far, measure) - measured(reference, measure));
      if(value <= max_value) {
        vertices.clear();
        for(std::size_t i : pick) vertices.push_back(vertex_of(list[i].landmark));
        std::sort(vertices.begin(), vertices.end());
        out(s, vertices, value);
      }
      // Next s-subset of [0, candidates) in lexicographic order.
      std::size_t i = s;
      while(i > 0 && pick[i - 1] == candidates - s + i - 1) --i;
      if(i == 0) break;
      ++pick[i - 1];
      for(std::size_t t = i; t < s; ++t) pick[t] = pick[t - 1] + 1;
    }
  }
}

} // namespace internal

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_WITNESS_RELAXATION_H
