// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTRINSIC_DIMENSION_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTRINSIC_DIMENSION_H

#include <CGAL/Simplicial_complex_d/internal/Compiled_functions.h>
#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef
An estimate of the dimension of the manifold a point cloud was sampled from.
*/
struct Intrinsic_dimension_estimate
{
  /// The most frequent local dimension: the estimate.
  int dimension;
  /// The mean local dimension over the points examined.
  double mean_local_dimension;
  /// Fraction of the points examined whose local dimension is `dimension`.
  double agreement;
  /// Number of points examined.
  std::size_t points_used;
  /// Neighbors of each point examined: the scale of the estimate.
  std::size_t neighbors = 0;
};

/*!
\ingroup PkgSimplicialComplexDRef

Estimates the intrinsic dimension of `points` by local principal component
analysis: at each of at most `max_points` evenly spaced points, the local
dimension is the number of principal axes of the point and its `neighbors`
nearest neighbors needed to explain `explained_variance` of their variance;
the estimate is the most frequent local dimension.

This is robust to structured samples (grids), on which the
maximum-likelihood estimator of Levina and Bickel, which assumes a Poisson
process, goes wrong (it gives 2.5 for the grid-like torus `tore3D_1307.off`
and 3.7 for `SO3_10000.off`). Like every estimator it answers at the scale of
the neighborhood: a curve that winds more tightly than the sampling step
looks two-dimensional.

\throws std::invalid_argument when there are fewer than `neighbors + 1` points.
*/
CGAL_SIMPLICIAL_COMPLEX_D_INLINE Intrinsic_dimension_estimate estimate_intrinsic_dimension(const Point_cloud_d& points,
                                                                                           const Neighbor_search_d& search,
                                                                                           std::size_t neighbors = 20,
                                                                                           double explained_variance = 0.9,
                                                                                           std::size_t max_points = 1000);

/*!
\ingroup PkgSimplicialComplexDRef
The intrinsic dimension estimated at several neighborhood sizes.
*/
struct Intrinsic_dimension_across_scales
{
  /// The estimate used: the one at the middle neighborhood size.
  Intrinsic_dimension_estimate estimate;
  /// The estimate at each neighborhood size, smallest first.
  std::vector<Intrinsic_dimension_estimate> by_scale;
  /// Empty when every scale gives `estimate.dimension`; otherwise a
  /// sentence for the user ("the estimated dimension differs between
  /// scales: 2 with 10 neighbors, 1 with 20, 1 with 40 (k = 1, the estimate
  /// at 20 neighbors, is used)"), and the sentence that says `max_dimension`
  /// capped the estimate.
  std::string warning;
  /// The estimate before `max_dimension` capped it (equal to `estimate.dimension` when it did not).
  int uncapped_dimension = 0;
};

/*!
\ingroup PkgSimplicialComplexDRef

`estimate_intrinsic_dimension()` with 10, 20 and 40 neighbors (those that
the number of points allows, at least one); the estimate used is the one
with 20 (or the middle size kept). A sample whose answer depends on the
scale (a thin band that is a surface at 10 neighbors and a curve at 40, or
noise of the size of the sampling step) gets a warning, since no single
`k` describes it.

With `max_dimension > 0` the estimate is at most `max_dimension`: the
tangential complex needs `k < D`, and a thin part whose thickness the
sample resolves (a blade, a shell) looks `D`-dimensional at every scale
though the user's manifold is its surface. A capped estimate says so in
`warning`.

\throws std::invalid_argument when there are fewer than 11 points.
*/
CGAL_SIMPLICIAL_COMPLEX_D_INLINE Intrinsic_dimension_across_scales estimate_intrinsic_dimension_across_scales(const Point_cloud_d& points,
                                                                                                              const Neighbor_search_d& search,
                                                                                                              int max_dimension = 0);

} // namespace Simplicial_complex_d
} // namespace CGAL

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED
#include <CGAL/Simplicial_complex_d/internal/Intrinsic_dimension_impl.h>
#endif

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTRINSIC_DIMENSION_H
