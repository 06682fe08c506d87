// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_NEAREST_LANDMARKS_H
#define CGAL_WITNESS_COMPLEX_NEAREST_LANDMARKS_H

#include <CGAL/Witness_complex/Metric_spaces.h>
#include <CGAL/Witness_complex/internal/Renumbered_metric.h>

#include <algorithm>
#include <limits>
#include <utility>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef
A landmark near a witness: its position in the landmark sequence and its distance.
*/
struct Landmark_distance
{
  /// Position of the landmark in the order of insertion (0 for the first).
  std::uint32_t landmark;
  /// Distance from the witness.
  double distance;
  /// By distance, then position.
  friend bool operator<(const Landmark_distance& a, const Landmark_distance& b)
  { return a.distance < b.distance || (a.distance == b.distance && a.landmark < b.landmark); }
  /// Same landmark at the same distance.
  friend bool operator==(const Landmark_distance& a, const Landmark_distance& b)
  { return a.landmark == b.landmark && a.distance == b.distance; }
};

/*!
\ingroup PkgWitnessComplexRef

For every witness, its `list_size` nearest landmarks, sorted by distance then
insertion position, maintained as landmarks are inserted one at a time: a new
landmark is put in the list of exactly the witnesses for which it comes before
their present last entry (or whose list is not full yet).

When the metric satisfies the triangle inequality
(`metric.satisfies_triangle_inequality()`), the witnesses are grouped in
cells by their nearest landmark, and a cell is skipped without evaluating
any distance when the new landmark is too far from its landmark to enter the
list of any of its witnesses (`d(l, c) >= d(w, l) + d(w, last)` for all `w`
of the cell of `l`). Once the landmarks cover the points, an insertion then
costs one distance per landmark and per witness of the few nearby cells,
instead of one per witness. The same table with lists of one landmark is
furthest-point sampling (`farthest()`).

\tparam Metric a model of `WitnessComplexTraits`; the witnesses are all its points.
*/
template <class Metric>
class Nearest_landmark_table
{
public:
  /// Lists of `list_size` landmarks a witness (at least 1).
  /// \throws std::invalid_argument when `list_size` is 0.
  Nearest_landmark_table(const Metric& metric, std::size_t list_size)
    : metric_(metric), size_(list_size), lists_(metric.number_of_points()),
      prune_(internal::satisfies_triangle_inequality(metric))
  {
    if(list_size == 0) throw std::invalid_argument("nearest-landmark lists need at least one entry");
  }

  /// Inserts the point `point` as the next landmark; returns the number of witnesses whose list changed.
  /// \throws std::invalid_argument when `point` is not a point.
  std::size_t insert(std::size_t point)
  {
    return insert(point, [](std::size_t, const std::vector<Landmark_distance>&, const std::vector<Landmark_distance>&) {});
  }

  /// Inserts the next landmark and calls `changed(w, old_list, new_list)`
  /// for each witness `w` whose list changes. Returns their number.
  template <class OnChange>
  std::size_t insert(std::size_t point, const OnChange& changed)
  {
    if(point >= lists_.size())
      throw std::invalid_argument("landmark " + std::to_string(point) + " is not a point");
    const std::uint32_t position = std::uint32_t(landmarks_.size());
    landmarks_.push_back(point);
    cells_.emplace_back();
    std::vector<std::uint32_t>& own = cells_.back().members;
    std::size_t touched = 0;
    std::vector<Landmark_distance> old;
    auto offer_to = [&](std::size_t w, double d) {
      std::vector<Landmark_distance>& list = lists_[w];
      const Landmark_distance candidate{position, d};
      if(list.size() == size_ && !(candidate < list.back())) return false;
      old = list;
      list.insert(std::upper_bound(list.begin(), list.end(), candidate), candidate);
      if(list.size() > size_) list.pop_back();
      changed(w, old, list);
      ++touched;
      return list.front().landmark == position;  // moves to the new cell
    };
    if(position == 0) {
      for(std::size_t w = 0; w < lists_.size(); ++w) {
        ++distance_evaluations_;
        offer_to(w, metric_.distance(w, point));
        own.push_back(std::uint32_t(w));
      }
    } else {
      for(std::size_t l = 0; l < position; ++l) {
        Cell& cell = cells_[l];
        if(cell.members.empty()) continue;
        if(prune_) {
          ++distance_evaluations_;
          // Any witness w of the cell has d(w, point) >= d(l, point) - d(w, l);
          // the margin keeps rounding from skipping a witness on the boundary.
          if(metric_.distance(landmarks_[l], point) >= cell.reach * (1 + 1e-12) + 1e-300) continue;
        }
        std::size_t kept = 0;
        for(std::uint32_t w : cell.members) {
          ++distance_evaluations_;
          if(offer_to(w, metric_.distance(w, point))) own.push_back(w);
          else cell.members[kept++] = w;
        }
        cell.members.resize(kept);
        update(l);
      }
    }
    update(position);
    return touched;
  }

