// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_RELAXED_WITNESS_COMPLEX_H
#define CGAL_WITNESS_COMPLEX_RELAXED_WITNESS_COMPLEX_H

#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/Weak_witness_complex.h>
#include <CGAL/Witness_complex/Witness_relaxation.h>
#include <CGAL/Witness_complex/internal/Witnessed_positions.h>
#include <CGAL/Witness_complex/internal/Witnessed_simplices.h>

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
complex; it is the `Witness_condition::guibas_oudot` condition with the
`Relaxation_measure::distance`. The landmarks looked at are those of the nearest-landmark lists: a
list shorter than the relaxation needs (full, with its last landmark within
the bound) truncates what its witness witnesses, so lists should hold a few
more landmarks than `max_dimension + 1`.
\throws std::invalid_argument when `nu` is negative or the lists are shorter than `max_dimension + 1`.
*/
template <class Metric>
Simplicial_complex_d::Abstract_simplicial_complex
relaxed_witness_complex(const Nearest_landmark_table<Metric>& table, int max_dimension, double nu)
{
  internal::check_relaxation(nu);
  internal::check_list_size("a relaxed witness complex", max_dimension, table.list_size());
  internal::Witnessed_simplices witnessed;
  auto vertex_of = [&](std::uint32_t position) { return Simplicial_complex_d::Vertex_id(table.landmarks()[position]); };
  for(std::size_t w = 0; w < table.number_of_witnesses(); ++w)
    internal::for_each_witnessed(table.nearest(w), vertex_of, max_dimension, Witness_condition::guibas_oudot,
                                 Relaxation_measure::distance, nu,
                                 [&](std::size_t size, const Simplicial_complex_d::Vertex_id* s, double) {
                                   witnessed.number(s, size, 1.);
                                 });
  return witnessed.complex_of(witnessed.largest_complex([](double) { return true; }));
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_RELAXED_WITNESS_COMPLEX_H
