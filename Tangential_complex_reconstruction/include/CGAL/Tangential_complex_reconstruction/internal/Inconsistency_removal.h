// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Removal of inconsistencies, round after round: the vertices of the
// inconsistent simplices get new weights (the skyline of
// internal/Skyline_weights.h, or random) or positions, the stars they touch
// are recomputed (internal/Touched_stars.h), the inconsistencies are counted
// again. With a time limit, the rounds stop at four fifths of it (a round
// the deadline catches is undone); the repairs have their share of it (see
// repair_deadline()), and the moves stop once they no longer help.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_INCONSISTENCY_REMOVAL_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_INCONSISTENCY_REMOVAL_H

#include <CGAL/Tangential_complex_reconstruction/Inconsistency_removal_strategy.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_pass_impl.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Removal_types.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Rim_inconsistencies.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Skyline_weights.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_consistency.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_repair.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Touched_stars.h>

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Progress.h>
#include <CGAL/Simplicial_complex_d/internal/Angular_gap.h>
#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>
#include <CGAL/Simplicial_complex_d/internal/Random_source.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

template <class ConcurrencyTag>
class Inconsistency_remover
{
  using Clock = std::chrono::steady_clock;
  using Search = Simplicial_complex_d::Neighbor_search_d;

public:
  Inconsistency_remover(Star_set& set, const Removal_settings& settings,
                        Simplicial_complex_d::internal::Progress_reporter& progress)
    : s_(set), settings_(settings), progress_(progress), attempts_(set.size(), 0),
      max_weight_(max_weight(set, settings.omega)), touched_(set, max_weight_)
  {
    max_move_ = std::sqrt(max_weight_);  // moves are capped likewise
  }

  // Defined below the class, not inline: a project that compiles it once
  // can make it extern (see Star_pass_impl.h).
  Removal_outcome run();

private:
  // Weight ranges are capped at omega^2 times the 99th percentile of l_p^2:
  // the certificates hold against the largest weight, which one isolated
  // point would otherwise make large for all.
  static double max_weight(const Star_set& s, double omega)
  {
    std::vector<double> l2(s.nearest_squared_distance);
    std::nth_element(l2.begin(), l2.begin() + std::ptrdiff_t(l2.size() * 99 / 100), l2.end());
    return omega * omega * l2[l2.size() * 99 / 100];
  }

  struct Snapshot
  {
    Simplicial_complex_d::Point_cloud_d points;
    std::vector<std::vector<std::uint32_t>> stars;
    std::vector<double> max_squared_radius, squared_weights;
    std::vector<char> truncated;
    std::vector<std::uint32_t> inconsistent;
    bool moving;
  };

  // The automatic strategy leaves the skyline for moves once three rounds
  // have removed less than a tenth of the inconsistencies.
  Inconsistency_removal_strategy current_strategy()
  {
    if(settings_.strategy != Inconsistency_removal_strategy::automatic) return settings_.strategy;
    if(!moving_ && stalled()) {
      moving_ = true;
      moves_started_ = counts_.size();
      best_ = snapshot(false);
    }
    return moving_ ? Inconsistency_removal_strategy::perturb_positions : Inconsistency_removal_strategy::skyline_weights;
  }

  // The last three rounds removed less than a tenth of the inconsistencies.
  bool stalled() const
  {
    const std::size_t r = counts_.size();
    return r >= 4 && counts_[r - 1] * 10 > counts_[r - 4] * 9;
  }

