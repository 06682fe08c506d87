// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_WEIGHTED_WITNESS_FILTRATION_H
#define CGAL_WITNESS_COMPLEX_WEIGHTED_WITNESS_FILTRATION_H

#include <CGAL/Witness_complex/Witness_filtration.h>
#include <CGAL/Witness_complex/internal/Power_witnesses.h>

#include <CGAL/Simplicial_complex_d/Filtration.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {

namespace internal {

// The squared weights, checked: one per landmark, none negative.
inline std::vector<double> squared_weights(const std::vector<double>& weights, std::size_t landmarks)
{
  if(weights.size() != landmarks)
    throw std::invalid_argument("there must be one weight per landmark: " + std::to_string(weights.size()) + " weights for " +
                                std::to_string(landmarks) + " landmarks");
  std::vector<double> squared;
  for(double w : weights) {
    if(!(w >= 0)) throw std::invalid_argument("weights must be at least 0, got " + std::to_string(w));
    squared.push_back(w * w);
  }
  return squared;
}

} // namespace internal

/*!
\ingroup PkgWitnessComplexRef

The witness filtration of the weighted landmarks `landmarks` (point
indices) with weights `weights` (one per landmark, in the same order): a
witness ranks the landmarks by power distance `d(w, l)^2 - omega(l)^2` and
a simplex enters at the smallest relaxation on power distances (squared
units) at which it and all its faces are witnessed under `condition`, up
to dimension `max_dimension` and relaxation `max_value`. With zero weights
it is `witness_filtration()` in squared units. With the Guibas-Oudot
condition, the one of `weighted_witness_complex()`, its sublevel complex
at `nu` is `weighted_witness_complex_of(metric, landmarks, k, weights, parameters::relaxation(nu))`
for `max_dimension = k + 1`; the weak one (the default) orders the
triangles of a surface the way `weighted_witness_surface()` needs. Vertices
are the landmarks' point indices.

A witness's list holds every landmark whose power distance can take part,
found as for `nearest_landmark_lists()` with the bound widened by the
largest squared weight, so each witness costs as many distances as in the
unweighted filtration plus those the weights bring in.
\tparam Metric a model of `WitnessComplexTraits`.
\throws std::invalid_argument when `max_dimension < 0`, `max_value < 0`, a landmark is not a point, or the
weights are not one per landmark or some is negative.
*/
template <class Metric>
Simplicial_complex_d::Filtration
weighted_witness_filtration(const Metric& metric, const std::vector<std::size_t>& landmarks,
                            const std::vector<double>& weights, int max_dimension, double max_value,
                            Witness_condition condition = Witness_condition::weak)
{
  if(max_dimension < 0) throw std::invalid_argument("max_dimension must be at least 0, got " + std::to_string(max_dimension));
  internal::check_relaxation(max_value);
  const std::vector<double> squared = internal::squared_weights(weights, landmarks.size());
  const double heaviest = squared.empty() ? 0. : *std::max_element(squared.begin(), squared.end());
  const std::size_t first = std::size_t(max_dimension) + 2;
  const std::size_t widest = internal::widest_reference(condition, max_dimension);
  // The i-th smallest power distance is at most the i-th smallest squared
  // distance, so no landmark beyond this bound takes part. (The table of
  // nearest landmarks refuses a landmark that is not a point.)
  auto lists = internal::landmarks_within(metric, landmarks, first, [&](const std::vector<Landmark_distance>& list) {
    const double d = list[widest].distance;
    return std::sqrt(d * d + max_value + heaviest) * (1 + 1e-12);
  });
  for(std::vector<Landmark_distance>& list : lists) list = internal::ranked_by_power(list, squared);
  return internal::filtration_of_lists(lists, landmarks, max_dimension, condition, Relaxation_measure::distance, max_value);
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_WEIGHTED_WITNESS_FILTRATION_H
