// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_WITNESS_FILTRATION_H
#define CGAL_WITNESS_COMPLEX_WITNESS_FILTRATION_H

#include <CGAL/Witness_complex/Metric_spaces.h>
#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/Witness_relaxation.h>
#include <CGAL/Witness_complex/internal/Witnessed_positions.h>
#include <CGAL/Witness_complex/internal/Witnessed_simplices.h>

#include <CGAL/Simplicial_complex_d/Filtration.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Witness_complex {

namespace internal {

inline double unmeasured(double v, Relaxation_measure m)
{
  return m == Relaxation_measure::squared_distance ? std::sqrt((std::max)(v, 0.)) : v;
}

} // namespace internal

namespace internal {

// For every witness, its `first` nearest landmarks and all those within
// `limit(list of the first)`, sorted.
template <class Metric, class Limit>
std::vector<std::vector<Landmark_distance>> landmarks_within(const Metric& metric, const std::vector<std::size_t>& landmarks,
                                                             std::size_t first, const Limit& limit_of)
{
  Nearest_landmark_table<Metric> table(metric, first);
  for(std::size_t l : landmarks) table.insert(l);
  const bool triangle = internal::satisfies_triangle_inequality(metric);
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<std::vector<Landmark_distance>> lists(table.number_of_witnesses());
  std::vector<double> limit(lists.size(), -1);
  // How far from each landmark the witnesses of its cell may need landmarks.
  std::vector<double> cell_radius(landmarks.size(), -1);
  for(std::size_t w = 0; w < lists.size(); ++w) {
    lists[w] = table.nearest(w);
    if(lists[w].size() < first) continue;  // every landmark is there
    limit[w] = limit_of(lists[w]);
    if(lists[w].back().distance > limit[w]) continue;
    double& r = cell_radius[lists[w].front().landmark];
    r = (std::max)(r, triangle ? (limit[w] + lists[w].front().distance) * (1 + 1e-12) : infinity);
  }
  // The landmarks within that radius of each landmark, by distance.
  std::vector<std::vector<Landmark_distance>> around(landmarks.size());
  for(std::size_t c = 0; c < landmarks.size(); ++c) {
    if(cell_radius[c] < 0) continue;
    for(std::size_t l = 0; l < landmarks.size(); ++l) {
      const double d = metric.distance(landmarks[c], landmarks[l]);
      if(d <= cell_radius[c]) around[c].push_back({std::uint32_t(l), d});
    }
    std::sort(around[c].begin(), around[c].end());
  }
  for(std::size_t w = 0; w < lists.size(); ++w) {
    std::vector<Landmark_distance>& list = lists[w];
    if(limit[w] < 0 || list.back().distance > limit[w]) continue;
    const Landmark_distance nearest = list.front();
    for(const Landmark_distance& l : around[nearest.landmark]) {
      // d(w, l) >= d(l, nearest) - d(w, nearest): the rest are too far.
      if(triangle && l.distance > (limit[w] + nearest.distance) * (1 + 1e-12)) break;
      if(std::find_if(list.begin(), list.begin() + std::ptrdiff_t(first), [&](const Landmark_distance& e) {
           return e.landmark == l.landmark;
         }) != list.begin() + std::ptrdiff_t(first))
        continue;
      const double d = metric.distance(w, landmarks[l.landmark]);
      if(d <= limit[w]) list.push_back({l.landmark, d});
    }
    std::sort(list.begin() + std::ptrdiff_t(first), list.end());
  }
  return lists;
}

// The position, in a witness's sorted list, of the reference of the widest
// simplices up to `max_dimension` under `condition`: it bounds their vertices.
inline std::size_t widest_reference(Witness_condition condition, int max_dimension)
{
  const std::size_t first = std::size_t(max_dimension) + 2;
  return condition == Witness_condition::weak ? first - 1 : condition == Witness_condition::guibas_oudot ? first - 2 : 0;
}

// The filtration the witnesses with sorted landmark lists `lists` give: each
// simplex at the smallest value any witness gives it.
inline Simplicial_complex_d::Filtration filtration_of_lists(const std::vector<std::vector<Landmark_distance>>& lists,
                                                            const std::vector<std::size_t>& landmarks, int max_dimension,
                                                            Witness_condition condition, Relaxation_measure measure,
                                                            double max_value)
{
  Witnessed_simplices witnessed;
  const double infinity = std::numeric_limits<double>::infinity();
  auto vertex_of = [&](std::uint32_t position) { return Simplicial_complex_d::Vertex_id(landmarks[position]); };
  for(const std::vector<Landmark_distance>& list : lists)
    for_each_witnessed(list, vertex_of, max_dimension, condition, measure, max_value,
                       [&](std::size_t size, const Simplicial_complex_d::Vertex_id* s, double v) {
                         double& smallest = witnessed.number(s, size, infinity);
                         smallest = (std::min)(smallest, v);
                       });
  return witnessed.filtration();
}

} // namespace internal