  // Repairs the regions left inconsistent until `deadline` seconds after the
  // start (when there is a time limit); keeps the result if it leaves
  // nothing, or if `keep_partial`. Returns whether nothing is left.
  bool repair(Removal_outcome& outcome, bool keep_partial, double deadline)
  {
    auto in_time = [this, deadline] { return before(deadline); };
    const Clock::time_point started = Clock::now();
    std::vector<std::vector<std::uint32_t>> stars = s_.stars;
    // Without the closed hint, the rim inconsistencies of partial stars go first.
    std::vector<std::uint32_t> inconsistent = s_.inconsistent;
    const Rim_resolution rim = settings_.closed_manifold
                                 ? Rim_resolution()
                                 : resolve_rim_inconsistencies(stars, s_.truncated, std::size_t(s_.k) + 1, inconsistent);
    // Which regions reach the sample's boundary (k = 2): where its points look like boundary points.
    Repair_settings repair_settings{settings_.closed_manifold, &s_.truncated, keep_partial, &s_.squared_spacing};
    if(s_.k == 2)
      repair_settings.looks_like_boundary = [this](std::uint32_t v) {
        return Simplicial_complex_d::internal::looks_like_boundary_point(s_.points, *search_, v);
      };
    // Regions, and retriangulations (the repair's costly last try), stop at the deadline.
    Star_repair repairer(s_.points, stars, s_.k, [this, in_time] { return progress_.poll() && in_time(); }, in_time,
                         repair_settings);
    Repair_outcome result = repairer.run<ConcurrencyTag>(inconsistent);
    outcome.repair_seconds += std::chrono::duration<double>(Clock::now() - started).count();
    if(!progress_.poll()) throw Simplicial_complex_d::Cancelled("inconsistencies");
    std::vector<std::uint32_t> left = inconsistent_simplices<ConcurrencyTag>(stars, std::size_t(s_.k) + 1);
    if(!left.empty() && !keep_partial) return false;
    outcome.inconsistent_before_repair = s_.inconsistent.size() / (std::size_t(s_.k) + 1);
    outcome.rim = rim;
    outcome.repair = result;
    s_.stars.swap(stars);
    s_.inconsistent.swap(left);
    const std::size_t removed = counts_.front() - (std::min)(counts_.front(), s_.inconsistent.size() / (std::size_t(s_.k) + 1));
    if(removed > reported_) { progress_.advance(removed - reported_); reported_ = removed; }
    return s_.inconsistent.empty();
  }

  // The moves of the automatic strategy stop when the last `moves_window`
  // rounds brought the fewest inconsistencies so far down by less than a
  // tenth: moves are random, and where they keep failing (creases, details
  // finer than the sample) more rounds only spend the time limit.
  // With a time limit they also stop when `moves_stall_seconds` have passed
  // since the moves began or last brought it down by a tenth (after 5
  // rounds): on large samples a round takes seconds, and 20 of them the
  // whole limit.
  static constexpr std::size_t moves_window = 20;
  static constexpr double moves_stall_seconds = 4;
  bool moves_stalled()
  {
    if(!moving_ || settings_.strategy != Inconsistency_removal_strategy::automatic) return false;
    const std::size_t r = counts_.size();
    const std::size_t best = *std::min_element(counts_.begin(), counts_.end());
    if(r == moves_started_ + 1 || best * 10 <= progress_mark_ * 9) {
      progress_mark_ = best;
      progress_mark_time_ = Clock::now();
    }
    if(settings_.time_limit_seconds > 0 && r >= moves_started_ + 5 &&
       std::chrono::duration<double>(Clock::now() - progress_mark_time_).count() > moves_stall_seconds)
      return true;
    if(r < moves_started_ + moves_window) return false;
    const auto best_before = *std::min_element(counts_.begin(), counts_.end() - std::ptrdiff_t(moves_window));
    const auto best_now = *std::min_element(counts_.begin(), counts_.end());
    return best_now * 10 > best_before * 9;
  }

  // Once the automatic strategy moves points, its best state so far is kept:
  // moves can make things worse where weights had done well.
  std::unique_ptr<Snapshot> snapshot(bool moved) const
  {
    return std::make_unique<Snapshot>(
      Snapshot{s_.points, s_.stars, s_.max_squared_radius, s_.squared_weights, s_.truncated, s_.inconsistent, moved});
  }

  void keep_if_best()
  {
    if(moving_ && s_.inconsistent.size() < best_->inconsistent.size()) best_ = snapshot(true);
  }

  // A repair that leaves anything is a failure (its work is dropped unless
  // it is the last): a try within the rounds gets a sixtieth of the time
  // limit, the last one a twelfth (at least a second each), so that where
  // regions cannot be repaired the removal ends soon (on CGAL's meshes at
  // 10^4 points, a partial answer in seconds, not at the limit).
  static constexpr double try_repair_share = 1. / 60, last_repair_share = 1. / 12;
  double repair_deadline(double share) const
  {
    const double now = std::chrono::duration<double>(Clock::now() - start_).count();
    return (std::min)(settings_.time_limit_seconds, now + (std::max)(1., share * settings_.time_limit_seconds));
  }

