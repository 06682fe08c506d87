// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_BOUNDARY_EVIDENCE_IMPL_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_BOUNDARY_EVIDENCE_IMPL_H

// Definitions of Simplicial_complex_d/Boundary_evidence.h (see internal/Compiled_functions.h).
#include <CGAL/Simplicial_complex_d/Boundary_evidence.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>
#include <CGAL/Simplicial_complex_d/internal/Union_find.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Simplicial_complex_d {

CGAL_SIMPLICIAL_COMPLEX_D_INLINE Boundary_point_chains boundary_point_chains(const Point_cloud_d& points,
                                                                            const Neighbor_search_d& search,
                                                                            std::size_t neighbors, double gap_degrees,
                                                                            std::size_t min_chain)
{
  Boundary_point_chains result;
  const std::size_t n = points.size(), D = points.dimension();
  if(n <= neighbors || neighbors < 3 || D < 2) return result;
  const double pi = std::acos(-1.), max_gap = gap_degrees * pi / 180;
  std::vector<char> boundary(n, 0);
  Eigen::MatrixXd X{Eigen::Index(neighbors), Eigen::Index(D)};
  internal::Principal_axes pca;
  std::vector<double> angles(neighbors);
  for(std::size_t i = 0; i < n; ++i) {
    const std::vector<Neighbor> nn = search.nearest_neighbors(i, neighbors);
    const Eigen::Map<const Eigen::RowVectorXd> p(points.point(i), Eigen::Index(D));
    for(std::size_t r = 0; r < neighbors; ++r)
      X.row(Eigen::Index(r)) = Eigen::Map<const Eigen::RowVectorXd>(points.point(nn[r].index), Eigen::Index(D)) - p;
    const Eigen::MatrixXd centered = X.rowwise() - X.colwise().mean();
    internal::principal_axes_of_rows(centered, pca, 2);
    if(pca.axes.cols() < 2) continue;  // a degenerate neighborhood says nothing
    const Eigen::MatrixXd plane = X * pca.axes.leftCols(2);  // about the point itself
    for(std::size_t r = 0; r < neighbors; ++r) angles[r] = std::atan2(plane(Eigen::Index(r), 1), plane(Eigen::Index(r), 0));
    std::sort(angles.begin(), angles.end());
    double gap = angles.front() + 2 * pi - angles.back();
    for(std::size_t r = 1; r < neighbors; ++r) gap = (std::max)(gap, angles[r] - angles[r - 1]);
    boundary[i] = gap > max_gap;
  }
  // Chains: boundary points joined to the boundary points among their 8 nearest neighbors.
  internal::Union_find<std::size_t> chains(n);
  for(std::size_t i = 0; i < n; ++i) {
    if(!boundary[i]) continue;
    ++result.boundary_points;
    for(const Neighbor& q : search.nearest_neighbors(i, (std::min)(std::size_t(8), n - 1)))
      if(boundary[q.index]) chains.unite(i, q.index);
  }
  std::vector<std::size_t> size(n, 0);
  for(std::size_t i = 0; i < n; ++i)
    if(boundary[i]) ++size[chains.root(i)];
  for(std::size_t s : size)
    if(s > 0 && s >= min_chain) result.chains.push_back(s);
  std::sort(result.chains.rbegin(), result.chains.rend());
  return result;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_BOUNDARY_EVIDENCE_IMPL_H
