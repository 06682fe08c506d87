// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_MULTISCALE_RECONSTRUCTION_H
#define CGAL_WITNESS_COMPLEX_MULTISCALE_RECONSTRUCTION_H

#include <CGAL/Witness_complex/Betti_plateau.h>
#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/Lazy_witness_complex.h>
#include <CGAL/Witness_complex/Witness_relaxation.h>
#include <CGAL/Witness_complex/internal/Cone_fraction.h>
#include <CGAL/Witness_complex/internal/Witnessed_landmark_sets.h>
#include <CGAL/Witness_complex/internal/Simplices_per_witness.h>
#include <CGAL/Witness_complex/internal/Witness_counts.h>
#include <CGAL/Witness_complex/internal/Witnessed_simplices.h>

#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Simplicial_complex_d/Progress.h>
#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef
What `multiscale_witness_reconstruction()` returns.
*/
struct Multiscale_result
{
  /// The recorded steps, by increasing number of landmarks.
  std::vector<Scale_step> steps;
  /// The longest plateau (`longest_plateau()`).
  Betti_plateau plateau;
  /// The longest plateau with other Betti numbers (`runner_up_plateau()`):
  /// the answer the scales hold second.
  Betti_plateau runner_up;
  /// What a user should read before trusting the plateau, in plain sentences
  /// with numbers (`plateau_warnings()`); empty when nothing is doubtful.
  std::vector<std::string> warnings;
  /// The witness complex at the last step of the plateau: the reconstruction.
  Simplicial_complex_d::Abstract_simplicial_complex complex;
  /// The landmarks inserted, as point indices, in order (the complex at a
  /// step of `m` landmarks has the first `m` as vertices).
  std::vector<std::size_t> landmarks;
  /// Whether the callback stopped the insertions before `max_landmarks`.
  bool stopped = false;
};

namespace internal {

// Whether a schedule of growth `g` records the step with `m` landmarks, the last one recorded at `recorded_at`.
inline bool growth_due(double g, std::size_t m, std::size_t recorded_at)
{
  return g == 0 || double(m) >= double(recorded_at) * (1 + g);
}

} // namespace internal

/*!
\ingroup PkgWitnessComplexRef
The complex the multi-scale reconstruction follows.
*/
enum class Multiscale_complex
{
  /// The weak witness complex, relaxed as Guibas and Oudot do (`Witness_condition::guibas_oudot`).
  weak,
  /// The strong witness complex (`Witness_condition::strong`); it needs a relaxation.
  strong,
  /// The lazy witness complex (`lazy_witness_filtration()`).
  lazy
};

/// The name used in reports and on command lines: `weak`, `strong` or `lazy`.
inline const char* complex_name(Multiscale_complex c)
{
  return c == Multiscale_complex::weak ? "weak" : c == Multiscale_complex::strong ? "strong" : "lazy";
}

/*!
\ingroup PkgWitnessComplexRef
The settings of `multiscale_witness_reconstruction()`.
*/
struct Multiscale_options
{
  /// The complex followed.
  Multiscale_complex complex = Multiscale_complex::weak;
  /// `rho`: at a step of insertion radius `r`, the relaxation (on distances)
  /// is `rho * r`. Negative (the default): `default_relaxation()`.
  double relaxation = -1;
  /// 0 records the Betti numbers after every insertion; `g > 0` each time
  /// the number of landmarks has grown by the factor `1 + g`.
  double growth = 0;
  /// `nu` of the lazy witness complex (0, 1 or 2).
  int lazy_nu = 2;
  /// The manifold is closed (compact, without boundary): the plateau is the
  /// longest run whose Betti numbers can be those of a closed
  /// `(max_dimension - 1)`-manifold (see `longest_plateau()`).
  bool closed_manifold = false;
  /// Steps whose complex is at least this much a cone
  /// (`Scale_step::cone_fraction`) are coarse: the landmarks do not sample
  /// the manifold yet, and no plateau holds them (see `Plateau_rule`).
  double coarse_cone_fraction = 0.5;
  /// Up to this many landmarks (at most 20), each recorded step's weak or
  /// strong complex is found from scratch, in one pass over the witnesses
  /// that marks each set of landmarks given in a byte array indexed by the
  /// set. While there are few landmarks, most witnesses' lists change at
  /// every insertion, and this costs less than updating the counts witness
  /// by witness. The results do not depend on it; 0 updates the counts from
  /// the first landmark. The lazy complex always updates them.
  std::size_t few_landmarks = 16;
  /// Called with the progress of the phase `"landmarks"` (landmarks
  /// inserted, out of the maximum) about a hundred times; returning `false`
  /// stops the reconstruction, the steps so far kept.
  Simplicial_complex_d::Progress_callback callback;
  /// Called at each recorded step with the step and its complex.
  std::function<void(const Scale_step&, const Simplicial_complex_d::Abstract_simplicial_complex&)> on_step;
};

