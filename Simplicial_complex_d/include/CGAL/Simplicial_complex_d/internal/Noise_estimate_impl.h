// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_NOISE_ESTIMATE_IMPL_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_NOISE_ESTIMATE_IMPL_H

// Definitions of Simplicial_complex_d/Noise_estimate.h (see internal/Compiled_functions.h).
#include <CGAL/Simplicial_complex_d/Noise_estimate.h>

namespace CGAL {
namespace Simplicial_complex_d {

CGAL_SIMPLICIAL_COMPLEX_D_INLINE double estimate_normal_spread(const Point_cloud_d& points, const Neighbor_search_d& search, int k,
                                                               std::size_t max_points)
{
  const std::size_t n = points.size(), D = points.dimension();
  if(k < 1 || std::size_t(k) >= D)
    throw std::invalid_argument("the noise estimate needs 1 <= k < D, got k = " + std::to_string(k) + " in R^" +
                                std::to_string(D));
  const std::size_t terms = std::size_t((k + 1) * (k + 2) / 2);  // 1, linear and quadratic monomials
  const std::size_t spacing_rank = (std::max)(std::size_t(6), 2 * std::size_t(k));
  const std::size_t m = (std::max)(3 * terms, spacing_rank);  // neighbors a fit uses
  if(n < m + 1) return 0;
  const std::size_t used = (std::min)(n, max_points);
  std::vector<double> spread;
  Eigen::MatrixXd X(Eigen::Index(m + 1), Eigen::Index(D)), A(Eigen::Index(m + 1), Eigen::Index(terms));
  internal::Principal_axes pca;
  for(std::size_t s = 0; s < used; ++s) {
    const std::size_t i = used == n ? s : s * n / used;
    const std::vector<Neighbor> nn = search.nearest_neighbors(i, m);
    X.row(0) = Eigen::Map<const Eigen::RowVectorXd>(points.point(i), Eigen::Index(D));
    for(std::size_t r = 0; r < m; ++r)
      X.row(Eigen::Index(r + 1)) = Eigen::Map<const Eigen::RowVectorXd>(points.point(nn[r].index), Eigen::Index(D));
    X.rowwise() -= X.colwise().mean();
    internal::principal_axes_of_rows(X, pca, k);
    if(pca.axes.cols() < k) continue;  // a degenerate neighborhood says nothing
    const Eigen::MatrixXd T = X * pca.axes.leftCols(k);  // tangent coordinates
    const Eigen::MatrixXd N = X - T * pca.axes.leftCols(k).transpose();  // normal parts, in R^D
    for(Eigen::Index r = 0; r < A.rows(); ++r) {
      Eigen::Index c = 0;
      A(r, c++) = 1;
      for(int a = 0; a < k; ++a) A(r, c++) = T(r, a);
      for(int a = 0; a < k; ++a)
        for(int b = a; b < k; ++b) A(r, c++) = T(r, a) * T(r, b);
    }
    const Eigen::MatrixXd residual = N - A * A.colPivHouseholderQr().solve(N);
    const double spacing = std::sqrt(nn[spacing_rank - 1].squared_distance);
    if(spacing > 0) spread.push_back(std::sqrt(residual.squaredNorm() / double(m + 1 - terms)) / spacing);
  }
  if(spread.empty()) return 0;
  std::nth_element(spread.begin(), spread.begin() + std::ptrdiff_t(spread.size() / 2), spread.end());
  return spread[spread.size() / 2];
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_NOISE_ESTIMATE_IMPL_H
