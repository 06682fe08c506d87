// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_MULTISCALE_RECONSTRUCTION_H
#define CGAL_WITNESS_COMPLEX_MULTISCALE_RECONSTRUCTION_H

#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/Relaxed_witness_complex.h>
#include <CGAL/Witness_complex/Weak_witness_complex.h>

#include <CGAL/Simplicial_complex_d/Homology.h>

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef
One recorded step of the multi-scale reconstruction.
*/
struct Scale_step
{
  /// Landmarks so far.
  std::size_t landmarks = 0;
  /// Insertion radius of the last landmark: every point is within it of the
  /// landmarks before it (the scale of the step).
  double radius = 0;
  /// Simplices of the weak witness complex.
  std::size_t simplices = 0;
  /// Its Z/2 Betti numbers in dimensions 0 to `max_dimension - 1` (the
  /// simplices of the top dimension are there to fill the cycles below).
  std::vector<std::size_t> betti_numbers;
};

/*!
\ingroup PkgWitnessComplexRef
The longest run of recorded steps with the same Betti numbers, measured in
scale: `log(radius_from / radius_to)`.
*/
struct Betti_plateau
{
  /// Betti numbers on the plateau.
  std::vector<std::size_t> betti_numbers;
  /// First recorded step of the plateau (an index into `Multiscale_result::steps`).
  std::size_t first_step = 0;
  /// Last recorded step of the plateau.
  std::size_t last_step = 0;
  /// Landmarks at its first step.
  std::size_t landmarks_from = 0;
  /// Landmarks at its last step.
  std::size_t landmarks_to = 0;
  /// Insertion radius at its first step.
  double radius_from = 0;
  /// Insertion radius at its last step.
  double radius_to = 0;
  /// `log(radius_from / radius_to)`.
  double length = 0;
};

/*!
\ingroup PkgWitnessComplexRef
What `multiscale_weak_witness_reconstruction()` returns.
*/
struct Multiscale_result
{
  /// The recorded steps, by increasing number of landmarks.
  std::vector<Scale_step> steps;
  /// The longest plateau.
  Betti_plateau plateau;
  /// The weak witness complex at the last step of the plateau: the reconstruction.
  Simplicial_complex_d::Abstract_simplicial_complex complex;
};

/*!
\ingroup PkgWitnessComplexRef
The longest plateau of `steps` (at least two steps with finite radii; the
first step, of radius infinite, is skipped).
*/
inline Betti_plateau longest_plateau(const std::vector<Scale_step>& steps)
{
  Betti_plateau best;
  best.length = -1;
  std::size_t i = 0;
  while(i < steps.size() && !std::isfinite(steps[i].radius)) ++i;
  while(i < steps.size()) {
    std::size_t j = i;
    while(j + 1 < steps.size() && steps[j + 1].betti_numbers == steps[i].betti_numbers) ++j;
    const double length = std::log(steps[i].radius / steps[j].radius);
    if(length > best.length) {
      best.betti_numbers = steps[i].betti_numbers;
      best.first_step = i;
      best.last_step = j;
      best.landmarks_from = steps[i].landmarks;
      best.landmarks_to = steps[j].landmarks;
      best.radius_from = steps[i].radius;
      best.radius_to = steps[j].radius;
      best.length = length;
    }
    i = j + 1;
  }
  if(best.length < 0) best.length = 0;
  return best;
}

