// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_NEAREST_LANDMARKS_H
#define CGAL_WITNESS_COMPLEX_NEAREST_LANDMARKS_H

#include <algorithm>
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
their present last entry (or whose list is not full yet). Each insertion
evaluates one distance per witness, which furthest-point sampling needs
anyway.

\tparam Metric a model of `WitnessComplexTraits`; the witnesses are all its points.
*/
template <class Metric>
class Nearest_landmark_table
{
public:
  /// Lists of `list_size` landmarks a witness (at least 1).
  Nearest_landmark_table(const Metric& metric, std::size_t list_size)
    : metric_(metric), size_(list_size), lists_(metric.number_of_points())
  {
    if(list_size == 0) throw std::invalid_argument("nearest-landmark lists need at least one entry");
  }

  /// Inserts the point `point` as the next landmark; returns the number of witnesses whose list changed.
  std::size_t insert(std::size_t point)
  {
    if(point >= lists_.size())
      throw std::invalid_argument("landmark " + std::to_string(point) + " is not a point");
    const std::uint32_t position = std::uint32_t(landmarks_.size());
    landmarks_.push_back(point);
    std::size_t touched = 0;
    for(std::size_t w = 0; w < lists_.size(); ++w) touched += offer(w, {position, metric_.distance(w, point)});
    return touched;
  }

  /// Inserts the next landmark when the distances from all witnesses to it
  /// are known (`distances[w]`); calls `changed(w, old_list, new_list)` for
  /// each witness whose list changes. Returns their number.
  template <class OnChange>
  std::size_t insert(std::size_t point, const std::vector<double>& distances, const OnChange& changed)
  {
    const std::uint32_t position = std::uint32_t(landmarks_.size());
    landmarks_.push_back(point);
    std::size_t touched = 0;
    std::vector<Landmark_distance> old;
    for(std::size_t w = 0; w < lists_.size(); ++w) {
      const Landmark_distance candidate{position, distances[w]};
      if(lists_[w].size() == size_ && !(candidate < lists_[w].back())) continue;
      old = lists_[w];
      offer(w, candidate);
      changed(w, old, lists_[w]);
      ++touched;
    }
    return touched;
  }

  /// The nearest landmarks of witness `w`, sorted.
  const std::vector<Landmark_distance>& nearest(std::size_t w) const { return lists_[w]; }
  /// Number of witnesses.
  std::size_t number_of_witnesses() const { return lists_.size(); }
  /// The landmarks, as point indices, in order of insertion.
  const std::vector<std::size_t>& landmarks() const { return landmarks_; }
  /// Entries a list holds when full.
  std::size_t list_size() const { return size_; }

private:
  bool offer(std::size_t w, Landmark_distance candidate)
  {
    std::vector<Landmark_distance>& list = lists_[w];
    if(list.size() == size_ && !(candidate < list.back())) return false;
    list.insert(std::upper_bound(list.begin(), list.end(), candidate), candidate);
    if(list.size() > size_) list.pop_back();
    return true;
  }

  const Metric& metric_;
  std::size_t size_;
  std::vector<std::vector<Landmark_distance>> lists_;
  std::vector<std::size_t> landmarks_;
};

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_NEAREST_LANDMARKS_H
