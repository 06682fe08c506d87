// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Candidate k-simplices for a hole that the stars cannot fill: the k-faces of
// the Delaunay triangulation of the points around it projected onto their
// (k+1)-dimensional principal subspace. The projection is the identity when
// D = k + 1 (a surface in R^3: the faces an advancing-front reconstruction
// chooses from), and costs time linear in D otherwise.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LOCAL_DELAUNAY_FACES_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LOCAL_DELAUNAY_FACES_H

#include <CGAL/Tangential_complex_reconstruction/internal/Hole_filling.h>

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>

#include <CGAL/Delaunay_triangulation.h>
#include <CGAL/Epick_d.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// The k-faces of that triangulation of the points `ids`, with all their
// vertices in `allowed` (sorted); sorted, without repetitions. A template
// over the kernel so that it can be compiled once (see Star_pass_impl.h).
template <class Kernel>
std::vector<Simplex_key> local_delaunay_faces_in(const Simplicial_complex_d::Point_cloud_d& points,
                                                 const std::vector<std::uint32_t>& ids, int k,
                                                 const std::vector<std::uint32_t>& allowed)
{
  const int d = k + 1;
  if(ids.size() < std::size_t(d) + 1) return {};
  const Eigen::Index D = Eigen::Index(points.dimension()), n = Eigen::Index(ids.size());
  Eigen::MatrixXd X(n, D);
  for(Eigen::Index r = 0; r < n; ++r) X.row(r) = Eigen::Map<const Eigen::RowVectorXd>(points.point(ids[std::size_t(r)]), D);
  X.rowwise() -= X.colwise().mean();
  Eigen::MatrixXd Y;  // n x d: the coordinates in the principal subspace
  if(D == d) {
    Y = X;
  } else {
    Simplicial_complex_d::internal::Principal_axes pca;
    Simplicial_complex_d::internal::principal_axes_of_rows(X, pca, d);
    if(pca.axes.cols() < d) return {};
    Y = X * pca.axes.leftCols(d);
  }

  using Triangulation = CGAL::Delaunay_triangulation<Kernel>;
  Triangulation dt(d);
  std::map<typename Triangulation::Vertex_handle, std::uint32_t> id_of;
  for(Eigen::Index r = 0; r < n; ++r) {
    std::vector<double> c(static_cast<std::size_t>(d));
    for(int j = 0; j < d; ++j) c[std::size_t(j)] = Y(r, j);
    id_of.emplace(dt.insert(typename Kernel::Point_d(c.begin(), c.end())), ids[std::size_t(r)]);  // a repeated point keeps its first id
  }
  if(dt.current_dimension() != d) return {};

  std::set<Simplex_key> faces;
  for(auto cell = dt.finite_full_cells_begin(); cell != dt.finite_full_cells_end(); ++cell)
    for(int skip = 0; skip <= d; ++skip) {
      Simplex_key f;
      for(int j = 0; j <= d; ++j)
        if(j != skip) f.push_back(id_of.at(cell->vertex(j)));
      std::sort(f.begin(), f.end());
      if(std::all_of(f.begin(), f.end(), [&](std::uint32_t v) { return std::binary_search(allowed.begin(), allowed.end(), v); }))
        faces.insert(f);
    }
  return std::vector<Simplex_key>(faces.begin(), faces.end());
}

#ifdef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED
extern template std::vector<Simplex_key> local_delaunay_faces_in<CGAL::Epick_d<CGAL::Dynamic_dimension_tag>>(
    const Simplicial_complex_d::Point_cloud_d&, const std::vector<std::uint32_t>&, int, const std::vector<std::uint32_t>&);
#endif

inline std::vector<Simplex_key> local_delaunay_faces(const Simplicial_complex_d::Point_cloud_d& points,
                                                     const std::vector<std::uint32_t>& ids, int k,
                                                     const std::vector<std::uint32_t>& allowed)
{
  return local_delaunay_faces_in<CGAL::Epick_d<CGAL::Dynamic_dimension_tag>>(points, ids, k, allowed);
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LOCAL_DELAUNAY_FACES_H
