// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The slivers of a witness complex (thin simplices, from edge lengths alone),
// the power witnesses of weighted landmarks, and the complex they give.

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_SLIVERS_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_SLIVERS_H

#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/internal/Power_witnesses.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Witness_complex {
namespace internal {

// How much of a sliver the simplex `v` of dimension `d` is: its thickness,
// scaled below `bound` for the top dimension `top` (all slivers there).
template <class Metric, class Vertex>
double sliver_quality(const Metric& metric, const Vertex* v, std::size_t d, std::size_t top, double bound)
{
  const double t = Simplicial_complex_d::thickness_from_distances(d, [&](std::size_t a, std::size_t b) {
    return metric.distance(v[a], v[b]);
  });
  return d == top ? bound * t : t;
}

// The slivers among the simplices of dimension 2 to `top` of `c`.
template <class Metric>
std::size_t count_slivers(const Metric& metric, const Simplicial_complex_d::Abstract_simplicial_complex& c, int top, double bound)
{
  std::size_t n = 0;
  for(int d = 2; d <= top && d <= c.dimension(); ++d)
    for(Simplicial_complex_d::Simplex_handle s : c.simplices(d))
      if(d == top || sliver_quality(metric, c.vertices(s).begin(), std::size_t(d), std::size_t(top), bound) < bound) ++n;
  return n;
}

// The witnesses of `landmarks` for squared weights at most `range`, each
// with the landmarks it may rank first: power distances are at most squared
// ones and at least those minus the largest squared weight.
template <class Metric>
Power_witnesses power_witnesses(const Metric& metric, const std::vector<std::size_t>& landmarks, int top,
                                const std::vector<double>& range, double relaxation)
{
  const std::size_t first = std::size_t(top) + 1;
  const double widest = range.empty() ? 0. : *std::max_element(range.begin(), range.end());
  std::vector<Simplicial_complex_d::Vertex_id> vertex_of;
  for(std::size_t l : landmarks) vertex_of.push_back(Simplicial_complex_d::Vertex_id(l));
  return Power_witnesses(landmarks_within(metric, landmarks, first, [&](const std::vector<Landmark_distance>& list) {
                           const double d = list[first - 1].distance;
                           return std::sqrt(d * d + relaxation + widest) * (1 + 1e-12);
                         }),
                         vertex_of, top, relaxation);
}

inline Simplicial_complex_d::Abstract_simplicial_complex weighted_complex_of(const Power_witnesses& witnesses)
{
  const Witnessed_simplices& s = witnesses.simplices();
  return s.complex_of(s.largest_complex([](double count) { return count > 0; }));
}

} // namespace internal

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_SLIVERS_H
