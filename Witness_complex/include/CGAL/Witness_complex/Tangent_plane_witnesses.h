// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_TANGENT_PLANE_WITNESSES_H
#define CGAL_WITNESS_COMPLEX_TANGENT_PLANE_WITNESSES_H

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>
#include <CGAL/Simplicial_complex_d/internal/Random_source.h>

#include <CGAL/tags.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef

The points of a sample of a `k`-manifold followed by `per_point` more
witnesses for each, in `per_point` blocks of one per point in the sample's
order (point `n + j n + i` is the `j`-th of point `i`: its source is its
index modulo `n`). Point `i`'s are drawn uniformly in the `k`-ball of
radius half its mean distance to its 6 nearest neighbors, on the `k`-plane
of its 16 nearest (through the point, along their `k` principal axes).

Why: the witness complex of landmarks spaced `s` apart needs many witnesses
per landmark (every simplex of the restricted Delaunay triangulation needs
one in its Voronoi region). A sample of 10^4 points witnesses 300 landmarks
at most: finer landmark sets lose triangles, and their complexes fill with
holes (on a knotted tube 4 spacings thick, `b_1` rises to 116 at 1000
landmarks), so a handle narrower than the landmarks that the sample
witnesses is never on a plateau. Witnesses near the manifold fill that gap;
the landmarks stay sample points (`parameters::landmark_candidates(n)` with
the sample's `n`: an added witness farthest from the landmarks brings in its
source). The added points lie off the manifold by at most the
square of the ball's radius over the reach, as a local plane does.

Each point's witnesses come from their own random stream of `seed`: the
result does not depend on the threads.

\tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or `CGAL::Parallel_tag`.
\throws std::invalid_argument when `k` is not in [1, D).
*/
template <class ConcurrencyTag = CGAL::Sequential_tag>
Simplicial_complex_d::Point_cloud_d tangent_plane_witnesses(const Simplicial_complex_d::Point_cloud_d& points, int k,
                                                            std::size_t per_point, std::uint64_t seed = 0)
{
  const std::size_t D = points.dimension(), n = points.size();
  if(k < 1 || std::size_t(k) >= D)
    throw std::invalid_argument("tangent-plane witnesses need 1 <= k < D, got k = " + std::to_string(k) + " in R^" +
                                std::to_string(D));
  Simplicial_complex_d::Point_cloud_d out = points;
  if(per_point == 0 || n < std::size_t(k) + 2) return out;
  constexpr std::size_t plane_neighbors = 16, spacing_neighbors = 6;
  const std::size_t nn = (std::min)(n - 1, (std::max)(plane_neighbors, std::size_t(k) + 1));
  const Simplicial_complex_d::Neighbor_search_d search(points);
  std::vector<double> added(n * per_point * D);
  Simplicial_complex_d::internal::parallel_for<ConcurrencyTag>(n, [&](std::size_t i) {
    const std::vector<Simplicial_complex_d::Neighbor> near = search.nearest_neighbors(i, nn);
    Eigen::MatrixXd X(Eigen::Index(near.size() + 1), Eigen::Index(D));
    X.row(0) = Eigen::Map<const Eigen::RowVectorXd>(points.point(i), Eigen::Index(D));
    for(std::size_t r = 0; r < near.size(); ++r)
      X.row(Eigen::Index(r + 1)) = Eigen::Map<const Eigen::RowVectorXd>(points.point(near[r].index), Eigen::Index(D));
    X.rowwise() -= X.colwise().mean();
    Simplicial_complex_d::internal::Principal_axes pca;
    Simplicial_complex_d::internal::principal_axes_of_rows(X, pca, k);
    double spacing = 0;
    const std::size_t m = (std::min)(spacing_neighbors, near.size());
    for(std::size_t r = 0; r < m; ++r) spacing += std::sqrt(near[r].squared_distance);
    const double radius = 0.5 * spacing / double(m);
    Simplicial_complex_d::internal::Random_source random(Simplicial_complex_d::internal::mixed_seed(seed, i));
    Eigen::VectorXd u(k);
    for(std::size_t j = 0; j < per_point; ++j) {
      // Uniform in the k-ball: a Gaussian direction, a radius of density r^(k-1).
      for(int c = 0; c < k; ++c) u[c] = random.normal();
      const double norm = u.norm();
      const double r = norm > 0 ? radius * std::pow(random.uniform(), 1. / k) / norm : 0.;
      const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(points.point(i), Eigen::Index(D)) + pca.axes * (r * u);
      std::copy(q.data(), q.data() + D, added.data() + (j * n + i) * D);
    }
  });
  out.reserve(n * (per_point + 1));
  for(std::size_t a = 0; a < n * per_point; ++a) out.push_back(added.data() + a * D);
  return out;
}

/*!
\ingroup PkgWitnessComplexRef

How many witnesses `tangent_plane_witnesses()` adds per point by default
to a sample of `n` points for a reconstruction with at most `max_landmarks`
landmarks: enough for 100 witnesses per landmark, at most 9 (ten times the
sample), none when the sample has that many already.
*/
inline std::size_t default_tangent_plane_witnesses_per_point(std::size_t n, std::size_t max_landmarks)
{
  if(n == 0) return 0;
  const std::size_t wanted = 100 * max_landmarks, total = (wanted + n - 1) / n;
  return (std::min)(std::size_t(9), total > 0 ? total - 1 : 0);
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_TANGENT_PLANE_WITNESSES_H
