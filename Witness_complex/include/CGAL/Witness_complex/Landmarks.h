// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_LANDMARKS_H
#define CGAL_WITNESS_COMPLEX_LANDMARKS_H

#include <CGAL/Witness_complex/Nearest_landmarks.h>

#include <CGAL/Simplicial_complex_d/internal/Random_source.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef
Landmarks in the order they were chosen, with the scale of each step.
*/
struct Landmark_sequence
{
  /// The indices of the landmarks among the points, in order.
  std::vector<std::size_t> landmarks;
  /// `insertion_radii[i]`: the distance from landmark `i` to the landmarks
  /// before it (infinite for the first). For furthest-point sampling it is
  /// also the largest distance from any point to landmarks `0..i-1`, so the
  /// first `i` landmarks are an `insertion_radii[i]`-sample; it never grows.
  std::vector<double> insertion_radii;
};

/*!
\ingroup PkgWitnessComplexRef
Furthest-point sampling (Gonzalez): starting from point `first`, the next
landmark is always the point farthest from the landmarks so far (the
smallest index among equally far ones), until `max_landmarks` are chosen or
every point is within `min_radius` of a landmark. The first landmarks up to
any step with radius `r > min_radius` form an `r`-net: no two closer than
`r`, every point within `r` of one. Only distances are used; with the
triangle inequality, far cells are skipped (see `Nearest_landmark_table`),
otherwise it takes `n * landmarks` distance evaluations.
\tparam Metric a model of `WitnessComplexTraits`.
\throws std::invalid_argument when there are no points or `first` is not a point.
*/
template <class Metric>
Landmark_sequence furthest_point_sampling(const Metric& metric, std::size_t max_landmarks, std::size_t first = 0,
                                          double min_radius = 0)
{
  const std::size_t n = metric.number_of_points();
  if(n == 0) throw std::invalid_argument("furthest-point sampling needs at least one point");
  if(first >= n)
    throw std::invalid_argument("the first landmark " + std::to_string(first) + " is not a point (there are " +
                                std::to_string(n) + ")");
  Landmark_sequence s;
  max_landmarks = (std::min)(max_landmarks, n);
  if(max_landmarks == 0) return s;
  // The nearest-landmark table with one landmark a witness knows the farthest point.
  Nearest_landmark_table<Metric> table(metric, 1);
  std::size_t next = first;
  double radius = std::numeric_limits<double>::infinity();
  while(s.landmarks.size() < max_landmarks && radius > min_radius) {
    s.landmarks.push_back(next);
    s.insertion_radii.push_back(radius);
    table.insert(next);
    std::tie(next, radius) = table.farthest();
    if(radius <= 0) break;  // every point is a landmark, or a copy of one
  }
  return s;
}

/*!
\ingroup PkgWitnessComplexRef
`number` landmarks chosen uniformly at random without replacement among
`n` points, seeded (the same on every platform); their insertion radii are
those of the metric.
*/
template <class Metric>
Landmark_sequence random_landmarks(const Metric& metric, std::size_t number, std::uint64_t seed)
{
  const std::size_t n = metric.number_of_points();
  number = (std::min)(number, n);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  Simplicial_complex_d::internal::Random_source random(seed);
  for(std::size_t i = 0; i < number; ++i) {  // partial Fisher-Yates
    const std::size_t j = i + std::size_t(random.uniform() * double(n - i));
    std::swap(order[i], order[(std::min)(j, n - 1)]);
  }
  Landmark_sequence s;
  for(std::size_t i = 0; i < number; ++i) {
    double r = std::numeric_limits<double>::infinity();
    for(std::size_t j = 0; j < i; ++j) r = (std::min)(r, metric.distance(order[i], order[j]));
    s.landmarks.push_back(order[i]);
    s.insertion_radii.push_back(r);
  }
  return s;
}

/*!
\ingroup PkgWitnessComplexRef
An `epsilon`-net of landmarks (epsilon-sparse epsilon-sample): furthest-point
sampling until every point is within `epsilon` of a landmark.
\throws std::invalid_argument when `epsilon` is not positive.
*/
template <class Metric>
Landmark_sequence epsilon_net_landmarks(const Metric& metric, double epsilon, std::size_t first = 0)
{
  if(!(epsilon > 0)) throw std::invalid_argument("epsilon must be positive, got " + std::to_string(epsilon));
  return furthest_point_sampling(metric, metric.number_of_points(), first, epsilon);
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_LANDMARKS_H
