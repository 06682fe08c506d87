// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_WEAK_WITNESS_COMPLEX_H
#define CGAL_WITNESS_COMPLEX_WEAK_WITNESS_COMPLEX_H

#include <CGAL/Witness_complex/Nearest_landmarks.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {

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
namespace internal {

// Lists of `list_size` landmarks witness simplices of at most that many vertices.
inline void check_list_size(const char* what, int max_dimension, std::size_t list_size)
{
  if(max_dimension < 0 || std::size_t(max_dimension) >= list_size)
    throw std::invalid_argument(std::string(what) + " of dimension " + std::to_string(max_dimension) +
                                " needs lists of at least " + std::to_string(max_dimension + 1) +
                                " landmarks, they have " + std::to_string(list_size));
}

// The largest complex whose simplices are all among the witnessed ones
// (`witnessed[j]`: sorted simplices of j + 1 vertices; sorted and made unique here).
inline Simplicial_complex_d::Abstract_simplicial_complex
complex_of_witnessed(std::vector<std::vector<std::vector<Simplicial_complex_d::Vertex_id>>>& witnessed)
{
  using Vertex = Simplicial_complex_d::Vertex_id;
  Simplicial_complex_d::Abstract_simplicial_complex complex;
  std::vector<Vertex> facet;
  for(std::size_t j = 0; j < witnessed.size(); ++j) {
    std::vector<std::vector<Vertex>>& level = witnessed[j];
    std::sort(level.begin(), level.end());
    level.erase(std::unique(level.begin(), level.end()), level.end());
    for(const std::vector<Vertex>& s : level) {
      bool faces_in = true;
      for(std::size_t drop = 0; drop < s.size() && faces_in && j > 0; ++drop) {
        facet.assign(s.begin(), s.end());
        facet.erase(facet.begin() + std::ptrdiff_t(drop));
        faces_in = bool(complex.find_sorted(facet.data(), int(j) - 1));
      }
      if(faces_in) complex.insert(s);
    }
  }
  return complex;
}

// The simplices a witness witnesses: the sets of its 1, 2, ..., d + 1 nearest
// landmarks, as sorted point indices.
template <class Output>
void witnessed_prefixes(const std::vector<Landmark_distance>& list, const std::vector<std::size_t>& landmarks,
                        int max_dimension, Output out)
{
  std::vector<Simplicial_complex_d::Vertex_id> prefix;
  for(std::size_t j = 0; j < list.size() && j <= std::size_t(max_dimension); ++j) {
    prefix.push_back(Simplicial_complex_d::Vertex_id(landmarks[list[j].landmark]));
    std::vector<Simplicial_complex_d::Vertex_id> s(prefix);
    std::sort(s.begin(), s.end());
    out(j, std::move(s));
  }
}

} // namespace internal

template <class Metric>
Simplicial_complex_d::Abstract_simplicial_complex weak_witness_complex(const Nearest_landmark_table<Metric>& table,
                                                                       int max_dimension)
{
  internal::check_list_size("a weak witness complex", max_dimension, table.list_size());
  using Vertex = Simplicial_complex_d::Vertex_id;
  // The witnessed simplices: the prefixes of the lists, by size.
  std::vector<std::vector<std::vector<Vertex>>> witnessed(std::size_t(max_dimension) + 1);
  for(std::size_t w = 0; w < table.number_of_witnesses(); ++w)
    internal::witnessed_prefixes(table.nearest(w), table.landmarks(), max_dimension,
                                 [&](std::size_t j, std::vector<Vertex> s) { witnessed[j].push_back(std::move(s)); });
  return internal::complex_of_witnessed(witnessed);
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_WEAK_WITNESS_COMPLEX_H
