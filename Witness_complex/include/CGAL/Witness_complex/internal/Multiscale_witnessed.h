// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The parts of the multi-scale reconstruction (Multiscale_witness_reconstruction.h)
// that depend on the complex followed: what one witness gives at a
// relaxation, how far its landmarks matter, the list size, the checks of
// the settings, and a step's complex computed from scratch.

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_MULTISCALE_WITNESSED_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_MULTISCALE_WITNESSED_H

#include <CGAL/Witness_complex/Lazy_witness_complex.h>
#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/Witness_relaxation.h>
#include <CGAL/Witness_complex/internal/Witnessed_positions.h>
#include <CGAL/Witness_complex/internal/Multiscale_settings.h>
#include <CGAL/Witness_complex/internal/Witness_counts.h>
#include <CGAL/Witness_complex/internal/Witnessed_landmark_sets.h>
#include <CGAL/Witness_complex/internal/Witnessed_simplices.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {
namespace internal {

// Whether a schedule of growth `g` records the step with `m` landmarks, the last one recorded at `recorded_at`.
inline bool growth_due(double g, std::size_t m, std::size_t recorded_at)
{
  return g == 0 || double(m) >= double(recorded_at) * (1 + g);
}

// `o` with its relaxation resolved (`default_relaxation()` when negative).
inline Multiscale_settings resolved(Multiscale_settings o, int max_dimension)
{
  if(o.relaxation < 0) o.relaxation = default_relaxation(o.complex, max_dimension);
  return o;
}

// The simplices (or, for the lazy complex, the edges) one witness gives at
// relaxation `value`, as positions in its list: `out(size, increasing positions, value)`.
template <class Output>
void multiscale_witnessed(const std::vector<Landmark_distance>& list, int max_dimension, const Multiscale_settings& o,
                          double value, Output out)
{
  if(o.complex == Multiscale_complex::lazy) {
    for_each_lazy_edge_positions(list, o.lazy_nu, Relaxation_measure::distance, value, out);
    return;
  }
  const Witness_condition c = o.complex == Multiscale_complex::weak ? Witness_condition::guibas_oudot : Witness_condition::strong;
  for_each_witnessed_positions(list, max_dimension, c, Relaxation_measure::distance, value, out);
}

// How far a witness's landmarks matter at relaxation `value`: a landmark
// entering its list farther than this changes nothing it gives. A list not
// yet full holds all the landmarks: beyond the reference distances (the
// nearest for the strong complex, the `max_dimension + 1` nearest for the
// weak one), a landmark farther than the reach is in nothing it gives.
inline double multiscale_reach(const std::vector<Landmark_distance>& list, std::size_t list_size, int max_dimension,
                               const Multiscale_settings& o, double value)
{
  const double infinity = std::numeric_limits<double>::infinity();
  if(o.complex == Multiscale_complex::lazy)
    return list.size() < list_size ? infinity : lazy_reference(list, o.lazy_nu) + value;
  const std::size_t top = o.complex == Multiscale_complex::weak ? std::size_t(max_dimension) + 1 : 1;
  return list.size() < top ? infinity : list[top - 1].distance + value;
}

// The complex of the counted simplices: for the lazy complex, the flag
// complex of the counted edges on all landmarks.
inline Simplicial_complex_d::Abstract_simplicial_complex
multiscale_complex_of(const Witness_counts& counts, const std::vector<Simplicial_complex_d::Vertex_id>& landmarks,
                      int max_dimension, const Multiscale_settings& o)
{
  if(o.complex != Multiscale_complex::lazy) return counts.complex();
  Witnessed_simplices edges;
  for(const auto& e : counts.counted_edges()) edges.number(e.data(), 2, 0.);
  return flag_filtration(edges, landmarks, max_dimension).complex();
}

// The list size each kind needs: d + 2 for the weak and strong conditions,
// EXTRA more once relaxed (a relaxation of a fraction of the scale reaches
// a few landmarks beyond the d + 1 nearest).
inline std::size_t multiscale_list_size(int max_dimension, const Multiscale_settings& o)
{
  const std::size_t d = std::size_t(max_dimension), extra = 2;
  if(o.complex == Multiscale_complex::lazy) return o.relaxation > 0 ? d + 2 + extra : std::size_t((std::max)(o.lazy_nu, 2));
  return o.relaxation > 0 ? d + 2 + extra : d + 2;
}


// `o` resolved, after the checks of its settings against `max_dimension`
// and of the number of points `n`.
inline Multiscale_settings checked(const Multiscale_settings& given, int max_dimension, std::size_t n)
{
  const Multiscale_settings o = resolved(given, max_dimension);
  if(max_dimension < 1) throw std::invalid_argument("max_dimension must be at least 1, got " + std::to_string(max_dimension));
  if(!(o.growth >= 0)) throw std::invalid_argument("growth must be at least 0, got " + std::to_string(o.growth));
  check_relaxation(o.relaxation);
  if(o.complex == Multiscale_complex::strong && !(o.relaxation > 0))
    throw std::invalid_argument("the strong witness complex needs a relaxation above 0 (without one it has only vertices)");
  if(o.lazy_nu < 0 || o.lazy_nu > 2)
    throw std::invalid_argument("the lazy witness complex takes nu = 0, 1 or 2, got " + std::to_string(o.lazy_nu));
  if(!(o.finest_plateau_fraction > 0 && o.finest_plateau_fraction <= 1))
    throw std::invalid_argument("finest_plateau_fraction must be in (0, 1], got " + std::to_string(o.finest_plateau_fraction));
  if(o.few_landmarks > Witnessed_landmark_sets::max_landmarks)
    throw std::invalid_argument("few_landmarks goes up to " + std::to_string(Witnessed_landmark_sets::max_landmarks) +
                                ", got " + std::to_string(o.few_landmarks));
  if(n == 0) throw std::invalid_argument("multi-scale reconstruction needs at least one point");
  if(o.landmark_candidates == 0) throw std::invalid_argument("landmark_candidates must be at least 1, got 0");
  if(multiscale_list_size(max_dimension, o) > 32)
    throw std::invalid_argument("multi-scale reconstruction goes up to max_dimension 28, got " + std::to_string(max_dimension));
  return o;
}

// The complex the multi-scale reconstruction has after the landmarks
// `landmarks` (point indices, in their order of insertion), at relaxation
// `value`, computed from scratch from nearest-landmark lists of the size the
// reconstruction uses.
template <class Metric>
Simplicial_complex_d::Abstract_simplicial_complex
multiscale_complex_from_scratch(const Metric& metric, const std::vector<std::size_t>& landmarks, int max_dimension,
                                const Multiscale_settings& given_options, double value)
{
  const Multiscale_settings o = resolved(given_options, max_dimension);
  Nearest_landmark_table<Metric> table(metric, multiscale_list_size(max_dimension, o));
  for(std::size_t l : landmarks) table.insert(l);
  Witness_counts counts;
  auto vertex_of = [&](std::uint32_t position) { return Simplicial_complex_d::Vertex_id(landmarks[position]); };
  auto count = [&](std::size_t size, const Simplicial_complex_d::Vertex_id* s, double) { counts.add(size, counts.index(s, size), 1); };
  for(std::size_t w = 0; w < table.number_of_witnesses(); ++w)
    multiscale_witnessed(table.nearest(w), max_dimension, o, value, as_sorted_vertices(table.nearest(w), vertex_of, count));
  counts.update_complex();
  std::vector<Simplicial_complex_d::Vertex_id> vertices(landmarks.begin(), landmarks.end());
  return multiscale_complex_of(counts, vertices, max_dimension, o);
}

} // namespace internal
} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_MULTISCALE_WITNESSED_H
