// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The input of a tangential complex: the user's points (a range read
// through a point map) copied into a point cloud, the checks that refuse
// what no tangential complex can be built from, and the tangent spaces
// given through a property map.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_TANGENTIAL_INPUT_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_TANGENTIAL_INPUT_H

#include <CGAL/Tangential_complex_reconstruction/internal/Tangent_space_estimation.h>

#include <CGAL/Simplicial_complex_d/Coordinate_checks.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Affine_dimension.h>

#include <CGAL/property_map.h>

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// The points of `points`, read through `point_map`, as a point cloud.
template <class Traits, class PointRange, class PointMap>
Simplicial_complex_d::Point_cloud_d to_cloud(const PointRange& points, const PointMap& point_map)
{
  Traits traits;
  auto coordinates = traits.construct_cartesian_const_iterator_d_object();
  Simplicial_complex_d::Point_cloud_d cloud;
  std::vector<double> row;
  std::size_t i = 0;
  for(const auto& item : points) {
    const typename Traits::Point_d& p = get(point_map, item);
    row.assign(coordinates(p), coordinates(p, 0));
    if(i == 0) cloud.set_dimension(row.size());
    else if(row.size() != cloud.dimension())
      throw std::invalid_argument("point " + std::to_string(i) + " has dimension " + std::to_string(row.size()) +
                                  ", point 0 has dimension " + std::to_string(cloud.dimension()));
    cloud.push_back(row);
    ++i;
  }
  return cloud;
}

// Refuses the points and the dimension k no tangential complex can be built from.
inline void check_tangential_input(const Simplicial_complex_d::Point_cloud_d& points, int k)
{
  const std::size_t n = points.size(), D = points.dimension();
  if(n == 0) throw std::invalid_argument("no points");
  if(k < 1) throw std::invalid_argument("the intrinsic dimension must be at least 1, got " + std::to_string(k));
  if(std::size_t(k) >= D)
    throw std::invalid_argument("the intrinsic dimension k = " + std::to_string(k) +
                                " must be smaller than the ambient dimension D = " + std::to_string(D));
  if(n < std::size_t(k) + 2)
    throw std::invalid_argument("a tangential complex of dimension " + std::to_string(k) + " needs at least " +
                                std::to_string(k + 2) + " points, got " + std::to_string(n));
  if(n > std::size_t((std::numeric_limits<std::uint32_t>::max)()))
    throw std::invalid_argument("too many points for 32-bit vertex ids");
  Simplicial_complex_d::check_coordinates_for_squared_distances(points);
  // Points in a flat thinner than k would be projected onto planes they do
  // not span, and rounding noise would make the stars.
  const std::size_t flat = Simplicial_complex_d::internal::affine_dimension(points, std::size_t(k));
  if(flat == 0) throw std::invalid_argument("all " + std::to_string(n) + " points are identical: nothing to reconstruct");
  if(flat < std::size_t(k))
    throw std::invalid_argument(std::string(flat == 1 ? "the points are collinear: " : "") +
                                "their affine span has dimension " + std::to_string(flat) +
                                ", smaller than the intrinsic dimension k = " + std::to_string(k));
}

// The tangent spaces that `map` gives (point index to k vectors of
// Traits::Vector_d), orthonormalized: D x k per point.
template <class Traits, class TangentMap>
std::vector<double> read_tangent_spaces(const TangentMap& map, std::size_t n, std::size_t D, int k)
{
  Traits traits;
  auto coordinates = traits.construct_cartesian_const_iterator_d_object();
  std::vector<double> bases(n * D * std::size_t(k), 0.);
  Eigen::MatrixXd spanning(Eigen::Index(D), k);
  for(std::size_t i = 0; i < n; ++i) {
    const auto& vectors = get(map, i);
    int c = 0;
    for(const auto& v : vectors) {
      if(c == k) throw std::invalid_argument("the tangent space of point " + std::to_string(i) + " has more than k vectors");
      std::vector<double> x(coordinates(v), coordinates(v, 0));
      if(x.size() != D) throw std::invalid_argument("a tangent vector of point " + std::to_string(i) + " has the wrong dimension");
      spanning.col(c++) = Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(D));
    }
    Eigen::Map<Eigen::MatrixXd> basis(bases.data() + i * D * std::size_t(k), Eigen::Index(D), k);
    if(c != k || !orthonormalize(spanning, basis))
      throw std::invalid_argument("the tangent space given at point " + std::to_string(i) + " does not span " +
                                  std::to_string(k) + " dimensions");
  }
  return bases;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_TANGENTIAL_INPUT_H
