// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_MULTISCALE_WITNESS_RECONSTRUCTION_H
#define CGAL_WITNESS_COMPLEX_MULTISCALE_WITNESS_RECONSTRUCTION_H

#include <CGAL/Witness_complex/Betti_plateau.h>
#include <CGAL/Witness_complex/Multiscale_result.h>
#include <CGAL/Witness_complex/Named_parameters.h>
#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/internal/Cone_fraction.h>
#include <CGAL/Witness_complex/internal/Multiscale_witnessed.h>
#include <CGAL/Witness_complex/internal/Renumbered_metric.h>
#include <CGAL/Witness_complex/internal/Simplices_per_witness.h>
#include <CGAL/Witness_complex/internal/Witness_counts.h>
#include <CGAL/Witness_complex/internal/Witnessed_landmark_sets.h>

#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef

The multi-scale reconstruction of Guibas and Oudot, step by step: landmarks
are inserted one at a time by furthest-point sampling (from point 0), the
witness complex (the named parameter `witness_complex_kind`) of dimension
`max_dimension` is kept up to date, and its Z/2 Betti numbers in dimensions 0
to `max_dimension - 1` are recorded at the steps of the schedule (the named
parameter `growth`). The named parameters are those of
`multiscale_witness_reconstruction()`. `multiscale_witness_reconstruction()` runs it
to the end; this class lets a caller insert landmarks, look at the steps and
the plateau so far, and get the complex of any recorded step.

\tparam Metric a model of `WitnessComplexTraits`; it must outlive the object.
\tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or `CGAL::Parallel_tag`; both give the same steps.
*/
template <class Metric, class ConcurrencyTag = CGAL::Sequential_tag>
class Multiscale_witness_reconstruction
{
  using Vertex = Simplicial_complex_d::Vertex_id;
  using Complex = Simplicial_complex_d::Abstract_simplicial_complex;

public:
  /*!
  Prepares the reconstruction of the points of `metric`; no landmark is inserted yet.
  \throws std::invalid_argument when `max_dimension` is not in [1, 28], a setting is out of range
  (`few_landmarks` goes up to 20), or there are no points.
  */
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  Multiscale_witness_reconstruction(const Metric& metric, int max_dimension,
                                    const NamedParameters& np = CGAL::parameters::default_values())
    : metric_(metric), max_dimension_(max_dimension),
      options_(internal::checked(internal::multiscale_settings(np), max_dimension, metric.number_of_points())),
      rule_(internal::plateau_rule_of(options_)), renumbered_(metric),
      table_(renumbered_, internal::multiscale_list_size(max_dimension, options_)),
      contributions_(metric.number_of_points(), table_.list_size()),
      few_(options_.complex == Multiscale_complex::lazy ? 0 : options_.few_landmarks)
  {
    if(options_.landmark_candidates < metric.number_of_points()) {
      table_.set_landmark_candidates(options_.landmark_candidates);
      is_landmark_.assign(metric.number_of_points(), 0);
    }
  }

  Multiscale_witness_reconstruction(const Multiscale_witness_reconstruction&) = delete;
  Multiscale_witness_reconstruction& operator=(const Multiscale_witness_reconstruction&) = delete;

  /// The relaxation `rho`, resolved (`default_relaxation()` when the one given was negative).
  double relaxation() const { return options_.relaxation; }
  /// The rule the plateaus follow.
  const Plateau_rule& plateau_rule() const { return rule_; }
  /// The dimension of the complexes.
  int max_dimension() const { return max_dimension_; }

  /*!
  Inserts the next landmark, the point farthest from those inserted, and
  records the step when the schedule asks for it (or when no point is left
  that is not at distance 0 from a landmark). Returns `false`, inserting
  nothing, when no such point is left.
  \throws std::invalid_argument when all the points are at distance 0 from each other.
  */
  bool insert_next_landmark()
  {
    const bool inserted = insert(std::numeric_limits<std::size_t>::max());
    finish_pending();
    return inserted;
  }