/*!
\ingroup PkgWitnessComplexRef
The relaxation `rho` used when `Multiscale_options::relaxation` is negative:
0.1 for the weak and strong complexes of dimension `max_dimension` at least
3 (on surfaces and above, the weak witness complex keeps holes that a
relaxation of a tenth of the scale fills; the strong one needs a relaxation),
0 for curves' weak complex and for the lazy complex.
*/
inline double default_relaxation(Multiscale_complex complex, int max_dimension)
{
  if(complex == Multiscale_complex::strong) return 0.1;
  return complex == Multiscale_complex::weak && max_dimension >= 3 ? 0.1 : 0.;
}

/// The rule of `longest_plateau()` that `options` set.
inline Plateau_rule plateau_rule(const Multiscale_options& options)
{
  Plateau_rule rule;
  rule.closed_manifold = options.closed_manifold;
  rule.coarse_cone_fraction = options.coarse_cone_fraction;
  return rule;
}

namespace internal {

// `o` with its relaxation resolved (`default_relaxation()` when negative).
inline Multiscale_options resolved(Multiscale_options o, int max_dimension)
{
  if(o.relaxation < 0) o.relaxation = default_relaxation(o.complex, max_dimension);
  return o;
}

// The simplices (or, for the lazy complex, the edges) one witness gives at
// relaxation `value`, as positions in its list: `out(size, increasing positions, value)`.
template <class Output>
void multiscale_witnessed(const std::vector<Landmark_distance>& list, int max_dimension, const Multiscale_options& o,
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
                               const Multiscale_options& o, double value)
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
                      int max_dimension, const Multiscale_options& o)
{
  if(o.complex != Multiscale_complex::lazy) return counts.complex();
  Witnessed_simplices edges;
  for(const auto& e : counts.counted_edges()) edges.number(e.data(), 2, 0.);
  return flag_filtration(edges, landmarks, max_dimension).complex();
}

// The list size each kind needs: d + 2 for the weak and strong conditions,
// EXTRA more once relaxed (a relaxation of a fraction of the scale reaches
// a few landmarks beyond the d + 1 nearest).
inline std::size_t multiscale_list_size(int max_dimension, const Multiscale_options& o)
{
  const std::size_t d = std::size_t(max_dimension), extra = 2;
  if(o.complex == Multiscale_complex::lazy) return o.relaxation > 0 ? d + 2 + extra : std::size_t((std::max)(o.lazy_nu, 2));
  return o.relaxation > 0 ? d + 2 + extra : d + 2;
}

} // namespace internal

/*!
\ingroup PkgWitnessComplexRef

The complex the multi-scale reconstruction has after the first `landmarks`
landmarks of `table`'s order, at relaxation `value`, computed from scratch
from nearest-landmark lists of the size the reconstruction uses.
*/
template <class Metric>
Simplicial_complex_d::Abstract_simplicial_complex
multiscale_complex_from_scratch(const Metric& metric, const std::vector<std::size_t>& landmarks, int max_dimension,
                                const Multiscale_options& given_options, double value)
{
  const Multiscale_options o = internal::resolved(given_options, max_dimension);
  Nearest_landmark_table<Metric> table(metric, internal::multiscale_list_size(max_dimension, o));
  for(std::size_t l : landmarks) table.insert(l);
  internal::Witness_counts counts;
  auto vertex_of = [&](std::uint32_t position) { return Simplicial_complex_d::Vertex_id(landmarks[position]); };
  auto count = [&](std::size_t size, const Simplicial_complex_d::Vertex_id* s, double) { counts.add(size, counts.index(s, size), 1); };
  for(std::size_t w = 0; w < table.number_of_witnesses(); ++w)
    internal::multiscale_witnessed(table.nearest(w), max_dimension, o, value, internal::as_sorted_vertices(table.nearest(w), vertex_of, count));
  counts.update_complex();
  std::vector<Simplicial_complex_d::Vertex_id> vertices(landmarks.begin(), landmarks.end());
  return internal::multiscale_complex_of(counts, vertices, max_dimension, o);
}