  // Whether `deadline` seconds since the start have not passed yet (always true without a time limit).
  bool before(double deadline) const
  {
    return settings_.time_limit_seconds <= 0 || std::chrono::duration<double>(Clock::now() - start_).count() < deadline;
  }

  double weight_range(std::uint32_t p) const
  {
    return (std::min)(settings_.omega * settings_.omega * s_.nearest_squared_distance[p], max_weight_);
  }

  std::vector<std::uint32_t> perturb_weights(const std::vector<std::uint32_t>& q)
  {
    for(std::uint32_t p : q) {
      Simplicial_complex_d::internal::Random_source random(
        Simplicial_complex_d::internal::mixed_seed(settings_.seed, p, ++attempts_[p]));
      s_.squared_weights[p] = weight_range(p) * random.uniform();
    }
    return q;
  }

  // Moves each point of q from its original position, uniformly in the ball
  // of radius omega l_p of its tangent space.
  void perturb_positions(const std::vector<std::uint32_t>& q)
  {
    const std::size_t D = s_.points.dimension();
    const std::size_t k = std::size_t(s_.k);
    std::vector<double> g(k);
    for(std::uint32_t p : q) {
      Simplicial_complex_d::internal::Random_source random(
        Simplicial_complex_d::internal::mixed_seed(settings_.seed, p, ++attempts_[p]));
      double norm = 0;
      for(double& x : g) { x = random.normal(); norm += x * x; }
      const double radius = (std::min)(settings_.omega * std::sqrt(s_.nearest_squared_distance[p]), max_move_) *
                            std::pow(random.uniform(), 1. / double(k)) / (std::sqrt(norm) + 1e-300);
      const double* basis = s_.bases.data() + std::size_t(p) * D * k;
      double* x = s_.points.point_data(p);
      const double* x0 = s_.original().point(p);
      for(std::size_t c = 0; c < D; ++c) {
        x[c] = x0[c];
        for(std::size_t j = 0; j < k; ++j) x[c] += radius * g[j] * basis[j * D + c];
      }
    }
  }

  // Recomputes the stars of `subset` with the current weights and positions;
  // false, no star changed, when the rounds' deadline comes first.
  bool recompute(const std::vector<std::uint32_t>& subset)
  {
    Star_pass_input in = star_pass_input(s_, *search_, 0);
    in.squared_weights = &s_.squared_weights;
    in.max_squared_weight = max_weight_;
    std::vector<Star_pass_output> out(subset.size());
    // Asked at every star, so that a long round stops soon after the deadline.
    Simplicial_complex_d::internal::Progress_reporter quiet(poll_, "stars", subset.size(), 1);
    star_pass<ConcurrencyTag>(in, &subset, s_.bases, out, quiet);  // tangent spaces given: bases not written
    if(quiet.cancelled()) {
      if(!progress_.poll()) throw Simplicial_complex_d::Cancelled("inconsistencies");
      return false;
    }
    for(std::size_t j = 0; j < subset.size(); ++j) {
      s_.stars[subset[j]] = std::move(out[j].star.simplices);
      s_.max_squared_radius[subset[j]] = reach_of_star(out[j]);
      s_.truncated[subset[j]] = out[j].star.truncated;
      touched_.forget(subset[j]);
    }
    return true;
  }