  /*!
  Inserts landmarks until there are `max_landmarks` (or no point is left
  that is not at distance 0 from a landmark), the last step recorded
  whatever the schedule. The named parameter `callback` is called about a
  hundred times with the phase `"landmarks"`; when it returns `false`, the
  insertions stop and `stopped()` is true. Returns the number of landmarks.
  */
  std::size_t insert_landmarks(std::size_t max_landmarks)
  {
    stopped_ = false;
    max_landmarks = (std::min)(max_landmarks, metric_.number_of_points());
    while(number_of_landmarks() < max_landmarks && insert(max_landmarks)) {
      const std::size_t m = number_of_landmarks();
      const bool report = m == max_landmarks || (m * 100) / max_landmarks != ((m - 1) * 100) / max_landmarks;
      if(options_.callback && report && !options_.callback({"landmarks", m, max_landmarks})) {
        stopped_ = m < max_landmarks;
        break;
      }
    }
    finish_pending();
    return number_of_landmarks();
  }

  /// Whether the callback stopped the last `insert_landmarks()`.
  bool stopped() const { return stopped_; }
  /// The number of landmarks inserted.
  std::size_t number_of_landmarks() const { return table_.landmarks().size(); }
  /// The landmarks inserted, as point indices, in order.
  std::vector<std::size_t> landmarks() const
  {
    std::vector<std::size_t> out;
    for(std::size_t l : table_.landmarks()) out.push_back(renumbered_.original(l));
    return out;
  }
  /// The recorded steps, by increasing number of landmarks.
  const std::vector<Scale_step>& steps() const { return steps_; }
  /// The plateau of the steps so far (`finest_plateau()`).
  Betti_plateau plateau() const { return finest_plateau(steps_, rule_); }

  /*!
  The witness complex at recorded step `step`: kept when it is the last step
  of the plateau, else computed from scratch from the step's
  landmarks and relaxation.
  \pre `step < steps().size()`.
  */
  Complex complex_at(std::size_t step) const
  {
    CGAL_precondition(step < steps_.size());
    if(step == kept_step_) return kept_as_complex_ ? kept_complex_ : counts_.complex(kept_members_);
    return complex_from_scratch(steps_[step].landmarks, steps_[step].radius);
  }

  /// Everything `multiscale_witness_reconstruction()` returns: the steps, the
  /// plateau and runner-up, their warnings, the plateau's complex and the landmarks.
  Multiscale_result result() const&
  {
    const auto start = Clock::now();
    Multiscale_result r = result_without_complex();
    r.complex = plateau_complex(r.plateau);
    r.timings.plateau += seconds_since(start);
    return r;
  }

  /// The same, from an object about to go: its kept complex is moved, not copied.
  Multiscale_result result() &&
  {
    const auto start = Clock::now();
    Multiscale_result r = result_without_complex();
    if(kept_step_ == r.plateau.last_step && !steps_.empty() && kept_as_complex_) r.complex = std::move(kept_complex_);
    else r.complex = plateau_complex(r.plateau);
    r.timings.plateau += seconds_since(start);
    return r;
  }

  /// Where the time of the insertions so far went (the result's complex not included).
  const Multiscale_timings& timings() const { return timings_; }

private:
  using Clock = std::chrono::steady_clock;
  static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

  Multiscale_result result_without_complex() const
  {
    Multiscale_result r;
    r.steps = steps_;
    r.plateau = plateau();
    r.runner_up = runner_up_plateau(steps_, r.plateau, rule_);
    r.warnings = plateau_warnings(steps_, r.plateau, r.runner_up, max_dimension_,
                                  (std::min)(metric_.number_of_points(), options_.landmark_candidates), rule_);
    r.landmarks = landmarks();
    r.stopped = stopped_;
    r.timings = timings_;
    return r;
  }

  // The complex at the plateau's last step: kept if it was, else computed from scratch.
  Complex plateau_complex(const Betti_plateau& p) const
  {
    if(kept_step_ == p.last_step && !steps_.empty()) return kept_as_complex_ ? kept_complex_ : counts_.complex(kept_members_);
    return complex_from_scratch(p.landmarks_to, p.radius_to);
  }

  Complex complex_from_scratch(std::size_t m, double radius) const
  {
    const std::vector<std::size_t> all = landmarks();
    const std::vector<std::size_t> first(all.begin(), all.begin() + std::ptrdiff_t((std::min)(m, all.size())));
    const double value = std::isfinite(radius) ? options_.relaxation * radius : 0.;
    return internal::multiscale_complex_from_scratch(metric_, first, max_dimension_, options_, value);
  }

