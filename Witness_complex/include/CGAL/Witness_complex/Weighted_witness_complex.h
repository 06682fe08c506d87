// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_WEIGHTED_WITNESS_COMPLEX_H
#define CGAL_WITNESS_COMPLEX_WEIGHTED_WITNESS_COMPLEX_H

#include <CGAL/Witness_complex/Weighted_witness_filtration.h>
#include <CGAL/Witness_complex/Witness_filtration.h>
#include <CGAL/Witness_complex/Named_parameters.h>
#include <CGAL/Witness_complex/internal/Power_witnesses.h>
#include <CGAL/Witness_complex/internal/Slivers.h>
#include <CGAL/Witness_complex/internal/Weighted_witness_settings.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/Progress.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>
#include <CGAL/Simplicial_complex_d/internal/Skyline.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef
What `weighted_witness_complex()` returns.
*/
struct Weighted_witness_result
{
  /// The weight of each landmark, in the order of the landmarks given.
  std::vector<double> weights;
  /// The weighted witness complex, up to dimension `k + 1`; vertices are
  /// the landmarks' point indices.
  Simplicial_complex_d::Abstract_simplicial_complex complex;
  /// Slivers in the complex of the same landmarks without weights.
  std::size_t slivers_without_weights = 0;
  /// Slivers in `complex`.
  std::size_t slivers = 0;
  /// Landmarks for which, in the last pass, every weight in range left one
  /// of their slivers (the weight chosen then makes the thinnest of them as
  /// thick as can be).
  std::size_t landmarks_left_with_slivers = 0;
  /// Whether the callback stopped the assignment.
  bool stopped = false;
};

