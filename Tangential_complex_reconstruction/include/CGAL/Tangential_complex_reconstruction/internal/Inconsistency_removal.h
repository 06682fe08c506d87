// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Removal of inconsistencies, round after round: the vertices of the
// inconsistent simplices get new weights (or positions), the stars they can
// change are recomputed (a star changes only through points closer than its
// certified radius), the inconsistencies are counted again.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_INCONSISTENCY_REMOVAL_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_INCONSISTENCY_REMOVAL_H

#include <CGAL/Tangential_complex_reconstruction/Inconsistency_removal_strategy.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Flip_weight.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Local_star_dispatch.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Power_centre.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Skyline.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_consistency.h>

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Progress.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>
#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>
#include <CGAL/Simplicial_complex_d/internal/Random_source.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// The stars and what they depend on, owned by the tangential complex.
struct Star_state
{
  Simplicial_complex_d::Point_cloud_d& points;     // current positions
  const Simplicial_complex_d::Point_cloud_d& original;
  std::vector<double>& bases;                       // D x k per point (not written: given to the star pass)
  std::vector<std::vector<std::uint32_t>>& stars;
  std::vector<double>& max_squared_radius;          // of each star's cells
  std::vector<double>& squared_weights;
  const std::vector<double>& nearest_squared_distance;  // l_p^2
  std::vector<std::uint32_t>& inconsistent;
  int k;
  std::size_t initial_neighbors;
};

struct Removal_settings
{
  Inconsistency_removal_strategy strategy = Inconsistency_removal_strategy::automatic;
  double omega = 0.45;  // relative amplitude omega_0 of weights and moves, < 1/2
  std::uint64_t seed = 0;
  double time_limit_seconds = 0;  // 0: none
  std::size_t max_rounds = 1000;
};

struct Removal_outcome
{
  std::size_t rounds = 0, changed_points = 0, recomputed_stars = 0;
  bool time_limit_reached = false, moved_points = false;
  double seconds = 0;
};

template <class ConcurrencyTag>
class Inconsistency_remover
{
  using Clock = std::chrono::steady_clock;
  using Search = Simplicial_complex_d::Neighbor_search_d;

public:
  Inconsistency_remover(Star_state& state, const Removal_settings& settings,
                        Simplicial_complex_d::internal::Progress_reporter& progress)
    : s_(state), settings_(settings), progress_(progress), attempts_(state.points.size(), 0),
      cell_centres_(state.points.size()), centres_valid_(state.points.size(), 0)
  {
    // Weight ranges are capped at the 99th percentile of omega^2 l_p^2: the
    // certificates hold against the largest weight, which one isolated point
    // would otherwise make large for all.
    std::vector<double> l2(s_.nearest_squared_distance);
    std::nth_element(l2.begin(), l2.begin() + std::ptrdiff_t(l2.size() * 99 / 100), l2.end());
    const double max_l2 = l2[l2.size() * 99 / 100];
    max_weight_ = settings_.omega * settings_.omega * max_l2;
    max_move_ = settings_.omega * std::sqrt(max_l2);  // moves are capped likewise
  }

  Removal_outcome run()
  {
    const auto start = Clock::now();
    Removal_outcome outcome;
    search_ = std::make_unique<Search>(s_.points);
    const std::size_t width = std::size_t(s_.k) + 1;
    counts_.push_back(s_.inconsistent.size() / width);
    while(!s_.inconsistent.empty() && outcome.rounds < settings_.max_rounds) {
      if(progress_.cancelled()) throw Simplicial_complex_d::Cancelled("inconsistencies");
      if(settings_.time_limit_seconds > 0 &&
         std::chrono::duration<double>(Clock::now() - start).count() > settings_.time_limit_seconds) {
        outcome.time_limit_reached = true;
        break;
      }
      std::vector<std::uint32_t> q(s_.inconsistent);
      std::sort(q.begin(), q.end());
      q.erase(std::unique(q.begin(), q.end()), q.end());
      std::vector<std::uint32_t> changed;
      std::vector<std::uint32_t> affected;
      const Inconsistency_removal_strategy strategy = current_strategy();
      if(strategy == Inconsistency_removal_strategy::skyline_weights) changed = skyline_round(q);
      if(strategy != Inconsistency_removal_strategy::perturb_positions) {
        if(changed.empty()) changed = perturb_weights(q);
        affected = touched_stars(changed, true, true);
      } else {
        affected = touched_stars(q, true, false);  // stars the points leave
        perturb_positions(q);
        search_ = std::make_unique<Search>(s_.points);
        std::vector<std::uint32_t> more = touched_stars(q, false, true);  // and those they break where they land
        affected.insert(affected.end(), more.begin(), more.end());
        std::sort(affected.begin(), affected.end());
        affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
        changed = q;
      }
      recompute(affected);
      s_.inconsistent = inconsistent_simplices(s_.stars, width);
      counts_.push_back(s_.inconsistent.size() / width);
      if(settings_.strategy == Inconsistency_removal_strategy::automatic) keep_if_best();
      ++outcome.rounds;
      outcome.changed_points += changed.size();
      outcome.recomputed_stars += affected.size();
      const std::size_t removed = counts_.front() - (std::min)(counts_.front(), *std::min_element(counts_.begin(), counts_.end()));
      if(removed > reported_) { progress_.advance(removed - reported_); reported_ = removed; }
    }
    if(best_ && best_->inconsistent.size() < s_.inconsistent.size()) {  // moves made it worse: back to the best
      s_.points = best_->points;
      s_.stars = best_->stars;
      s_.max_squared_radius = best_->max_squared_radius;
      s_.squared_weights = best_->squared_weights;
      s_.inconsistent = best_->inconsistent;
      moving_ = best_->moving;
    }
    outcome.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    outcome.moved_points = moving_ || settings_.strategy == Inconsistency_removal_strategy::perturb_positions;
    return outcome;
  }

private:
  struct Snapshot
  {
    Simplicial_complex_d::Point_cloud_d points;
    std::vector<std::vector<std::uint32_t>> stars;
    std::vector<double> max_squared_radius, squared_weights;
    std::vector<std::uint32_t> inconsistent;
    bool moving;
  };