  // Inserts one landmark, recording the step if the schedule asks, or at
  // `max_landmarks` landmarks. A counted step's Betti numbers may be left
  // pending, found beside the next insertions (finish_pending()).
  bool insert(std::size_t max_landmarks)
  {
    if(!(radius_ > 0)) return false;
    const double chosen_radius = radius_;
    const std::uint32_t position = std::uint32_t(number_of_landmarks());
    auto start = Clock::now();
    table_.insert(next_, [&](std::size_t w, const std::vector<Landmark_distance>& before, const std::vector<Landmark_distance>& after) {
      if(!counting_ || contributions_.marked(w)) return;
      const double d = std::find_if(after.begin(), after.end(), [&](const Landmark_distance& e) { return e.landmark == position; })->distance;
      if(d <= internal::multiscale_reach(before, table_.list_size(), max_dimension_, options_, value_now_)) contributions_.mark(w);
    });
    landmark_vertices_.push_back(Vertex(renumbered_.original(next_)));
    timings_.nearest_landmark_lists += seconds_since(start);
    start = Clock::now();
    std::tie(next_, radius_) = table_.farthest();
    if(!is_landmark_.empty() && radius_ > 0) next_candidate();
    timings_.landmark_selection += seconds_since(start);
    const std::size_t n = metric_.number_of_points(), m = number_of_landmarks();
    if(position == 0 && n > 1 && radius_ == 0)  // (the points that may be landmarks: with witnesses added, the sample's)
      throw std::invalid_argument("all " + std::to_string((std::min)(n, options_.landmark_candidates)) + " points are at distance 0 from each other (identical, or "
                                  "too close for squared distances in double precision): nothing to reconstruct");
    if(internal::growth_due(options_.growth, m, recorded_at_) || m == max_landmarks || radius_ <= 0)
      record_step(chosen_radius);
    return true;
  }

  // With `landmark_candidates`: the farthest point `next_` stands for its
  // source, point `i mod n` of the `n` candidates (the layout of
  // tangent_plane_witnesses()), unless that one is a landmark already: then
  // the farthest candidate. The scale stays the farthest point's distance.
  void next_candidate()
  {
    is_landmark_[table_.landmarks().back()] = 1;
    const std::size_t n = options_.landmark_candidates, o = renumbered_.original(next_);
    if(o >= n) next_ = renumbered_.renumbered(o % n);
    if(!is_landmark_[next_]) return;
    const std::pair<std::size_t, double> c = table_.farthest_candidate();
    if(c.second > 0) next_ = c.first;
    else radius_ = -1;  // every candidate is a landmark (or at distance 0 from one): no insertion left
  }

  // The step just reached, of insertion radius `chosen_radius`.
  void record_step(double chosen_radius)
  {
    const auto start = Clock::now();
    const std::size_t n = metric_.number_of_points(), m = number_of_landmarks();
    const double value = std::isfinite(chosen_radius) ? options_.relaxation * chosen_radius : 0.;
    value_now_ = value;
    recorded_at_ = m;
    auto list = [&](std::size_t w) -> const std::vector<Landmark_distance>& { return table_.nearest(w); };
    auto enumerate = [&](const std::vector<Landmark_distance>& nearest, auto out) {
      internal::multiscale_witnessed(nearest, max_dimension_, options_, value, out);
    };
    if(m <= few_) {
      Complex c = few_landmarks_complex_.template complex<ConcurrencyTag>(n, m, list, enumerate, landmark_vertices_);
      const double cone = internal::cone_fraction(max_dimension_, c);
      timings_.complex_updates += seconds_since(start);
      const auto betti_start = Clock::now();
      std::vector<std::size_t> betti = Simplicial_complex_d::betti_numbers(c);
      timings_.betti_numbers += seconds_since(betti_start);
      record({m, chosen_radius, c.number_of_simplices(), std::move(betti), cone}, c, true);
      return;
    }
    if(!counting_) {  // every witness gives its part of the counts
      counting_ = true;
      for(std::size_t w = 0; w < n; ++w) contributions_.mark(w);
    }
    finish_pending();
    const auto update_start = Clock::now();
    auto vertex_of = [&](std::uint32_t p) { return Vertex(renumbered_.original(table_.landmarks()[p])); };
    contributions_.template shrink<ConcurrencyTag>(value, counts_);
    contributions_.template redo_marked<ConcurrencyTag>(list, vertex_of,
                                                        [&](std::uint32_t w, auto out) { enumerate(list(w), out); }, counts_);
    counts_.update_complex();
    const bool lazy = options_.complex == Multiscale_complex::lazy;
    if(lazy || options_.on_step) {
      Complex c = internal::multiscale_complex_of(counts_, landmark_vertices_, max_dimension_, options_);
      const double cone = internal::cone_fraction(max_dimension_, c);
      timings_.complex_updates += seconds_since(update_start);
      const auto betti_start = Clock::now();
      std::vector<std::size_t> betti = lazy ? Simplicial_complex_d::betti_numbers(c) : counts_.betti_numbers();
      timings_.betti_numbers += seconds_since(betti_start);
      record({m, chosen_radius, lazy ? c.number_of_simplices() : counts_.number_of_simplices(), std::move(betti), cone}, c);
    } else {
      pending_ = {m, chosen_radius, counts_.number_of_simplices(), {},
                  internal::cone_fraction(max_dimension_, [&](auto f) { counts_.for_each_member(f); })};
      has_pending_ = true;
      timings_.complex_updates += seconds_since(update_start);
      betti_task_.run([this] {
        const auto betti_start = Clock::now();
        pending_.betti_numbers = counts_.betti_numbers();
        pending_betti_seconds_ = seconds_since(betti_start);
      });
    }
  }