/*!
\ingroup PkgWitnessComplexRef

The weighted witness complex of Boissonnat, Guibas and Oudot, with weights
that remove slivers. A witness `w` ranks the landmarks by power distance
`d(w, l)^2 - omega(l)^2` and witnesses the simplices of the Guibas-Oudot
condition on those (at `relaxation` 0, the weak condition: the
`j` first landmarks); the complex is the largest one all of whose faces
are witnessed, up to dimension `k + 1` for the intrinsic dimension
`k = intrinsic_dimension`.

The landmarks are weighted one after the other, in the order given (for
furthest-point landmarks, each new landmark in turn), `number_of_passes`
times. For landmark `p`, over its range of squared weights `[0, (rho
delta_p)^2]` (`delta_p` its distance to the nearest other landmark), the
witnesses listing `p` are swept through every weight at which their
ranking changes; each sliver they give at some weight (see
`sliver_bound`), incident to `p` or not, is in
the complex on a union of intervals, its forbidden intervals (a sliver in
it at every weight is none of `p`'s choosing and left out). The weight
chosen is the middle of the widest stretch outside all of them or, when
there is none, of the stretch where the thinnest sliver present is
thickest (the skyline's highest point). Only the counts of the witnesses
listing `p` change, so each landmark costs time in proportion to its
neighborhood.

The relaxation matters: without one, the witnesses of a sample that is not
very dense miss simplices of the restricted Delaunay complex (holes), and
too large a one witnesses slivers at every weight; a small one (a few
hundredths of the squared landmark spacing) shows the slivers the weights
can remove.

Only distances are used (thickness comes from edge lengths), so any
metric space will do; the guarantee that the result is the restricted
weighted Delaunay complex is for samples of smooth `k`-manifolds in
Euclidean space.
\tparam Metric a model of `WitnessComplexTraits`.

\cgalNamedParamsBegin
  \cgalParamNBegin{max_relative_weight}
    \cgalParamDescription{`rho`: the weight of a landmark is at most `rho` times its distance to the nearest
      other landmark; below 1/2, so that no landmark's weight reaches another landmark}
    \cgalParamType{`double` in `[0, 1/2)`}
    \cgalParamDefault{0.4}
  \cgalParamNEnd
  \cgalParamNBegin{sliver_bound}
    \cgalParamDescription{`sigma_0`: a simplex of dimension 2 to `k` whose thickness
      (`Simplicial_complex_d::thickness_from_distances()`) is below this is a sliver; so is every simplex of
      dimension `k + 1` (none is in the restricted Delaunay complex of a `k`-manifold), whatever its thickness}
    \cgalParamType{`double` in `[0, 1]`}
    \cgalParamDefault{0.1}
  \cgalParamNEnd
  \cgalParamNBegin{relaxation}
    \cgalParamDescription{`nu`: the Guibas-Oudot relaxation, on power distances (squared units); 0 is the weak condition}
    \cgalParamType{`double`}
    \cgalParamDefault{0}
  \cgalParamNEnd
  \cgalParamNBegin{number_of_passes}
    \cgalParamDescription{rounds over all landmarks: the first weights each landmark with its neighbors' weights
      as far as they are assigned, later ones revise each weight against all the others}
    \cgalParamType{`int`}
    \cgalParamDefault{3}
  \cgalParamNEnd
  \cgalParamNBegin{callback}
    \cgalParamDescription{called with the progress of the phase `"weights"` (landmarks weighted over all passes,
      out of `number_of_passes` times their number) about a hundred times; returning `false` stops the assignment,
      the weights so far kept (0 for the landmarks not reached)}
    \cgalParamType{`Simplicial_complex_d::Progress_callback`}
    \cgalParamDefault{none}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws std::invalid_argument when `intrinsic_dimension < 1`, a landmark is not a point,
`max_relative_weight` is not in `[0, 1/2)`, `sliver_bound` not in `[0, 1]`, `number_of_passes < 0`, or the relaxation is negative.
*/
template <class Metric, class NamedParameters = CGAL::parameters::Default_named_parameters>
Weighted_witness_result weighted_witness_complex(const Metric& metric, const std::vector<std::size_t>& landmarks,
                                                 int intrinsic_dimension,
                                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  const internal::Weighted_witness_settings options = internal::weighted_witness_settings(np);
  if(intrinsic_dimension < 1)
    throw std::invalid_argument("the intrinsic dimension must be at least 1, got " + std::to_string(intrinsic_dimension));
  if(!(options.max_relative_weight >= 0 && options.max_relative_weight < 0.5))
    throw std::invalid_argument("the relative weight must be in [0, 1/2), got " + std::to_string(options.max_relative_weight));
  if(!(options.sliver_bound >= 0 && options.sliver_bound <= 1))
    throw std::invalid_argument("the sliver bound must be in [0, 1], got " + std::to_string(options.sliver_bound));
  internal::check_relaxation(options.relaxation);
  if(options.passes < 0) throw std::invalid_argument("number_of_passes must be at least 0, got " + std::to_string(options.passes));
  for(std::size_t l : landmarks)
    if(l >= metric.number_of_points()) throw std::invalid_argument("landmark " + std::to_string(l) + " is not a point");
  const int top = intrinsic_dimension + 1;  // slivers go up to dimension k + 1
  Weighted_witness_result result;
  const std::size_t L = landmarks.size();
  if(L == 0) return result;

  // Each landmark's range of squared weights, from its nearest other landmark.
  std::vector<double> range(L, 0.);
  {
    Nearest_landmark_table<Metric> table(metric, 2);
    for(std::size_t l : landmarks) table.insert(l);
    for(std::size_t l = 0; l < L; ++l) {
      for(const Landmark_distance& e : table.nearest(landmarks[l]))
        if(e.landmark != l) {
          const double r = options.max_relative_weight * e.distance;
          range[l] = r * r;
          break;
        }
    }
  }
  internal::Power_witnesses witnesses = internal::power_witnesses(metric, landmarks, top, range, options.relaxation);
  for(std::size_t w = 0; w < witnesses.number_of_witnesses(); ++w) witnesses.give(w);
  result.slivers_without_weights = internal::count_slivers(metric, internal::weighted_complex_of(witnesses), top, options.sliver_bound);

  using Index = internal::Power_witnesses::Index;
  std::vector<std::vector<double>> quality;  // by simplex, NaN until computed
  auto quality_of = [&](std::size_t size, Index i) {
    if(quality.size() < size) quality.resize(size);
    std::vector<double>& q = quality[size - 1];
    if(q.size() <= i) q.resize(witnesses.simplices().table(size - 1).size(), std::nan(""));
    if(std::isnan(q[i]))
      q[i] = internal::sliver_quality(metric, witnesses.simplices().table(size - 1).vertices(i), size - 1,
                                      std::size_t(top), options.sliver_bound);
    return q[i];
  };

  const std::size_t steps = std::size_t(options.passes) * L;
  for(std::size_t step = 0; step < steps; ++step) {
    const std::size_t p = step % L;
    const bool last_pass = step + L >= steps;
    const bool report = (step * 100) / steps != ((step + 1) * 100) / steps || step + 1 == steps;
    if(range[p] > 0) {
      const std::vector<std::uint32_t>& local = witnesses.users(p);
      // The weights at which a local witness's ranking of p changes.
      std::vector<std::pair<double, std::uint32_t>> cuts;
      for(std::uint32_t w : local) {
        double dp = 0;
        for(const Landmark_distance& e : witnesses.list(w))
          if(e.landmark == p) dp = e.distance * e.distance;
        for(const Landmark_distance& e : witnesses.list(w)) {
          if(e.landmark == p) continue;
          const double power = e.distance * e.distance - witnesses.squared_weight(e.landmark);
          for(double shift : {0., options.relaxation, -options.relaxation}) {
            const double x = dp - power + shift;
            if(x > 0 && x < range[p]) cuts.push_back({x, w});
            if(options.relaxation == 0) break;
          }
        }
      }
      std::sort(cuts.begin(), cuts.end());
      std::vector<double> bounds{0.};
      for(const auto& c : cuts)
        if(c.first > bounds.back()) bounds.push_back(c.first);
      bounds.push_back(range[p]);

      // Sweep: in each stretch between cuts, which candidate slivers are in the complex.
      struct Candidate { std::uint32_t size; Index index; double quality; double open_from, open_to; };
      std::vector<Candidate> candidates;
      std::vector<std::vector<char>> seen;
      std::vector<Simplicial_complex_d::internal::Weight_interval> forbidden;
      auto note = [&](std::size_t size, Index i) {
        if(size < 3) return;
        if(seen.size() < size) seen.resize(size);
        if(seen[size - 1].size() <= i) seen[size - 1].resize(witnesses.simplices().table(size - 1).size(), 0);
        if(seen[size - 1][i]) return;
        seen[size - 1][i] = 1;
        const double q = quality_of(size, i);
        if(q < options.sliver_bound || size == std::size_t(top) + 1) candidates.push_back({std::uint32_t(size), i, q, -1., -1.});
      };
      for(std::uint32_t w : local) witnesses.take(w);
      std::size_t next_cut = 0;
      for(std::size_t s = 0; s + 1 < bounds.size(); ++s) {
        witnesses.set_squared_weight(p, 0.5 * (bounds[s] + bounds[s + 1]));
        if(s == 0) {
          for(std::uint32_t w : local) witnesses.give(w, note);
        } else {
          for(; next_cut < cuts.size() && cuts[next_cut].first <= bounds[s]; ++next_cut) {
            const std::uint32_t w = cuts[next_cut].second;
            if(next_cut > 0 && cuts[next_cut - 1].first == cuts[next_cut].first && cuts[next_cut - 1].second == w) continue;
            witnesses.take(w);
            witnesses.give(w, note);
          }
        }
        witnesses.forget();
        for(Candidate& c : candidates) {
          if(!witnesses.in_complex(c.size, c.index)) continue;
          if(c.open_to == bounds[s]) { c.open_to = bounds[s + 1]; continue; }
          if(c.open_to > c.open_from) forbidden.push_back({c.open_from, c.open_to, c.quality});
          c.open_from = bounds[s];
          c.open_to = bounds[s + 1];
        }
      }
      for(const Candidate& c : candidates)
        if(c.open_to > c.open_from) forbidden.push_back({c.open_from, c.open_to, c.quality});
      // A sliver present at every weight of p is none of p's choosing.
      const auto everywhere = std::stable_partition(forbidden.begin(), forbidden.end(), [&](const auto& f) {
        return f.low > 0 || f.high < range[p];
      });
      const bool unavoidable = everywhere != forbidden.end();
      forbidden.erase(everywhere, forbidden.end());
      const Simplicial_complex_d::internal::Skyline_choice choice =
          Simplicial_complex_d::internal::highest_point_of_skyline(forbidden, range[p]);
      if(last_pass && (unavoidable || choice.height < options.sliver_bound)) ++result.landmarks_left_with_slivers;
      for(std::uint32_t w : local) witnesses.take(w);
      witnesses.set_squared_weight(p, choice.weight);
      for(std::uint32_t w : local) witnesses.give(w);
    }
    if(options.callback && report && !options.callback({"weights", step + 1, steps})) {
      result.stopped = step + 1 < steps;
      break;
    }
  }
  for(std::size_t l = 0; l < L; ++l) result.weights.push_back(std::sqrt(witnesses.squared_weight(l)));
  result.complex = internal::weighted_complex_of(witnesses);
  result.slivers = internal::count_slivers(metric, result.complex, top, options.sliver_bound);
  return result;
}

