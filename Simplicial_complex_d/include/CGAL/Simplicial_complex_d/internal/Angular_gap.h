// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The largest angular gap about a point between the directions to its
// neighbors on their plane of largest variance (k = 2): over 120 degrees,
// the point looks like a boundary point (Boundary_evidence.h; the
// tangential repair and consistent part ask it of a few points only).

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_ANGULAR_GAP_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_ANGULAR_GAP_H

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

// `angles`: the directions (radians, as std::atan2 gives them), reordered. 2 pi when empty.
// `start`, when given, receives the direction where the gap begins (counterclockwise).
inline double largest_angular_gap(std::vector<double>& angles, double* start = nullptr)
{
  const double two_pi = 2 * std::acos(-1.);
  if(angles.empty()) return two_pi;
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + two_pi - angles.back(), from = angles.back();
  for(std::size_t r = 1; r < angles.size(); ++r)
    if(angles[r] - angles[r - 1] > gap) { gap = angles[r] - angles[r - 1]; from = angles[r - 1]; }
  if(start) *start = from;
  return gap;
}

// The largest angular gap of the neighbors `nn` about point i on their
// plane, in radians (0 for a degenerate neighborhood), and the unit vector,
// in the ambient space, that bisects it: at a boundary point, the direction
// out of the sample.
struct Angular_gap
{
  double radians = 0;
  Eigen::VectorXd outward;
};

inline Angular_gap largest_angular_gap_about(const Point_cloud_d& points, std::size_t i, const std::vector<Neighbor>& nn)
{
  Angular_gap result;
  const Eigen::Index D = Eigen::Index(points.dimension()), m = Eigen::Index(nn.size());
  if(m < 3 || D < 2) return result;
  Eigen::MatrixXd X(m, D);
  const Eigen::Map<const Eigen::RowVectorXd> p(points.point(i), D);
  for(Eigen::Index r = 0; r < m; ++r)
    X.row(r) = Eigen::Map<const Eigen::RowVectorXd>(points.point(nn[std::size_t(r)].index), D) - p;
  Principal_axes pca;
  principal_axes_of_rows(X.rowwise() - X.colwise().mean(), pca, 2);
  if(pca.axes.cols() < 2) return result;
  const Eigen::MatrixXd plane = X * pca.axes.leftCols(2);  // about the point itself
  std::vector<double> angles(static_cast<std::size_t>(m));
  for(Eigen::Index r = 0; r < m; ++r) angles[std::size_t(r)] = std::atan2(plane(r, 1), plane(r, 0));
  double start = 0;
  result.radians = largest_angular_gap(angles, &start);
  const double middle = start + result.radians / 2;
  result.outward = std::cos(middle) * pca.axes.col(0) + std::sin(middle) * pca.axes.col(1);
  return result;
}

// Whether the neighbors `nn` of point i leave a gap of more than `max_gap`
// radians about it on their plane; false for a degenerate neighborhood.
inline bool neighbors_leave_angular_gap(const Point_cloud_d& points, std::size_t i, const std::vector<Neighbor>& nn,
                                        double max_gap)
{
  return largest_angular_gap_about(points, i, nn).radians > max_gap;
}

// boundary_point_chains()'s defaults: a point looks like a boundary point
// when its 16 nearest neighbors leave a gap of more than 120 degrees.
constexpr std::size_t boundary_gap_neighbors = 16;
inline double boundary_gap_radians() { return 120 * std::acos(-1.) / 180; }

// Whether point i looks like a boundary point with those defaults.
inline bool looks_like_boundary_point(const Point_cloud_d& points, const Neighbor_search_d& search, std::size_t i)
{
  if(points.size() <= boundary_gap_neighbors) return false;  // as boundary_point_chains(): too few points say nothing
  return neighbors_leave_angular_gap(points, i, search.nearest_neighbors(i, boundary_gap_neighbors),
                                     boundary_gap_radians());
}

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_ANGULAR_GAP_H
