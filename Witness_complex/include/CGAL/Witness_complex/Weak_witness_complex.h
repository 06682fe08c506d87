// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_WEAK_WITNESS_COMPLEX_H
#define CGAL_WITNESS_COMPLEX_WEAK_WITNESS_COMPLEX_H

#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/internal/Witnessed_simplices.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {

namespace internal {

// Lists of `list_size` landmarks witness simplices of at most that many vertices.
inline void check_list_size(const char* what, int max_dimension, std::size_t list_size)
{
  if(max_dimension < 0 || std::size_t(max_dimension) >= list_size)
    throw std::invalid_argument(std::string(what) + " of dimension " + std::to_string(max_dimension) +
                                " needs lists of at least " + std::to_string(max_dimension + 1) +
                                " landmarks, they have " + std::to_string(list_size));
}

} // namespace internal

/*!
\ingroup PkgWitnessComplexRef

The weak witness complex of de Silva and Carlsson, up to dimension
`max_dimension`: the largest complex over the landmarks all of whose faces
are weakly witnessed. A witness `w` weakly witnesses a simplex `s` when every
vertex of `s` is at least as close to `w` as any other landmark, that is when
`s` is the set of the `|s|` landmarks nearest `w`. Ties between equally far
landmarks are broken by insertion order, so that each witness witnesses one
simplex of each size (the complex is then the one of slightly perturbed
distances). Vertices are the landmarks' point indices.

\pre `table.list_size() > max_dimension`.
\throws std::invalid_argument when the lists are too short for `max_dimension`.
*/
template <class Metric>
Simplicial_complex_d::Abstract_simplicial_complex weak_witness_complex(const Nearest_landmark_table<Metric>& table,
                                                                       int max_dimension)
{
  internal::check_list_size("a weak witness complex", max_dimension, table.list_size());
  using Vertex = Simplicial_complex_d::Vertex_id;
  internal::Witnessed_simplices witnessed;
  std::vector<Vertex> prefix, sorted;
  // A witness witnesses the sets of its 1, 2, ..., d + 1 nearest landmarks.
  for(std::size_t w = 0; w < table.number_of_witnesses(); ++w) {
    const std::vector<Landmark_distance>& list = table.nearest(w);
    prefix.clear();
    for(std::size_t j = 0; j < list.size() && j <= std::size_t(max_dimension); ++j) {
      prefix.push_back(Vertex(table.landmarks()[list[j].landmark]));
      sorted = prefix;
      std::sort(sorted.begin(), sorted.end());
      witnessed.number(sorted.data(), j + 1, 1.);
    }
  }
  return witnessed.complex_of(witnessed.largest_complex([](double) { return true; }));
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_WEAK_WITNESS_COMPLEX_H