  // The automatic strategy leaves the skyline for moves once three rounds
  // have removed less than a tenth of the inconsistencies.
  Inconsistency_removal_strategy current_strategy()
  {
    if(settings_.strategy != Inconsistency_removal_strategy::automatic) return settings_.strategy;
    const std::size_t r = counts_.size();
    if(!moving_ && r >= 4 && counts_[r - 1] * 10 > counts_[r - 4] * 9) {
      moving_ = true;
      best_ = snapshot(false);
    }
    return moving_ ? Inconsistency_removal_strategy::perturb_positions : Inconsistency_removal_strategy::skyline_weights;
  }

  // Once the automatic strategy moves points, its best state so far is kept:
  // moves can make things worse where weights had done well.
  std::unique_ptr<Snapshot> snapshot(bool moved) const
  {
    return std::make_unique<Snapshot>(
      Snapshot{s_.points, s_.stars, s_.max_squared_radius, s_.squared_weights, s_.inconsistent, moved});
  }

  void keep_if_best()
  {
    if(moving_ && s_.inconsistent.size() < best_->inconsistent.size()) best_ = snapshot(true);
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
      const double* x0 = s_.original.point(p);
      for(std::size_t c = 0; c < D; ++c) {
        x[c] = x0[c];
        for(std::size_t j = 0; j < k; ++j) x[c] += radius * g[j] * basis[j * D + c];
      }
    }
  }

  // The stars that the points of `changed` touch: those with one of them as
  // a vertex (`vertices`), or whose cells one of them breaks, with its
  // present weight and position (`conflicts`). A star neither holds is
  // unchanged: its cells stay regular, and they already cover a
  // neighbourhood of its point.
  std::vector<std::uint32_t> touched_stars(const std::vector<std::uint32_t>& changed, bool vertices, bool conflicts)
  {
    const std::size_t n = s_.points.size();
    std::vector<double> radius(n), finite;
    for(std::size_t p = 0; p < n; ++p) {
      const double r2 = s_.max_squared_radius[p];
      radius[p] = std::sqrt((std::max)(0., r2 + s_.squared_weights[p])) + std::sqrt((std::max)(0., r2 + max_weight_));
      if(std::isfinite(radius[p])) finite.push_back(radius[p]);
    }
    // Stars wider than `cap` are checked one by one, the others found by range queries.
    double cap = 0;
    if(!finite.empty()) {
      std::nth_element(finite.begin(), finite.begin() + std::ptrdiff_t(finite.size() * 9 / 10), finite.end());
      cap = 2 * finite[finite.size() * 9 / 10];
    }
    std::vector<std::uint32_t> wide;
    for(std::uint32_t p = 0; p < n; ++p)
      if(!(radius[p] <= cap)) wide.push_back(p);
    std::vector<std::vector<std::uint32_t>> candidates(changed.size());
    Simplicial_complex_d::internal::parallel_for<ConcurrencyTag>(changed.size(), [&](std::size_t c) {
      const std::uint32_t q = changed[c];
      for(const auto& nb : search_->neighbors_within_squared_radius(q, cap * cap))
        if(nb.squared_distance < radius[nb.index] * radius[nb.index]) candidates[c].push_back(nb.index);
      for(std::uint32_t p : wide)
        if(p != q && search_->squared_distance(p, q) < radius[p] * radius[p]) candidates[c].push_back(p);
    }, 16);
    if(conflicts) {
      std::vector<std::uint32_t> need;
      for(const auto& list : candidates)
        for(std::uint32_t p : list)
          if(!centres_valid_[p]) { centres_valid_[p] = 2; need.push_back(p); }
      Simplicial_complex_d::internal::parallel_for<ConcurrencyTag>(need.size(), [&](std::size_t j) {
        compute_cell_centres(need[j]);
      }, 16);
    }
    const std::size_t width = std::size_t(s_.k) + 1, D = s_.points.dimension();
    Simplicial_complex_d::internal::parallel_for<ConcurrencyTag>(changed.size(), [&](std::size_t c) {
      const std::uint32_t q = changed[c];
      const double wq = s_.squared_weights[q];
      Eigen::Map<const Eigen::VectorXd> xq(s_.points.point(q), Eigen::Index(D));
      std::vector<std::uint32_t> kept{q};
      for(std::uint32_t p : candidates[c]) {
        const std::vector<std::uint32_t>& star = s_.stars[p];
        bool hit = vertices && std::find(star.begin(), star.end(), q) != star.end();
        if(!hit && conflicts) {
          const std::vector<double>& cells = cell_centres_[p];
          for(std::size_t i = 0; i < cells.size() && !hit; i += D + 1) {
            const double r2 = cells[i + D];
            if(!std::isfinite(r2)) { hit = true; break; }
            const double power = (Eigen::Map<const Eigen::VectorXd>(cells.data() + i, Eigen::Index(D)) - xq).squaredNorm() - wq;
            hit = power < r2 + 1e-9 * (std::abs(r2) + std::abs(power));  // ties count as hits
          }
        }
        if(hit) kept.push_back(p);
      }
      (void)width;
      candidates[c].swap(kept);
    }, 16);
    std::vector<std::uint32_t> out;
    for(const auto& list : candidates) out.insert(out.end(), list.begin(), list.end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // The power centres (D coordinates, then the squared radius) of the cells of the star of p.
  void compute_cell_centres(std::uint32_t p)
  {
    const std::size_t D = s_.points.dimension(), width = std::size_t(s_.k) + 1;
    Eigen::Map<const Eigen::MatrixXd> basis(s_.bases.data() + std::size_t(p) * D * std::size_t(s_.k), Eigen::Index(D), s_.k);
    std::vector<double>& cells = cell_centres_[p];
    cells.clear();
    const std::vector<std::uint32_t>& star = s_.stars[p];
    for(std::size_t i = 0; i < star.size(); i += width) {
      Power_centre c = power_centre_on_plane(s_.points, s_.squared_weights, star.data() + i, s_.k, s_.points.point(p), basis);
      if(c.centre.size() == 0) c.centre = Eigen::VectorXd::Zero(Eigen::Index(D));
      cells.insert(cells.end(), c.centre.data(), c.centre.data() + D);
      cells.push_back(c.squared_radius);
    }
    centres_valid_[p] = 1;
  }

  // Recomputes the stars of `subset` with the current weights and positions.
  void recompute(const std::vector<std::uint32_t>& subset)
  {
    Star_pass_input in{s_.points, *search_, s_.k, 0, s_.initial_neighbors};
    in.squared_weights = &s_.squared_weights;
    in.max_squared_weight = max_weight_;
    std::vector<Star_pass_output> out(subset.size());
    Simplicial_complex_d::internal::Progress_reporter quiet(no_callback_, "stars", subset.size());
    star_pass<ConcurrencyTag>(in, &subset, s_.bases, out, quiet);  // tangent spaces given: bases not written
    for(std::size_t j = 0; j < subset.size(); ++j) {
      s_.stars[subset[j]] = std::move(out[j].star.simplices);
      s_.max_squared_radius[subset[j]] = out[j].star.complete ? out[j].star.max_squared_radius
                                                              : std::numeric_limits<double>::infinity();
      centres_valid_[subset[j]] = 0;
    }
  }

  std::vector<std::uint32_t> link_of(std::uint32_t q) const
  {
    std::vector<std::uint32_t> link(s_.stars[q]);
    std::sort(link.begin(), link.end());
    link.erase(std::unique(link.begin(), link.end()), link.end());
    return link;
  }

  // One round of the weight assignment on a set of the points of q no two of
  // which are in each other's stars; returns the points whose weight changed.
  std::vector<std::uint32_t> skyline_round(const std::vector<std::uint32_t>& q)
  {
    const std::size_t n = s_.points.size();
    std::vector<char> blocked(n, 0);
    std::vector<std::uint32_t> chosen;
    for(std::uint32_t p : q) {
      if(blocked[p]) continue;
      chosen.push_back(p);
      for(std::uint32_t v : link_of(p)) blocked[v] = 1;
    }
    std::vector<double> new_weight(chosen.size());
    Simplicial_complex_d::internal::parallel_for<ConcurrencyTag>(chosen.size(), [&](std::size_t c) {
      new_weight[c] = skyline_weight(chosen[c], configurations_around(chosen[c]));
    }, 4);
    // Where the skyline keeps the weight the point already has, its
    // candidates miss what is wrong there: a random weight instead.
    std::vector<std::uint32_t> stuck;
    for(std::size_t c = 0; c < chosen.size(); ++c) {
      if(new_weight[c] == s_.squared_weights[chosen[c]]) stuck.push_back(chosen[c]);
      else s_.squared_weights[chosen[c]] = new_weight[c];
    }
    perturb_weights(stuck);
    return chosen;
  }

  // The configurations of k + 2 points, p among them, that the stars around
  // p flip as p's weight varies: pairs of cells sharing a facet in the star
  // of p or of a vertex of its link (a facet of a star cell opposite its
  // point is shared in the stars of the facet's vertices). Sorted, flat.
  std::vector<std::uint32_t> configurations_around(std::uint32_t p) const
  {
    const std::size_t width = std::size_t(s_.k) + 1;
    std::vector<std::uint32_t> taus, stars = link_of(p), tau(width + 1);
    if(stars.empty()) stars.push_back(p);
    for(std::uint32_t r : stars) {
      const std::vector<std::uint32_t>& star = s_.stars[r];
      for(std::size_t a = 0; a < star.size(); a += width)
        for(std::size_t b = a + width; b < star.size(); b += width) {
          if(!union_of_adjacent(star.data() + a, star.data() + b, width, tau.data())) continue;
          if(std::binary_search(tau.begin(), tau.end(), p)) taus.insert(taus.end(), tau.begin(), tau.end());
        }
    }
    sort_flat_simplices(taus, width + 1);
    taus.erase(unique_flat(taus, width + 1), taus.end());
    return taus;
  }

  // Writes the union of two sorted cells into tau when they share a facet
  // (their union has k + 2 vertices).
  static bool union_of_adjacent(const std::uint32_t* a, const std::uint32_t* b, std::size_t width, std::uint32_t* tau)
  {
    std::size_t i = 0, j = 0, t = 0;
    while(i < width || j < width) {
      if(t == width + 1) return false;
      if(j == width || (i < width && a[i] < b[j])) tau[t++] = a[i++];
      else if(i == width || b[j] < a[i]) tau[t++] = b[j++];
      else { tau[t++] = a[i++]; ++j; }
    }
    return t == width + 1;
  }

  // The weight of p at the highest point of the skyline of the configurations taus.
  double skyline_weight(std::uint32_t p, const std::vector<std::uint32_t>& taus) const
  {
    const std::size_t D = s_.points.dimension(), tau_width = std::size_t(s_.k) + 2;
    const Eigen::Index k = s_.k;
    std::vector<Weight_interval> intervals;
    for(std::size_t t = 0; t < taus.size(); t += tau_width) {
      const std::uint32_t* tau = taus.data() + t;
      double low = std::numeric_limits<double>::infinity(), high = -low;
      for(std::size_t i = 0; i < tau_width; ++i) {
        Eigen::Map<const Eigen::MatrixXd> basis(s_.bases.data() + std::size_t(tau[i]) * D * std::size_t(k),
                                                Eigen::Index(D), k);
        auto w = flip_weight(s_.points, s_.squared_weights, tau, s_.k, p, s_.points.point(tau[i]), basis);
        if(!w) continue;
        low = (std::min)(low, *w);
        high = (std::max)(high, *w);
      }
      if(low < high)
        intervals.push_back({low, high, Simplicial_complex_d::simplex_shape(s_.points, tau, tau + tau_width).thickness});
    }
    return highest_point_of_skyline(intervals, weight_range(p)).weight;
  }

  Star_state& s_;
  Removal_settings settings_;
  Simplicial_complex_d::internal::Progress_reporter& progress_;
  std::vector<std::uint32_t> attempts_;
  std::unique_ptr<Search> search_;
  std::vector<std::vector<double>> cell_centres_;  // of the stars, computed when needed
  std::vector<std::size_t> counts_;                // inconsistent simplices after each round
  bool moving_ = false;                            // the automatic strategy moves points
  std::size_t reported_ = 0;                       // progress: inconsistent simplices removed
  std::unique_ptr<Snapshot> best_;  // the best state since the automatic strategy began to move points
  std::vector<char> centres_valid_;
  Simplicial_complex_d::Progress_callback no_callback_;  // recomputations report through the rounds
  double max_weight_ = 0, max_move_ = 0;
};

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_INCONSISTENCY_REMOVAL_H