  // Records a step, the counts being those of its complex `c` (only built
  // for the lazy complex and `on_step`), unless it was found from scratch (`scratch`).
  void record(Scale_step step, Complex& c, bool scratch = false)
  {
    step.betti_numbers.resize(std::size_t(max_dimension_), 0);
    steps_.push_back(std::move(step));
    if(options_.on_step) options_.on_step(steps_.back(), c);
    const auto start = Clock::now();
    // The last step of the plateau so far is the final plateau's last
    // step, if that plateau ends here: keep this complex.
    if(plateau().last_step == steps_.size() - 1) {
      kept_step_ = steps_.size() - 1;
      kept_as_complex_ = options_.complex == Multiscale_complex::lazy || scratch;
      if(kept_as_complex_) kept_complex_ = std::move(c);
      else kept_members_ = counts_.members();
    }
    timings_.plateau += seconds_since(start);
  }

  void finish_pending()
  {
    if(!has_pending_) return;
    betti_task_.wait();
    timings_.betti_numbers += pending_betti_seconds_;
    has_pending_ = false;
    Complex unused;
    record(std::move(pending_), unused);
  }

  const Metric& metric_;
  int max_dimension_;
  internal::Multiscale_settings options_;
  Plateau_rule rule_;
  // The witnesses in an order of memory locality; vertices keep the user's indices.
  const internal::Renumbered_metric<Metric> renumbered_;
  Nearest_landmark_table<internal::Renumbered_metric<Metric>> table_;
  internal::Witness_counts counts_;  // how many witnesses give each simplex
  internal::Simplices_per_witness contributions_;
  // Steps of at most `few_` landmarks are found from scratch; the counts start after them.
  std::size_t few_;
  internal::Witnessed_landmark_sets few_landmarks_complex_;
  bool counting_ = false, stopped_ = false;
  std::vector<Scale_step> steps_;
  std::vector<Vertex> landmark_vertices_;
  std::vector<char> is_landmark_;  // with `landmark_candidates` only
  // The complex at the last step of the plateau so far (kept, not rebuilt).
  std::size_t kept_step_ = std::size_t(-1);
  internal::Witness_counts::Members kept_members_;
  Complex kept_complex_;
  bool kept_as_complex_ = false;  // kept_complex_, else kept_members_
  std::size_t next_ = 0, recorded_at_ = 0;  // point 0, in both numberings
  double radius_ = std::numeric_limits<double>::infinity();
  double value_now_ = std::numeric_limits<double>::infinity();  // relaxation of the last recorded step
  Scale_step pending_;
  bool has_pending_ = false;
  double pending_betti_seconds_ = 0;  // the pending Betti numbers' time, written by their task
  Multiscale_timings timings_;
  Simplicial_complex_d::internal::Background_task<ConcurrencyTag> betti_task_;  // destroyed (waited for) first
};

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_MULTISCALE_WITNESS_RECONSTRUCTION_H
