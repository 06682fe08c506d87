// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_POINT_CLOUD_D_H
#define CGAL_SIMPLICIAL_COMPLEX_D_POINT_CLOUD_D_H

#include <CGAL/assertions.h>

#include <cstddef>
#include <iterator>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef

Points of R^D stored row by row in one array: the common currency of the
readers, writers and sample generators, cheap to turn into any kernel's points.
*/
class Point_cloud_d
{
public:
  /// An empty cloud of dimension 0 (to be set by the first `set_dimension()`).
  Point_cloud_d() = default;
  /// An empty cloud of points of R^`dimension`.
  explicit Point_cloud_d(std::size_t dimension) : dimension_(dimension) {}

  /// Ambient dimension D.
  std::size_t dimension() const { return dimension_; }
  /// Sets the ambient dimension. \pre the cloud is empty.
  void set_dimension(std::size_t d)
  {
    CGAL_precondition(coordinates_.empty());
    dimension_ = d;
  }
  /// Number of points.
  std::size_t size() const { return dimension_ == 0 ? 0 : coordinates_.size() / dimension_; }
  /// Whether there is no point.
  bool empty() const { return coordinates_.empty(); }

  /// The D coordinates of point `i`.
  const double* point(std::size_t i) const { return coordinates_.data() + i * dimension_; }
  /// Coordinates of point `i`, writable.
  double* point_data(std::size_t i) { return coordinates_.data() + i * dimension_; }
  /// Coordinate `j` of point `i`.
  double coordinate(std::size_t i, std::size_t j) const { return coordinates_[i * dimension_ + j]; }
  /// Squared distance in R^D between points `i` and `j`.
  double squared_distance(std::size_t i, std::size_t j) const
  {
    const double *a = point(i), *b = point(j);
    double s = 0;
    for(std::size_t c = 0; c < dimension_; ++c) s += (a[c] - b[c]) * (a[c] - b[c]);
    return s;
  }
  /// All coordinates, point after point.
  const std::vector<double>& coordinates() const { return coordinates_; }

  /// Appends a point given by its D coordinates.
  template <class CoordinateRange, class = std::enable_if_t<!std::is_pointer_v<CoordinateRange>>>
  void push_back(const CoordinateRange& p)
  {
    CGAL_precondition(std::size_t(std::distance(std::begin(p), std::end(p))) == dimension_);
    coordinates_.insert(coordinates_.end(), std::begin(p), std::end(p));
  }
  /// Appends a point given by a pointer to its D coordinates.
  void push_back(const double* p) { coordinates_.insert(coordinates_.end(), p, p + dimension_); }
  /// Exchanges the contents with `other`.
  void swap(Point_cloud_d& other) noexcept
  {
    std::swap(dimension_, other.dimension_);
    coordinates_.swap(other.coordinates_);
  }
  /// Prepares room for `n` points.
  void reserve(std::size_t n) { coordinates_.reserve(n * dimension_); }

private:
  std::size_t dimension_ = 0;
  std::vector<double> coordinates_;
};

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_POINT_CLOUD_D_H