  // One round of the weight assignment on the points of q, but none in the
  // star of one chosen before (their weights are then chosen independently);
  // the points given a new weight go to `chosen`. False, no weight changed,
  // when the rounds' deadline comes first.
  bool skyline_round(const std::vector<std::uint32_t>& q, std::vector<std::uint32_t>& chosen)
  {
    std::vector<char> blocked(s_.size(), 0);
    for(std::uint32_t p : q) {
      if(blocked[p]) continue;
      chosen.push_back(p);
      for(std::uint32_t v : s_.link_of(p)) blocked[v] = 1;
    }
    std::vector<double> new_weight(chosen.size());
    std::atomic<bool> late{false};
    Simplicial_complex_d::internal::parallel_for<ConcurrencyTag>(chosen.size(), [&](std::size_t c) {
      if(late.load(std::memory_order_relaxed)) return;
      if(!before(rounds_deadline_)) { late = true; return; }
      new_weight[c] = skyline_weight(s_, chosen[c], weight_range(chosen[c]));
    }, 4);
    if(late) return false;
    // Where the skyline keeps the weight the point already has, its
    // candidates miss what is wrong there: a random weight instead.
    std::vector<std::uint32_t> stuck;
    for(std::size_t c = 0; c < chosen.size(); ++c) {
      if(new_weight[c] == s_.squared_weights[chosen[c]]) stuck.push_back(chosen[c]);
      else s_.squared_weights[chosen[c]] = new_weight[c];
    }
    perturb_weights(stuck);
    return true;
  }

  // One round on the vertices of the inconsistent simplices; false when the
  // rounds' deadline cut it short, their weights and positions then put
  // back as they were (the round's stars are dropped; no round follows).
  bool round(Removal_outcome& outcome)
  {
    const std::size_t width = std::size_t(s_.k) + 1, D = s_.points.dimension();
    std::vector<std::uint32_t> q(s_.inconsistent);
    std::sort(q.begin(), q.end());
    q.erase(std::unique(q.begin(), q.end()), q.end());
    std::vector<double> weights_before(q.size()), positions_before;
    for(std::size_t j = 0; j < q.size(); ++j) weights_before[j] = s_.squared_weights[q[j]];
    auto undo = [&] {
      for(std::size_t j = 0; j < q.size(); ++j) s_.squared_weights[q[j]] = weights_before[j];
      for(std::size_t j = 0; j < positions_before.size() / (std::max<std::size_t>)(D, 1); ++j)
        std::copy_n(positions_before.data() + j * D, D, s_.points.point_data(q[j]));
      if(!positions_before.empty()) search_ = std::make_unique<Search>(s_.points);
      return false;
    };
    std::vector<std::uint32_t> changed;
    std::vector<std::uint32_t> affected;
    const Inconsistency_removal_strategy strategy = current_strategy();
    if(strategy == Inconsistency_removal_strategy::skyline_weights && !skyline_round(q, changed)) return undo();
    const std::function<bool()> in_time = [this] { return before(rounds_deadline_); };
    if(strategy != Inconsistency_removal_strategy::perturb_positions) {
      if(changed.empty()) changed = perturb_weights(q);
      affected = touched_.touched_by(*search_, changed, true, true, in_time);
      if(touched_.stopped()) return undo();
    } else {
      affected = touched_.touched_by(*search_, q, true, false, in_time);  // stars the points leave
      if(touched_.stopped()) return undo();
      for(std::uint32_t p : q) positions_before.insert(positions_before.end(), s_.points.point(p), s_.points.point(p) + D);
      perturb_positions(q);
      search_ = std::make_unique<Search>(s_.points);
      std::vector<std::uint32_t> more = touched_.touched_by(*search_, q, false, true, in_time);  // and those they break where they land
      if(touched_.stopped()) return undo();
      affected.insert(affected.end(), more.begin(), more.end());
      std::sort(affected.begin(), affected.end());
      affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
      changed = q;
    }
    if(!recompute(affected)) return undo();
    s_.inconsistent = inconsistent_simplices<ConcurrencyTag>(s_.stars, width);
    counts_.push_back(s_.inconsistent.size() / width);
    if(settings_.strategy == Inconsistency_removal_strategy::automatic) keep_if_best();
    ++outcome.rounds;
    outcome.changed_points += changed.size();
    outcome.recomputed_stars += affected.size();
    return true;
  }

