// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_RELAXED_WITNESS_COMPLEX_H
#define CGAL_WITNESS_COMPLEX_RELAXED_WITNESS_COMPLEX_H

#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/Weak_witness_complex.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef

The `nu`-relaxed witness complex up to dimension `max_dimension`: a witness
`w` witnesses every set of `j` landmarks all within `d_j(w) + nu` of `w`,
`d_j(w)` being the distance to its `j`-th nearest landmark; the complex is the
largest one whose faces are all witnessed. `nu = 0` gives the weak witness
complex. The landmarks looked at are those of the nearest-landmark lists: a
list shorter than the relaxation needs (full, with its last landmark within
the bound) truncates what its witness witnesses, so lists should hold a few
more landmarks than `max_dimension + 1`.
\throws std::invalid_argument when `nu` is negative or the lists are shorter than `max_dimension + 1`.
*/
template <class Metric>
Simplicial_complex_d::Abstract_simplicial_complex
relaxed_witness_complex(const Nearest_landmark_table<Metric>& table, int max_dimension, double nu)
{
  if(!(nu >= 0)) throw std::invalid_argument("the relaxation must be at least 0, got " + std::to_string(nu));
  internal::check_list_size("a relaxed witness complex", max_dimension, table.list_size());
  using Vertex = Simplicial_complex_d::Vertex_id;
  std::vector<std::vector<std::vector<Vertex>>> witnessed(std::size_t(max_dimension) + 1);
  std::vector<std::size_t> pick;
  for(std::size_t w = 0; w < table.number_of_witnesses(); ++w) {
    const std::vector<Landmark_distance>& list = table.nearest(w);
    for(std::size_t j = 1; j <= list.size() && j <= std::size_t(max_dimension) + 1; ++j) {
      const double bound = list[j - 1].distance + nu;
      std::size_t c = j;
      while(c < list.size() && list[c].distance <= bound) ++c;
      // All j-subsets of the c landmarks within the bound, in lexicographic order.
      pick.resize(j);
      for(std::size_t i = 0; i < j; ++i) pick[i] = i;
      for(;;) {
        std::vector<Vertex> s;
        for(std::size_t i : pick) s.push_back(Vertex(table.landmarks()[list[i].landmark]));
        std::sort(s.begin(), s.end());
        witnessed[j - 1].push_back(std::move(s));
        std::size_t i = j;
        while(i > 0 && pick[i - 1] == c - j + i - 1) --i;
        if(i == 0) break;
        ++pick[i - 1];
        for(std::size_t t = i; t < j; ++t) pick[t] = pick[t - 1] + 1;
      }
    }
  }
  return internal::complex_of_witnessed(witnessed);
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_RELAXED_WITNESS_COMPLEX_H
