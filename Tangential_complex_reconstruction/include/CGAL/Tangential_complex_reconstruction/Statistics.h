// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_STATISTICS_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_STATISTICS_H

#include <cstddef>

namespace CGAL {
namespace Tangential_complex_reconstruction {

/*!
\ingroup PkgTangentialComplexReconstructionRef
Timings (wall-clock seconds) and counts of a tangential complex computation.
Neighbour queries, tangent spaces and stars are computed in one pass over the
points; its wall time is split between them in proportion to the CPU time of
each step.
*/
struct Statistics
{
  /// Building the neighbour search structure and all neighbour queries.
  double neighbors_seconds = 0;
  /// Estimating the tangent spaces (0 when given).
  double tangent_spaces_seconds = 0;
  /// Computing and certifying the stars.
  double stars_seconds = 0;
  /// Detecting the inconsistent simplices.
  double inconsistencies_seconds = 0;
  /// Coordinates the neighbour search works in (see `Simplicial_complex_d::Neighbor_search_d`).
  std::size_t neighbor_search_dimension = 0;
  /// Times a star's neighbourhood had to grow before it was certified.
  std::size_t neighborhood_enlargements = 0;
  /// Mean number of neighbours a star used.
  double mean_star_neighbors = 0;
  /// Largest number of neighbours a star used.
  std::size_t max_star_neighbors = 0;
  /// Stars that stay unbounded, or do not span the tangent space, even with all points:
  /// points on a boundary of the sample, or degenerate input.
  std::size_t incomplete_stars = 0;
  /// Stars without any `k`-simplex.
  std::size_t empty_stars = 0;

  /// Inconsistent simplices before `remove_inconsistencies()`.
  std::size_t initial_inconsistent_simplices = 0;
  /// Rounds of the removal.
  std::size_t removal_rounds = 0;
  /// Weights (or positions) set by the removal, counted with repetition.
  std::size_t removal_changed_points = 0;
  /// Stars recomputed by the removal, counted with repetition.
  std::size_t removal_recomputed_stars = 0;
  /// The removal stopped at its time limit.
  bool removal_time_limit_reached = false;
  /// Wall time of the removal.
  double removal_seconds = 0;
  /// Inconsistent simplices the weights and moves left to the repair (0 when it did not run).
  std::size_t inconsistent_simplices_before_repair = 0;
  /// Regions of inconsistent simplices the repair worked on.
  std::size_t repair_regions = 0;
  /// Regions the repair filled.
  std::size_t repaired_regions = 0;
  /// Simplices the repair added that none of the stars had.
  std::size_t repair_added_simplices = 0;
  /// Simplices the repair removed and did not put back.
  std::size_t repair_removed_simplices = 0;
};

} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_STATISTICS_H
