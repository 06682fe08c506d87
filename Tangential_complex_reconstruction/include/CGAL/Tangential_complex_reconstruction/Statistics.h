// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_STATISTICS_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_STATISTICS_H

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {

/*!
\ingroup PkgTangentialComplexReconstructionRef
Timings (wall-clock seconds) and counts of a tangential complex computation.
Neighbor queries, tangent spaces and stars are computed in one pass over the
points; its wall time is split between them in proportion to the CPU time of
each step.
*/
struct Statistics
{
  /// Building the neighbor search structure and all neighbor queries.
  double neighbors_seconds = 0;
  /// Estimating the tangent spaces (0 when given).
  double tangent_spaces_seconds = 0;
  /// Computing and certifying the stars.
  double stars_seconds = 0;
  /// Detecting the inconsistent simplices.
  double inconsistencies_seconds = 0;
  /// Coordinates the neighbor search works in (see `Simplicial_complex_d::Neighbor_search_d`).
  std::size_t neighbor_search_dimension = 0;
  /// Times a star's neighborhood had to grow before it was certified.
  std::size_t neighborhood_enlargements = 0;
  /// Mean number of neighbors a star used.
  double mean_star_neighbors = 0;
  /// Largest number of neighbors a star used.
  std::size_t max_star_neighbors = 0;
  /// Stars that do not span the tangent space, or stay unbounded with whole stars
  /// (`star_reach` infinite), even with all points: degenerate input.
  std::size_t incomplete_stars = 0;
  /// Stars with cells left out beyond their reach (see the named parameter `star_reach`):
  /// points at the boundary of the sample.
  std::size_t truncated_stars = 0;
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
  /// The time limit cut a round of the removal short: that round's weights
  /// and moves were undone (its work is lost, the state is the previous round's).
  bool removal_round_undone = false;
  /// The rounds of the automatic strategy stopped before the time limit: the last 20 rounds of moves
  /// lowered the fewest inconsistencies by less than a tenth (more rounds would only spend the time limit).
  bool removal_moves_stalled = false;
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
  /// Inconsistent regions at the boundary of the sample that the repair left as they are
  /// (without the named parameter `closed_manifold`, it does not close the sample's boundary).
  std::size_t repair_boundary_regions = 0;
  /// Regions the repair retriangulated: by the last repair, for `k = 2`, regions inside the sample
  /// into disks or bands of short simplices; with `closed_manifold`, any region.
  std::size_t repair_retriangulated_regions = 0;
  /// Of those, for `k = 2`, the regions filled from a chart of the region (its rim cycles on
  /// circles, its other points placed by a harmonic map, the chart's Delaunay triangles), tried
  /// before the search over candidates.
  std::size_t repair_chart_fillings = 0;
  /// Vertices a retriangulation left out and put back by subdividing a simplex they project into.
  std::size_t repair_reinserted_vertices = 0;
  /// Vertices a retriangulation left out that project into none of its simplices: they stay out.
  std::size_t repair_left_out_vertices = 0;
  /// Fillings the repair refused because they would change the topology (`k = 2`: not planar).
  std::size_t repair_refused_fillings = 0;
  /// Inconsistent regions the repair did not try: it stopped at its share of the time limit (the last
  /// repair a twelfth of it, at least a second, and never past the limit itself).
  std::size_t repair_untried_regions = 0;
  /// Seconds the repair took, every try of it (part of `removal_seconds`).
  double repair_seconds = 0;
  /// Inconsistent simplices at the rim of partial stars (at the boundary of the sample) taken out
  /// of the stars that had them.
  std::size_t trimmed_rim_simplices = 0;
  /// Inconsistent simplices that fit at the rim of the partial stars that lacked them, put into those stars.
  std::size_t added_rim_simplices = 0;
  /// `k`-simplices of the complex with an edge longer than `long_simplex_factor` times the local
  /// spacing of its vertices (the largest distance from one of them to its `max(2k, 6)`-th nearest neighbor).
  std::size_t long_simplices = 0;
  /// Regions of the inconsistent simplices left (sets of them joined where they share a vertex).
  std::size_t inconsistent_regions_left = 0;
  /// Vertices of the largest of those regions (0 when none is left).
  std::size_t largest_inconsistent_region_vertices = 0;
  /// How far the points spread across the manifold, relative to the sample spacing
  /// (`Simplicial_complex_d::estimate_normal_spread()`); above `noisy_spread` the sample looks noisy.
  double normal_spread = 0;
  /// The spread above which a warning advises denoising.
  static constexpr double noisy_spread = 0.03;
  /// The factor of `long_simplices`.
  static constexpr double long_simplex_factor = 4.;
  /// The share of the points above which a region left inconsistent is said
  /// to be too wide for the repair, a sign of a sample too sparse for `k`.
  static constexpr double wide_region_share = 0.05;

  /// What a user should read before trusting the result, in plain sentences with their numbers:
  /// inconsistencies left (and a region of them too wide to repair), regions left open at the boundary of the sample or retriangulated,
  /// long simplices, a removal stopped by its time limit, a sample that looks noisy. Empty when
  /// all is well.
  std::vector<std::string> warnings;
};

} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_STATISTICS_H