/*!
\ingroup PkgWitnessComplexRef

The weighted witness complex of `landmarks` with the weights `weights`
(one per landmark, in the same order), up to dimension
`intrinsic_dimension + 1`, at the Guibas-Oudot relaxation on power distances
of the named parameter `relaxation` (0 by default): the complex
`weighted_witness_complex()` returns, for weights chosen elsewhere.
\tparam Metric a model of `WitnessComplexTraits`.
\throws std::invalid_argument when `intrinsic_dimension < 1`, a landmark is not a point, the weights
are not one per landmark or some is negative, or the relaxation is negative.
*/
template <class Metric, class NamedParameters = CGAL::parameters::Default_named_parameters>
Simplicial_complex_d::Abstract_simplicial_complex
weighted_witness_complex_of(const Metric& metric, const std::vector<std::size_t>& landmarks, int intrinsic_dimension,
                            const std::vector<double>& weights, const NamedParameters& np = CGAL::parameters::default_values())
{
  const double relaxation = internal::weighted_witness_settings(np).relaxation;
  if(intrinsic_dimension < 1)
    throw std::invalid_argument("the intrinsic dimension must be at least 1, got " + std::to_string(intrinsic_dimension));
  const std::vector<double> squared = internal::squared_weights(weights, landmarks.size());
  internal::check_relaxation(relaxation);
  for(std::size_t l : landmarks)
    if(l >= metric.number_of_points()) throw std::invalid_argument("landmark " + std::to_string(l) + " is not a point");
  internal::Power_witnesses witnesses = internal::power_witnesses(metric, landmarks, intrinsic_dimension + 1, squared, relaxation);
  for(std::size_t l = 0; l < landmarks.size(); ++l) witnesses.set_squared_weight(l, squared[l]);
  for(std::size_t w = 0; w < witnesses.number_of_witnesses(); ++w) witnesses.give(w);
  return internal::weighted_complex_of(witnesses);
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_WEIGHTED_WITNESS_COMPLEX_H
