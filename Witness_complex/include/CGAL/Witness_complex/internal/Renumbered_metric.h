// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The points of a metric renumbered for memory locality. A landmark
// inserted in the multi-scale reconstruction changes the lists of the
// witnesses near it; numbered along a Hilbert curve, those witnesses, their
// coordinates, lists and contributions sit close together in memory (a
// third less time on 10^5 witnesses of the flat torus). Only Euclidean
// points have such an order; any other metric keeps its numbering.

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_RENUMBERED_METRIC_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_RENUMBERED_METRIC_H

#include <CGAL/Witness_complex/Metric_spaces.h>

#include <CGAL/Simplicial_complex_d/internal/Hilbert_order.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Witness_complex {
namespace internal {

// Point `i` of the renumbered metric is point `original(i)` of the given
// one; point 0 stays point 0 (furthest-point sampling starts there). The
// general case: the same numbering.
template <class Metric>
class Renumbered_metric
{
public:
  explicit Renumbered_metric(const Metric& metric) : metric_(metric) {}
  std::size_t number_of_points() const { return metric_.number_of_points(); }
  double distance(std::size_t i, std::size_t j) const { return metric_.distance(i, j); }
  bool satisfies_triangle_inequality() const { return internal::satisfies_triangle_inequality(metric_); }
  std::size_t original(std::size_t i) const { return i; }
  std::size_t renumbered(std::size_t original) const { return original; }

private:
  const Metric& metric_;
};

// Euclidean points: a copy of the coordinates along a Hilbert curve, so the
// distances are the same doubles.
template <>
class Renumbered_metric<Euclidean_metric>
{
public:
  explicit Renumbered_metric(const Euclidean_metric& metric)
    : original_(order_from_0(metric.points())), renumbered_(inverse(original_)), points_(copy_in_order(metric.points(), original_)),
      metric_(points_) {}
  Renumbered_metric(const Renumbered_metric&) = delete;  // `metric_` refers to `points_`
  Renumbered_metric& operator=(const Renumbered_metric&) = delete;

  std::size_t number_of_points() const { return points_.size(); }
  double distance(std::size_t i, std::size_t j) const { return metric_.distance(i, j); }
  std::size_t original(std::size_t i) const { return original_[i]; }
  std::size_t renumbered(std::size_t original) const { return renumbered_[original]; }

private:
  static std::vector<std::uint32_t> inverse(const std::vector<std::uint32_t>& order)
  {
    std::vector<std::uint32_t> inv(order.size());
    for(std::size_t i = 0; i < order.size(); ++i) inv[order[i]] = std::uint32_t(i);
    return inv;
  }

  // The Hilbert order, turned to start at point 0.
  static std::vector<std::uint32_t> order_from_0(const Simplicial_complex_d::Point_cloud_d& points)
  {
    if(points.size() == 0) return {};
    std::vector<std::uint32_t> order =
        Simplicial_complex_d::internal::hilbert_order(points.point(0), points.size(), int(points.dimension()));
    std::rotate(order.begin(), std::find(order.begin(), order.end(), 0u), order.end());
    return order;
  }

  static Simplicial_complex_d::Point_cloud_d copy_in_order(const Simplicial_complex_d::Point_cloud_d& points,
                                                           const std::vector<std::uint32_t>& order)
  {
    Simplicial_complex_d::Point_cloud_d copy(points.dimension());
    copy.reserve(points.size());
    for(std::uint32_t i : order) copy.push_back(points.point(i));
    return copy;
  }

  std::vector<std::uint32_t> original_, renumbered_;
  Simplicial_complex_d::Point_cloud_d points_;
  Euclidean_metric metric_;
};

// Among equally far witnesses, the one of smallest index in the numbering
// the user gave wins.
template <class Metric>
std::size_t tie_index(const Metric&, std::size_t w) { return w; }
template <class Metric>
std::size_t tie_index(const Renumbered_metric<Metric>& metric, std::size_t w) { return metric.original(w); }

} // namespace internal
} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_RENUMBERED_METRIC_H
