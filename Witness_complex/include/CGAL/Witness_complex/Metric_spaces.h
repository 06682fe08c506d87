// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_METRIC_SPACES_H
#define CGAL_WITNESS_COMPLEX_METRIC_SPACES_H

#include <CGAL/Simplicial_complex_d/Coordinate_checks.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef
The points of a `Simplicial_complex_d::Point_cloud_d` with the Euclidean
distance of R^D.
\cgalModels{WitnessComplexTraits}
*/
class Euclidean_metric
{
public:
  /// Keeps a reference to `points`, which must outlive the metric.
  /// \throws std::invalid_argument when a coordinate is not finite or so large
  /// that squared distances would overflow (see `Simplicial_complex_d::check_coordinates_for_squared_distances()`).
  explicit Euclidean_metric(const Simplicial_complex_d::Point_cloud_d& points) : points_(points)
  {
    Simplicial_complex_d::check_coordinates_for_squared_distances(points);
  }
  /// Not from a temporary.
  explicit Euclidean_metric(Simplicial_complex_d::Point_cloud_d&&) = delete;

  /// Number of points.
  std::size_t number_of_points() const { return points_.size(); }

  /// Euclidean distance between points `i` and `j`.
  double distance(std::size_t i, std::size_t j) const
  {
    const double *a = points_.point(i), *b = points_.point(j);
    double s = 0;
    for(std::size_t c = 0; c < points_.dimension(); ++c) s += (a[c] - b[c]) * (a[c] - b[c]);
    return std::sqrt(s);
  }

  /// The points.
  const Simplicial_complex_d::Point_cloud_d& points() const { return points_; }

private:
  const Simplicial_complex_d::Point_cloud_d& points_;
};

namespace internal {

template <class Metric, class = void>
struct Has_triangle_inequality_flag : std::false_type {};
template <class Metric>
struct Has_triangle_inequality_flag<Metric, std::void_t<decltype(std::declval<const Metric&>().satisfies_triangle_inequality())>>
  : std::true_type {};

// The optional member of `WitnessComplexTraits`; a model without it is a metric.
template <class Metric>
bool satisfies_triangle_inequality(const Metric& metric)
{
  if constexpr(Has_triangle_inequality_flag<Metric>::value) return bool(metric.satisfies_triangle_inequality());
  else return true;
}

} // namespace internal

/*!
\ingroup PkgWitnessComplexRef
A finite metric space given by its distance matrix, stored row by row.
\cgalModels{WitnessComplexTraits}
*/
class Distance_matrix_metric
{
public:
  /*!
  Takes the `n * n` distances, row by row.
  \throws std::invalid_argument when the size is not a square, a distance is
  negative or not finite, the diagonal is not 0, or the matrix is not symmetric.
  Pass `triangle_inequality = false` for a dissimilarity that is not a
  metric (it is not checked: that would take `n^3` steps); the computations
  then evaluate every distance instead of pruning with it.
  */
  explicit Distance_matrix_metric(std::vector<double> distances, bool triangle_inequality = true)
    : d_(std::move(distances)), triangle_inequality_(triangle_inequality)
  {
    n_ = std::size_t(std::llround(std::sqrt(double(d_.size()))));
    if(n_ * n_ != d_.size())
      throw std::invalid_argument("a distance matrix needs n * n entries, got " + std::to_string(d_.size()));
    for(std::size_t i = 0; i < n_; ++i)
      for(std::size_t j = 0; j < n_; ++j) {
        const double x = d_[i * n_ + j];
        const std::string where = "distance (" + std::to_string(i) + ", " + std::to_string(j) + ")";
        if(!std::isfinite(x) || x < 0) throw std::invalid_argument(where + " is not a finite non-negative number");
        if(i == j && x != 0) throw std::invalid_argument(where + " is not 0");
        if(x != d_[j * n_ + i]) throw std::invalid_argument(where + " differs from distance (" + std::to_string(j) + ", " +
                                                            std::to_string(i) + "): the matrix is not symmetric");
      }
  }

  /// Number of points.
  std::size_t number_of_points() const { return n_; }
  /// The distance between points `i` and `j`.
  double distance(std::size_t i, std::size_t j) const { return d_[i * n_ + j]; }
  /// As given to the constructor.
  bool satisfies_triangle_inequality() const { return triangle_inequality_; }

private:
  std::vector<double> d_;
  bool triangle_inequality_;
  std::size_t n_ = 0;
};

/*!
\ingroup PkgWitnessComplexRef
`n` points with the distance given by a functor: `distance(i, j)` calls
`f(i, j)`, which must be symmetric, non-negative and 0 on the diagonal, and
satisfy the triangle inequality unless `triangle_inequality` is `false`.
\cgalModels{WitnessComplexTraits}
*/
template <class DistanceFunction>
class Distance_function_metric
{
public:
  /// `n` points, distances by `f`.
  Distance_function_metric(std::size_t n, DistanceFunction f, bool triangle_inequality = true)
    : n_(n), f_(std::move(f)), triangle_inequality_(triangle_inequality) {}
  /// Number of points.
  std::size_t number_of_points() const { return n_; }
  /// `f(i, j)`.
  double distance(std::size_t i, std::size_t j) const { return double(f_(i, j)); }
  /// As given to the constructor.
  bool satisfies_triangle_inequality() const { return triangle_inequality_; }

private:
  std::size_t n_;
  DistanceFunction f_;
  bool triangle_inequality_;
};

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_METRIC_SPACES_H