/*!
\ingroup PkgWitnessComplexRef

The multi-scale reconstruction of Guibas and Oudot: landmarks are inserted
one at a time by furthest-point sampling (from point 0), the witness complex
(`options.complex`) of dimension `max_dimension` is kept up to date, and its
Z/2 Betti numbers in dimensions 0 to `max_dimension - 1` are recorded (see
`Multiscale_options::growth`). At a step of insertion radius `r` the
relaxation is `options.relaxation * r`: on surfaces and above, the weak
witness complex keeps holes that a relaxation of a tenth of the scale fills.

The update is local: each simplex keeps the count of its witnesses; only
the witnesses whose nearest landmarks changed are looked at again, and of
what they give only the new simplices are looked up; as the relaxation
shrinks, each witness drops what it gave with a larger value (a scan of the
largest value each witness gives). Up to `options.few_landmarks` landmarks,
where most witnesses' lists change at every insertion, a step's complex is
found from scratch instead, from one pass over the witnesses; the counts
start after these steps. Euclidean witnesses are renumbered inside
along a Hilbert curve for memory locality; results keep the input's
numbering. Each step after the first `options.few_landmarks` finds its
complex and Betti numbers from the simplices counted now, through stored
facet indices. The
plateau is the longest run of equal Betti numbers in scale
(`longest_plateau()`), the steps whose complex is nearly a cone
(`Scale_step::cone_fraction`, the coarse scales where the landmarks do not
sample the manifold yet) left out; its complex, kept from its last step, is
the reconstruction. The result also holds the runner-up plateau and the
warnings a user should read (`plateau_warnings()`).
With `CGAL::Parallel_tag` (TBB), the witnesses redone at a step find what
they give in parallel, in chunks of 256, and so do the witnesses the
shrinking relaxation scans; the counts then take the changes in witness
order, so the result is the sequential one. A counted step's Betti numbers
are found beside the next insertions (which do not touch the counts). The
steps found from scratch share their pass over the witnesses by chunks of
1024.
\tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or `CGAL::Parallel_tag`.
\tparam Metric a model of `WitnessComplexTraits` (its distances are evaluated in one thread).
\throws std::invalid_argument when `max_dimension` is not in [1, 28], a setting is out of range (`few_landmarks` goes up to 20), there
are no points, or all points are at distance 0 from each other.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class Metric>
Multiscale_result multiscale_witness_reconstruction(const Metric& metric, std::size_t max_landmarks, int max_dimension,
                                                    const Multiscale_options& given_options = Multiscale_options())
{
  const Multiscale_options options = internal::resolved(given_options, max_dimension);
  const Plateau_rule rule = plateau_rule(options);
  if(max_dimension < 1) throw std::invalid_argument("max_dimension must be at least 1, got " + std::to_string(max_dimension));
  if(!(options.growth >= 0)) throw std::invalid_argument("growth must be at least 0, got " + std::to_string(options.growth));
  internal::check_relaxation(options.relaxation);
  if(options.complex == Multiscale_complex::strong && !(options.relaxation > 0))
    throw std::invalid_argument("the strong witness complex needs a relaxation above 0 (without one it has only vertices)");
  if(options.lazy_nu < 0 || options.lazy_nu > 2)
    throw std::invalid_argument("the lazy witness complex takes nu = 0, 1 or 2, got " + std::to_string(options.lazy_nu));
  if(options.few_landmarks > internal::Witnessed_landmark_sets::max_landmarks)
    throw std::invalid_argument("few_landmarks goes up to " + std::to_string(internal::Witnessed_landmark_sets::max_landmarks) +
                                ", got " + std::to_string(options.few_landmarks));
  using Vertex = Simplicial_complex_d::Vertex_id;
  const std::size_t n = metric.number_of_points();
  if(n == 0) throw std::invalid_argument("multi-scale reconstruction needs at least one point");
  if(internal::multiscale_list_size(max_dimension, options) > 32)
    throw std::invalid_argument("multi-scale reconstruction goes up to max_dimension 28, got " + std::to_string(max_dimension));
  max_landmarks = (std::min)(max_landmarks, n);
  // The witnesses in an order of memory locality; vertices keep the user's indices.
  const internal::Renumbered_metric<Metric> renumbered(metric);
  Nearest_landmark_table<internal::Renumbered_metric<Metric>> table(renumbered, internal::multiscale_list_size(max_dimension, options));
  auto vertex_of = [&](std::uint32_t position) { return Vertex(renumbered.original(table.landmarks()[position])); };

  internal::Witness_counts counts;  // how many witnesses give each simplex
  internal::Simplices_per_witness contributions(n, table.list_size());
  const bool lazy = options.complex == Multiscale_complex::lazy;
  // Steps of at most `few` landmarks are found from scratch; the counts start after them.
  const std::size_t few = lazy ? 0 : options.few_landmarks;
  internal::Witnessed_landmark_sets few_landmarks_complex;
  bool counting = false;

  Multiscale_result result;
  std::vector<Vertex> landmark_vertices;
  // The complex at the last step of the longest plateau so far (kept, not rebuilt).
  std::size_t kept_step = std::size_t(-1);
  internal::Witness_counts::Members kept_members;
  Simplicial_complex_d::Abstract_simplicial_complex kept_complex;
  bool kept_as_complex = false;  // kept_complex, else kept_members
  std::size_t next = 0, recorded_at = 0;  // point 0, in both numberings
  double radius = std::numeric_limits<double>::infinity();
  double value_now = std::numeric_limits<double>::infinity();  // relaxation of the last recorded step
  // Records a step, the counts being those of its complex `c` (only built
  // for the lazy complex and `on_step`), unless it was found from scratch (`scratch`).
  auto record = [&](Scale_step step, Simplicial_complex_d::Abstract_simplicial_complex& c, bool scratch = false) {
    step.betti_numbers.resize(std::size_t(max_dimension), 0);
    result.steps.push_back(std::move(step));
    if(options.on_step) options.on_step(result.steps.back(), c);
    // The last step of the longest plateau so far is the final plateau's
    // last step, if that plateau ends here: keep this complex.
    if(longest_plateau(result.steps, rule).last_step == result.steps.size() - 1) {
      kept_step = result.steps.size() - 1;
      kept_as_complex = lazy || scratch;
      if(kept_as_complex) kept_complex = std::move(c);
      else kept_members = counts.members();
    }
  };
  // A step's Betti numbers are found beside the next insertions (with
  // Parallel_tag): these change the table and the marks, not the counts,
  // and the step is recorded before the counts change again.
  Scale_step pending;
  bool has_pending = false;
  Simplicial_complex_d::internal::Background_task<ConcurrencyTag> betti_task;  // destroyed (waited for) first
  auto finish_pending = [&] {
    if(!has_pending) return;
    betti_task.wait();
    has_pending = false;
    Simplicial_complex_d::Abstract_simplicial_complex unused;
    record(std::move(pending), unused);
  };
  while(table.landmarks().size() < max_landmarks && radius > 0) {
    const double chosen_radius = radius;
    const std::uint32_t position = std::uint32_t(table.landmarks().size());
    table.insert(next, [&](std::size_t w, const std::vector<Landmark_distance>& before, const std::vector<Landmark_distance>& after) {
      if(!counting || contributions.marked(w)) return;
      const double d = std::find_if(after.begin(), after.end(), [&](const Landmark_distance& e) { return e.landmark == position; })->distance;
      if(d <= internal::multiscale_reach(before, table.list_size(), max_dimension, options, value_now)) contributions.mark(w);
    });
    landmark_vertices.push_back(Vertex(renumbered.original(next)));
    std::tie(next, radius) = table.farthest();
    if(position == 0 && n > 1 && radius <= 0)
      throw std::invalid_argument("all " + std::to_string(n) + " points are at distance 0 from each other (identical, or "
                                  "too close for squared distances in double precision): nothing to reconstruct");
    const std::size_t m = table.landmarks().size();
    if(internal::growth_due(options.growth, m, recorded_at) || m == max_landmarks || radius <= 0) {
      const double value = std::isfinite(chosen_radius) ? options.relaxation * chosen_radius : 0.;
      value_now = value;
      recorded_at = m;
      auto list = [&](std::size_t w) -> const std::vector<Landmark_distance>& { return table.nearest(w); };
      auto enumerate = [&](const std::vector<Landmark_distance>& nearest, auto out) {
        internal::multiscale_witnessed(nearest, max_dimension, options, value, out);
      };
      if(m <= few) {
        Simplicial_complex_d::Abstract_simplicial_complex c =
            few_landmarks_complex.template complex<ConcurrencyTag>(n, m, list, enumerate, landmark_vertices);
        record({m, chosen_radius, c.number_of_simplices(), Simplicial_complex_d::betti_numbers(c),
                internal::cone_fraction(max_dimension, c)}, c, true);
      } else {
        if(!counting) {  // every witness gives its part of the counts
          counting = true;
          for(std::size_t w = 0; w < n; ++w) contributions.mark(w);
        }
        finish_pending();
        contributions.template shrink<ConcurrencyTag>(value, counts);
        contributions.template redo_marked<ConcurrencyTag>(list, vertex_of,
                                                           [&](std::uint32_t w, auto out) { enumerate(list(w), out); }, counts);
        counts.update_complex();
        if(lazy || options.on_step) {
          Simplicial_complex_d::Abstract_simplicial_complex c = internal::multiscale_complex_of(counts, landmark_vertices, max_dimension, options);
          record({m, chosen_radius, lazy ? c.number_of_simplices() : counts.number_of_simplices(),
                  lazy ? Simplicial_complex_d::betti_numbers(c) : counts.betti_numbers(),
                  internal::cone_fraction(max_dimension, c)}, c);
        } else {
          pending = {m, chosen_radius, counts.number_of_simplices(), {},
                     internal::cone_fraction(max_dimension, [&](auto f) { counts.for_each_member(f); })};
          has_pending = true;
          betti_task.run([&] { pending.betti_numbers = counts.betti_numbers(); });
        }
      }
    }
    const bool report = m == max_landmarks || (m * 100) / max_landmarks != ((m - 1) * 100) / max_landmarks;
    if(options.callback && report && !options.callback({"landmarks", m, max_landmarks})) {
      result.stopped = m < max_landmarks;
      break;
    }
  }
  finish_pending();
  result.plateau = longest_plateau(result.steps, rule);
  result.runner_up = runner_up_plateau(result.steps, result.plateau, rule);
  result.warnings = plateau_warnings(result.steps, result.plateau, result.runner_up, max_dimension, n, rule);
  for(std::size_t l : table.landmarks()) result.landmarks.push_back(renumbered.original(l));
  if(kept_step == result.plateau.last_step && !result.steps.empty()) {
    result.complex = kept_as_complex ? std::move(kept_complex) : counts.complex(kept_members);
  } else {
    const std::vector<std::size_t> at_plateau(result.landmarks.begin(),
                                              result.landmarks.begin() + std::ptrdiff_t(result.plateau.landmarks_to));
    const double value = std::isfinite(result.plateau.radius_to) ? options.relaxation * result.plateau.radius_to : 0.;
    result.complex = multiscale_complex_from_scratch(metric, at_plateau, max_dimension, options, value);
  }
  return result;
}

/*!
\ingroup PkgWitnessComplexRef
The multi-scale reconstruction of a `k`-manifold with the tool's defaults:
`multiscale_witness_reconstruction(metric, max_landmarks, k + 1, options)`
(complexes up to dimension `k + 1`, whose simplices of that dimension fill
the `k`-cycles; Betti numbers of dimensions 0 to `k`). Its
`Simplicial_complex_d::skeleton(result.complex, k)` is `k`-dimensional.
\throws std::invalid_argument when `k` is not in [1, 27], and as `multiscale_witness_reconstruction()`.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class Metric>
Multiscale_result multiscale_reconstruction_of_manifold(const Metric& metric, int k, std::size_t max_landmarks = 1000,
                                                        const Multiscale_options& options = Multiscale_options())
{
  if(k < 1 || k > 27) throw std::invalid_argument("the intrinsic dimension k must be in [1, 27], got " + std::to_string(k));
  return multiscale_witness_reconstruction<ConcurrencyTag>(metric, max_landmarks, k + 1, options);
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_MULTISCALE_RECONSTRUCTION_H