  /// Marks the points of index below `n` (in the metric's own numbering) as
  /// the candidates of `farthest_candidate()`.
  void set_landmark_candidates(std::size_t n)
  {
    candidates_ = n;
    for(std::size_t l = 0; l < cells_.size(); ++l) update(l);
  }

  /// The nearest landmarks of witness `w`, sorted.
  const std::vector<Landmark_distance>& nearest(std::size_t w) const { return lists_[w]; }
  /// Number of witnesses.
  std::size_t number_of_witnesses() const { return lists_.size(); }
  /// The landmarks, as point indices, in order of insertion.
  const std::vector<std::size_t>& landmarks() const { return landmarks_; }
  /// Entries a list holds when full.
  std::size_t list_size() const { return size_; }

  /// The witness farthest from the landmarks (the smallest index among
  /// equally far ones) and its distance to them; `{0, infinity}` before the
  /// first insertion.
  std::pair<std::size_t, double> farthest() const { return farthest_of(false); }

  /// The same among the candidates (`set_landmark_candidates()`, all the
  /// points by default); `{0, -1}` when none is left.
  std::pair<std::size_t, double> farthest_candidate() const { return farthest_of(restricted()); }

  /// Distances evaluated so far (what the pruning saves shows here).
  std::size_t distance_evaluations() const { return distance_evaluations_; }

private:
  // The witnesses whose nearest landmark is one landmark.
  struct Cell
  {
    std::vector<std::uint32_t> members;
    double reach = 0;            // max over members of d(w, l) + d(w, last entry); infinite while a list is short
    // Over all the members [0], over the candidates [1]:
    double far_distance[2] = {-1, -1};  // max of d(w, l) (-1: none)
    std::size_t far_witness[2] = {0, 0};  // the smallest member at that distance
  };

  std::pair<std::size_t, double> farthest_of(bool candidate) const
  {
    if(cells_.empty()) return {0, std::numeric_limits<double>::infinity()};
    std::pair<std::size_t, double> best{0, -1.};
    for(const Cell& cell : cells_) {
      const double d = cell.far_distance[candidate];
      const std::size_t w = cell.far_witness[candidate];
      if(!cell.members.empty() && d >= 0 && (d > best.second || (d == best.second && earlier(w, best.first)))) best = {w, d};
    }
    return best;
  }

  bool restricted() const { return candidates_ != std::numeric_limits<std::size_t>::max(); }

  // Ties go to the smallest index the user gave.
  bool earlier(std::size_t v, std::size_t w) const { return internal::tie_index(metric_, v) < internal::tie_index(metric_, w); }

  void update(std::size_t l)
  {
    Cell& cell = cells_[l];
    cell.reach = 0;
    for(int c = 0; c < 2; ++c) {
      cell.far_distance[c] = -1;
      cell.far_witness[c] = 0;
    }
    for(std::uint32_t w : cell.members) {
      const std::vector<Landmark_distance>& list = lists_[w];
      const double near = list.front().distance;
      cell.reach = (std::max)(cell.reach, list.size() < size_ ? std::numeric_limits<double>::infinity()
                                                                : near + list.back().distance);
      for(int c = 0; c < 2; ++c) {
        if(c == 1 && (!restricted() || internal::tie_index(metric_, w) >= candidates_)) break;  // [1] only when restricted
        if(near > cell.far_distance[c] || (near == cell.far_distance[c] && earlier(w, cell.far_witness[c]))) {
          cell.far_distance[c] = near;
          cell.far_witness[c] = w;
        }
      }
    }
  }

  const Metric& metric_;
  std::size_t size_;
  std::vector<std::vector<Landmark_distance>> lists_;
  std::vector<std::size_t> landmarks_;
  std::vector<Cell> cells_;
  bool prune_;
  std::size_t candidates_ = std::numeric_limits<std::size_t>::max();  // points that may be landmarks
  std::size_t distance_evaluations_ = 0;
};

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_NEAREST_LANDMARKS_H