/*!
\ingroup PkgWitnessComplexRef

For every witness, the landmarks (positions in `landmarks`) that can take
part in a simplex it witnesses with relaxation at most `max_value` up to
dimension `max_dimension`, sorted by distance: all landmarks within the
widest bound `condition` allows, and at least `max_dimension + 2` (the one
after a simplex's vertices is the reference of `weak`). The first entries
come from a `Nearest_landmark_table`; the rest, when the bound reaches
further, from the landmarks near the witness's nearest one, found with the
triangle inequality (all landmarks are tried without it).
\throws std::invalid_argument when `max_dimension < 0`, `max_value < 0` or a landmark is not a point.
*/
template <class Metric>
std::vector<std::vector<Landmark_distance>>
nearest_landmark_lists(const Metric& metric, const std::vector<std::size_t>& landmarks, int max_dimension,
                       double max_value, Witness_condition condition = Witness_condition::weak,
                       Relaxation_measure measure = Relaxation_measure::squared_distance)
{
  if(max_dimension < 0) throw std::invalid_argument("max_dimension must be at least 0, got " + std::to_string(max_dimension));
  internal::check_relaxation(max_value);
  const std::size_t first = std::size_t(max_dimension) + 2;
  const std::size_t widest = internal::widest_reference(condition, max_dimension);
  return internal::landmarks_within(metric, landmarks, first, [&](const std::vector<Landmark_distance>& list) {
    return internal::unmeasured(internal::measured(list[widest].distance, measure) + max_value, measure);
  });
}

/*!
\ingroup PkgWitnessComplexRef

The witness filtration of the points of `metric` with landmarks `landmarks`
(point indices), up to dimension `max_dimension` and relaxation
`max_value`: a simplex enters at the smallest relaxation at which it and all
its faces are witnessed (see `Witness_condition`). With the defaults it is
the relaxed witness complex of de Silva and Carlsson whose filtration values
are GUDHI's `alpha^2`. Vertices are the landmarks' point indices. The
complex at one relaxation is `sublevel_complex()` of the result.
\tparam Metric a model of `WitnessComplexTraits`.
\throws std::invalid_argument when `max_dimension < 0`, `max_value < 0` or a landmark is not a point.
*/
template <class Metric>
Simplicial_complex_d::Filtration witness_filtration(const Metric& metric, const std::vector<std::size_t>& landmarks,
                                                    int max_dimension, double max_value,
                                                    Witness_condition condition = Witness_condition::weak,
                                                    Relaxation_measure measure = Relaxation_measure::squared_distance)
{
  return internal::filtration_of_lists(nearest_landmark_lists(metric, landmarks, max_dimension, max_value, condition, measure),
                                       landmarks, max_dimension, condition, measure, max_value);
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_WITNESS_FILTRATION_H
