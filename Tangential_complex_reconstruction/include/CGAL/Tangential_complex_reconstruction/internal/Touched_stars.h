// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Which stars a new weight or position of some points can change: those
// with one of the points as a vertex, and those whose cells one of them
// breaks (its power from a cell's power center on the tangent plane is
// below the cell's power radius). A star neither holds is unchanged: its
// cells stay regular, and they already cover a neighborhood of its point.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_TOUCHED_STARS_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_TOUCHED_STARS_H

#include <CGAL/Tangential_complex_reconstruction/internal/Power_center.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_set.h>

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

template <class ConcurrencyTag>
class Touched_stars
{
public:
  // max_weight: a bound on all weights, present and future.
  Touched_stars(const Star_set& set, double max_weight)
    : set_(set), max_weight_(max_weight), centers_(set.size()), valid_(set.size(), 0)
  {}

  // Whether go_on stopped the last call.
  bool stopped() const { return stopped_; }

  // The star of p was recomputed: its cached centers are stale.
  void forget(std::uint32_t p) { valid_[p] = 0; }

  // The stars, sorted, that the points of `changed` touch as vertices
  // (`vertices`) or break with their present weight and position
  // (`conflicts`), found through `search` (over the present positions).
  // `go_on`, if set, is asked at every point and star: once it says no, the
  // answer is incomplete and `stopped()` says so.
  std::vector<std::uint32_t> touched_by(const Simplicial_complex_d::Neighbor_search_d& search,
                                        const std::vector<std::uint32_t>& changed, bool vertices, bool conflicts,
                                        const std::function<bool()>& go_on = {})
  {
    std::atomic<bool> stop{false};
    auto late = [&] {
      if(stop.load(std::memory_order_relaxed)) return true;
      if(go_on && !go_on()) stop = true;
      return stop.load(std::memory_order_relaxed);
    };
    std::vector<std::vector<std::uint32_t>> candidates = within_reach(search, changed, late);
    if(conflicts) {
      std::vector<std::uint32_t> need;
      for(const auto& list : candidates)
        for(std::uint32_t p : list)
          if(!valid_[p]) { valid_[p] = 1; need.push_back(p); }
      Simplicial_complex_d::internal::parallel_for<ConcurrencyTag>(need.size(), [&](std::size_t j) {
        if(late()) valid_[need[j]] = 0;  // left to compute another time
        else compute_centers(need[j]);
      }, 16);
    }
    Simplicial_complex_d::internal::parallel_for<ConcurrencyTag>(changed.size(), [&](std::size_t c) {
      if(late()) return;
      const std::uint32_t q = changed[c];
      std::vector<std::uint32_t> kept{q};
      for(std::uint32_t p : candidates[c]) {
        const std::vector<std::uint32_t>& star = set_.stars[p];
        if((vertices && std::find(star.begin(), star.end(), q) != star.end()) || (conflicts && breaks(q, p)))
          kept.push_back(p);
      }
      candidates[c].swap(kept);
    }, 16);
    stopped_ = stop;
    std::vector<std::uint32_t> out;
    for(const auto& list : candidates) out.insert(out.end(), list.begin(), list.end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

private:
  // For each point of `changed`, the stars whose certified radius (for the
  // weight bound) reaches it. Stars wider than a cap (twice the 90th
  // percentile) are checked one by one, the others found by range queries.
  template <class Late>
  std::vector<std::vector<std::uint32_t>> within_reach(const Simplicial_complex_d::Neighbor_search_d& search,
                                                       const std::vector<std::uint32_t>& changed, Late& late) const
  {
    const std::size_t n = set_.size();
    std::vector<double> radius(n), finite;
    for(std::size_t p = 0; p < n; ++p) {
      const double r2 = set_.max_squared_radius[p];
      radius[p] = std::sqrt((std::max)(0., r2 + set_.squared_weights[p])) + std::sqrt((std::max)(0., r2 + max_weight_));
      if(std::isfinite(radius[p])) finite.push_back(radius[p]);
    }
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
      if(late()) return;
      const std::uint32_t q = changed[c];
      for(const auto& nb : search.neighbors_within_squared_radius(q, cap * cap))
        if(nb.squared_distance < radius[nb.index] * radius[nb.index]) candidates[c].push_back(nb.index);
      for(std::uint32_t p : wide)
        if(p != q && search.squared_distance(p, q) < radius[p] * radius[p]) candidates[c].push_back(p);
    }, 16);
    return candidates;
  }

  // Whether q, with its weight, breaks a cell of the star of p (a degenerate cell counts as broken).
  // A truncated star may gain a cell from any point within its reach.
  bool breaks(std::uint32_t q, std::uint32_t p) const
  {
    if(set_.truncated[p]) return true;
    const std::size_t D = set_.dimension();
    Eigen::Map<const Eigen::VectorXd> xq(set_.points.point(q), Eigen::Index(D));
    const std::vector<double>& cells = centers_[p];
    for(std::size_t i = 0; i < cells.size(); i += D + 1) {
      const double r2 = cells[i + D];
      if(!std::isfinite(r2)) return true;
      const double power = (Eigen::Map<const Eigen::VectorXd>(cells.data() + i, Eigen::Index(D)) - xq).squaredNorm() - set_.squared_weights[q];
      if(power < r2 + 1e-9 * (std::abs(r2) + std::abs(power))) return true;  // ties count as breaking
    }
    return false;
  }

  // The power centers (D coordinates, then the squared radius) of the cells of the star of p.
  void compute_centers(std::uint32_t p)
  {
    const std::size_t D = set_.dimension();
    const Eigen::Map<const Eigen::MatrixXd> basis = set_.basis(p);
    std::vector<double>& cells = centers_[p];
    cells.clear();
    for(const std::uint32_t* cell : set_.star(p)) {
      Power_center c = power_center_on_plane(set_.points, set_.squared_weights, cell, set_.k, set_.points.point(p), basis);
      if(c.center.size() == 0) c.center = Eigen::VectorXd::Zero(Eigen::Index(D));
      cells.insert(cells.end(), c.center.data(), c.center.data() + D);
      cells.push_back(c.squared_radius);
    }
  }

  const Star_set& set_;
  double max_weight_;
  std::vector<std::vector<double>> centers_;  // of the stars, computed when needed
  std::vector<char> valid_;
  bool stopped_ = false;
};

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_TOUCHED_STARS_H