  Star_set& s_;
  Clock::time_point start_ = Clock::now();
  Removal_settings settings_;
  // The rounds stop at four fifths of the time limit: the last repair has the rest.
  double rounds_deadline_ = settings_.time_limit_seconds * (settings_.repair ? 0.8 : 1.);
  Simplicial_complex_d::internal::Progress_reporter& progress_;
  std::vector<std::uint32_t> attempts_;
  std::unique_ptr<Search> search_;
  double max_weight_ = 0, max_move_ = 0;
  Touched_stars<ConcurrencyTag> touched_;
  std::vector<std::size_t> counts_;                // inconsistent simplices after each round
  bool moving_ = false;                            // the automatic strategy moves points
  std::size_t moves_started_ = 0;                  // counts_.size() when it began to
  std::size_t progress_mark_ = 0;                  // the fewest inconsistencies when the moves last cut them by a tenth
  Clock::time_point progress_mark_time_;           // and when
  std::size_t repair_tried_at_ = std::size_t(-1);  // inconsistent simplices at the last repair that failed
  std::size_t reported_ = 0;                       // progress: inconsistent simplices removed
  std::unique_ptr<Snapshot> best_;  // the best state since the automatic strategy began to move points
  // Recomputations report through the rounds, but ask whether to go on (and whether there is still time).
  Simplicial_complex_d::Progress_callback poll_ = [this](const Simplicial_complex_d::Progress&) {
    return progress_.poll() && before(rounds_deadline_);
  };
};

template <class ConcurrencyTag>
Removal_outcome Inconsistency_remover<ConcurrencyTag>::run()
{
  const auto start = start_ = Clock::now();
  Removal_outcome outcome;
  search_ = std::make_unique<Search>(s_.points);
  const std::size_t width = std::size_t(s_.k) + 1;
  counts_.push_back(s_.inconsistent.size() / width);
  double last_round_seconds = 0;
  while(!s_.inconsistent.empty() && outcome.rounds < settings_.max_rounds) {
    if(!progress_.poll()) throw Simplicial_complex_d::Cancelled("inconsistencies");  // rounds may remove nothing
    // After the first round, and whenever the rounds have halved the
    // inconsistencies since the last try, a repair that leaves nothing ends
    // the removal (it fails on regions too large).
    const std::size_t now = s_.inconsistent.size() / width;
    if(settings_.repair && outcome.rounds > 0 && 2 * now <= repair_tried_at_) {
      repair_tried_at_ = now;
      if(repair(outcome, false, repair_deadline(try_repair_share))) break;
    }
    // Stop when another round as long as the last one would pass the rounds' deadline.
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if(settings_.time_limit_seconds > 0 && elapsed + last_round_seconds > rounds_deadline_) {
      outcome.time_limit_reached = true;
      break;
    }
    const auto round_start = Clock::now();
    if(!round(outcome)) {
      outcome.time_limit_reached = outcome.round_undone = true;
      break;
    }
    const std::size_t removed = counts_.front() - (std::min)(counts_.front(), *std::min_element(counts_.begin(), counts_.end()));
    if(removed > reported_) { progress_.advance(removed - reported_); reported_ = removed; }
    last_round_seconds = std::chrono::duration<double>(Clock::now() - round_start).count();
    if(moves_stalled()) {
      outcome.moves_stalled = true;
      break;
    }
  }
  if(best_ && best_->inconsistent.size() < s_.inconsistent.size()) {  // moves made it worse: back to the best
    s_.points = best_->points;
    s_.stars = best_->stars;
    s_.max_squared_radius = best_->max_squared_radius;
    s_.truncated = best_->truncated;
    s_.squared_weights = best_->squared_weights;
    s_.inconsistent = best_->inconsistent;
    moving_ = best_->moving;
  }
  // The last repair keeps what it could fill; it stops at the time limit.
  if(settings_.repair && !s_.inconsistent.empty()) repair(outcome, true, repair_deadline(last_repair_share));
  if(outcome.repair.untried_regions > 0) outcome.time_limit_reached = true;
  outcome.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  outcome.moved_points = moving_ || settings_.strategy == Inconsistency_removal_strategy::perturb_positions;
  return outcome;
}

// Declared in internal/Removal_types.h.
template <class ConcurrencyTag>
Removal_outcome remove_inconsistencies_of(Star_set& set, const Removal_settings& settings,
                                          Simplicial_complex_d::internal::Progress_reporter& progress)
{
  return Inconsistency_remover<ConcurrencyTag>(set, settings, progress).run();
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_INCONSISTENCY_REMOVAL_H