/*!
\ingroup PkgWitnessComplexRef

The multi-scale reconstruction of Guibas and Oudot: landmarks are inserted
one at a time by furthest-point sampling (from point 0), the witness complex
of dimension `max_dimension` is kept up to date, and its Z/2 Betti numbers in
dimensions 0 to `max_dimension - 1` are recorded: at every insertion when
`growth` is 0, otherwise each time the number of landmarks has grown by the
factor `1 + growth`. With `relaxation` 0 the complex is the weak witness
complex, and only the witnesses whose nearest landmarks change are looked at.
With `relaxation` rho > 0 it is the relaxed witness complex
(`relaxed_witness_complex()`) with `nu = rho` times the present insertion
radius, rebuilt from the nearest-landmark lists (of `3 (max_dimension + 1)`
landmarks) at each recorded step: on surfaces and above, the weak witness
complex keeps holes that a relaxation of a tenth of the scale fills. The
plateau is the longest run of equal Betti numbers in scale; its complex is
the reconstruction.
\tparam Metric a model of `WitnessComplexTraits`.
\throws std::invalid_argument when `max_dimension < 1`, `growth < 0` or `relaxation < 0`.
*/
template <class Metric>
Multiscale_result multiscale_weak_witness_reconstruction(const Metric& metric, std::size_t max_landmarks,
                                                         int max_dimension, double growth = 0, double relaxation = 0)
{
  if(max_dimension < 1) throw std::invalid_argument("max_dimension must be at least 1, got " + std::to_string(max_dimension));
  if(!(growth >= 0)) throw std::invalid_argument("growth must be at least 0, got " + std::to_string(growth));
  if(!(relaxation >= 0)) throw std::invalid_argument("the relaxation must be at least 0, got " + std::to_string(relaxation));
  using Vertex = Simplicial_complex_d::Vertex_id;
  const std::size_t n = metric.number_of_points();
  if(n == 0) throw std::invalid_argument("multi-scale reconstruction needs at least one point");
  max_landmarks = (std::min)(max_landmarks, n);
  const std::size_t list_size = (relaxation > 0 ? 3 : 1) * (std::size_t(max_dimension) + 1);
  Nearest_landmark_table<Metric> table(metric, list_size);
  // How many witnesses witness each simplex: changed witness by witness.
  std::map<std::vector<Vertex>, std::size_t> count;
  auto change = [&](std::size_t, const std::vector<Landmark_distance>& before, const std::vector<Landmark_distance>& after) {
    if(relaxation > 0) return;  // rebuilt at each recorded step
    internal::witnessed_prefixes(before, table.landmarks(), max_dimension, [&](std::size_t, std::vector<Vertex> s) {
      auto it = count.find(s);
      if(--it->second == 0) count.erase(it);
    });
    internal::witnessed_prefixes(after, table.landmarks(), max_dimension,
                                 [&](std::size_t, std::vector<Vertex> s) { ++count[std::move(s)]; });
  };
  auto complex_now = [&](double radius) {
    if(relaxation > 0) return relaxed_witness_complex(table, max_dimension, relaxation * radius);
    std::vector<std::vector<std::vector<Vertex>>> witnessed(std::size_t(max_dimension) + 1);
    for(const auto& entry : count) witnessed[entry.first.size() - 1].push_back(entry.first);
    return internal::complex_of_witnessed(witnessed);
  };
  Multiscale_result result;
  std::vector<double> to_landmarks(n, std::numeric_limits<double>::infinity()), distances(n);
  std::size_t next = 0, recorded_at = 0;
  double radius = std::numeric_limits<double>::infinity();
  while(table.landmarks().size() < max_landmarks && radius > 0) {
    const std::size_t chosen = next;
    const double chosen_radius = radius;
    radius = -1;
    for(std::size_t i = 0; i < n; ++i) {
      distances[i] = metric.distance(chosen, i);
      if(distances[i] < to_landmarks[i]) to_landmarks[i] = distances[i];
      if(to_landmarks[i] > radius) { radius = to_landmarks[i]; next = i; }
    }
    table.insert(chosen, distances, change);
    const std::size_t m = table.landmarks().size();
    if(growth == 0 || m == max_landmarks || radius <= 0 || double(m) >= double(recorded_at) * (1 + growth)) {
      const Simplicial_complex_d::Abstract_simplicial_complex c = complex_now(chosen_radius);
      std::vector<std::size_t> betti = Simplicial_complex_d::betti_numbers(c);
      betti.resize(std::size_t(max_dimension), 0);
      result.steps.push_back({m, chosen_radius, c.number_of_simplices(), betti});
      recorded_at = m;
    }
  }
  result.plateau = longest_plateau(result.steps);
  // The reconstruction: the complex of the plateau's last step, from its landmarks.
  Nearest_landmark_table<Metric> at_plateau(metric, list_size);
  for(std::size_t l = 0; l < result.plateau.landmarks_to && l < table.landmarks().size(); ++l)
    at_plateau.insert(table.landmarks()[l]);
  result.complex = relaxation > 0 ? relaxed_witness_complex(at_plateau, max_dimension, relaxation * result.plateau.radius_to)
                                  : weak_witness_complex(at_plateau, max_dimension);
  return result;
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_MULTISCALE_RECONSTRUCTION_H
