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

// The full cells of the Delaunay triangulation of the rows of `Y` (points
// of R^d, d = Y.cols()), each as the sorted `ids` of its rows; empty when the
// rows span less than R^d. A repeated row keeps its first id. A template
// over the kernel so that it can be compiled once (see Star_pass_impl.h).
template <class Kernel>
std::vector<Simplex_key> delaunay_cells_of_rows_in(const Eigen::MatrixXd& Y, const std::vector<std::uint32_t>& ids)
{
  const int d = int(Y.cols());
  using Triangulation = CGAL::Delaunay_triangulation<Kernel>;
  Triangulation dt(d);
  std::map<typename Triangulation::Vertex_handle, std::uint32_t> id_of;
  std::vector<double> c(static_cast<std::size_t>(d));
  for(Eigen::Index r = 0; r < Y.rows(); ++r) {
    for(int j = 0; j < d; ++j) c[std::size_t(j)] = Y(r, j);
    id_of.emplace(dt.insert(typename Kernel::Point_d(c.begin(), c.end())), ids[std::size_t(r)]);
  }
  if(dt.current_dimension() != d) return {};
  std::vector<Simplex_key> cells;
  for(auto cell = dt.finite_full_cells_begin(); cell != dt.finite_full_cells_end(); ++cell) {
    Simplex_key s;
    for(int j = 0; j <= d; ++j) s.push_back(id_of.at(cell->vertex(j)));
    std::sort(s.begin(), s.end());
    cells.push_back(s);
  }
  return cells;
}

#ifdef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED
extern template std::vector<Simplex_key> delaunay_cells_of_rows_in<CGAL::Epick_d<CGAL::Dynamic_dimension_tag>>(
    const Eigen::MatrixXd&, const std::vector<std::uint32_t>&);
#endif

inline std::vector<Simplex_key> delaunay_cells_of_rows(const Eigen::MatrixXd& Y, const std::vector<std::uint32_t>& ids)
{
  return delaunay_cells_of_rows_in<CGAL::Epick_d<CGAL::Dynamic_dimension_tag>>(Y, ids);
}

// The k-faces of that triangulation of the points `ids` projected onto
// their (k+1)-dimensional principal subspace, with all their vertices in
// `allowed` (sorted); sorted, without repetitions.
inline std::vector<Simplex_key> local_delaunay_faces(const Simplicial_complex_d::Point_cloud_d& points,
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
  std::set<Simplex_key> faces;
  for(const Simplex_key& cell : delaunay_cells_of_rows(Y, ids))
    for(const Simplex_key& f : facets_of(cell))
      if(std::all_of(f.begin(), f.end(), [&](std::uint32_t v) { return std::binary_search(allowed.begin(), allowed.end(), v); }))
        faces.insert(f);
  return std::vector<Simplex_key>(faces.begin(), faces.end());
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LOCAL_DELAUNAY_FACES_H
