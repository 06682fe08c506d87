// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The removal of inconsistencies as the tangential complex calls it: its
// settings and outcome, and its declaration (the definition, with
// the local triangulations and the repair, is in Inconsistency_removal.h).

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_REMOVAL_TYPES_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_REMOVAL_TYPES_H

#include <CGAL/Tangential_complex_reconstruction/Inconsistency_removal_strategy.h>
#include <CGAL/Tangential_complex_reconstruction/Statistics.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Rim_inconsistencies.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_set.h>

#include <CGAL/Simplicial_complex_d/Progress.h>

#include <CGAL/tags.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// What the repair of the regions left inconsistent did (internal/Star_repair.h).
struct Repair_outcome
{
  std::size_t regions = 0, repaired_regions = 0, added_simplices = 0, removed_simplices = 0;
  // Regions at the boundary of the sample, left as they are (not closed over).
  std::size_t boundary_regions = 0;
  // Regions retriangulated (closed manifolds only), and the vertices that
  // went back in by subdividing a simplex they project into, or stayed out.
  std::size_t retriangulated_regions = 0, reinserted_vertices = 0, left_out_vertices = 0;
  // Of those, the ones filled from a chart (internal/Chart_filling.h).
  std::size_t chart_fillings = 0;
  // Fillings refused because they were not planar (k = 2: a handle or a cross-cap).
  std::size_t refused_fillings = 0;
  // Regions not tried: the repair stopped (its time limit) before them.
  std::size_t untried_regions = 0;
  // Parallel_tag: regions repaired ahead of their turn, in parallel, and
  // those repaired again in their turn because a region before them changed
  // what they had read (not results: they depend on the threads).
  std::size_t regions_ahead = 0;
  std::size_t redone_regions = 0;

  void add(const Repair_outcome& o)
  {
    regions += o.regions;
    repaired_regions += o.repaired_regions;
    added_simplices += o.added_simplices;
    removed_simplices += o.removed_simplices;
    boundary_regions += o.boundary_regions;
    retriangulated_regions += o.retriangulated_regions;
    chart_fillings += o.chart_fillings;
    reinserted_vertices += o.reinserted_vertices;
    left_out_vertices += o.left_out_vertices;
    refused_fillings += o.refused_fillings;
    untried_regions += o.untried_regions;
    regions_ahead += o.regions_ahead;
    redone_regions += o.redone_regions;
  }
};

struct Removal_settings
{
  Inconsistency_removal_strategy strategy = Inconsistency_removal_strategy::automatic;
  double omega = 0.45;  // relative amplitude omega_0 of weights and moves, < 1/2
  std::uint64_t seed = 0;
  double time_limit_seconds = 0;  // 0: none
  std::size_t max_rounds = 1000;
  bool repair = true;  // fill the regions left inconsistent (internal/Star_repair.h)
  bool closed_manifold = false;  // the repair may close the sample's boundary and retriangulate
};

struct Removal_outcome
{
  std::size_t rounds = 0, changed_points = 0, recomputed_stars = 0;
  bool time_limit_reached = false, moved_points = false;
  bool round_undone = false;  // the time limit cut a round short, and it was undone
  bool moves_stalled = false; // the rounds stopped: moves no longer lowered the inconsistencies
  double seconds = 0;
  double repair_seconds = 0;                   // of every repair tried, within `seconds`
  std::size_t inconsistent_before_repair = 0;  // 0 when the repair did not run
  Rim_resolution rim;                          // rim inconsistencies resolved (internal/Rim_inconsistencies.h)
  Repair_outcome repair;
};

// What the removal did, added to the statistics of the tangential complex.
inline void add_to_statistics(const Removal_outcome& outcome, Statistics& statistics)
{
  statistics.removal_rounds += outcome.rounds;
  statistics.removal_changed_points += outcome.changed_points;
  statistics.removal_recomputed_stars += outcome.recomputed_stars;
  statistics.removal_time_limit_reached = outcome.time_limit_reached;
  statistics.removal_round_undone = outcome.round_undone;
  statistics.removal_moves_stalled = outcome.moves_stalled;
  statistics.removal_seconds += outcome.seconds;
  statistics.inconsistent_simplices_before_repair = outcome.inconsistent_before_repair;
  const Repair_outcome& r = outcome.repair;
  statistics.repair_regions = r.regions;
  statistics.repaired_regions = r.repaired_regions;
  statistics.repair_added_simplices = r.added_simplices;
  statistics.repair_removed_simplices = r.removed_simplices;
  statistics.repair_boundary_regions = r.boundary_regions;
  statistics.repair_retriangulated_regions = r.retriangulated_regions;
  statistics.repair_chart_fillings = r.chart_fillings;
  statistics.repair_reinserted_vertices = r.reinserted_vertices;
  statistics.repair_left_out_vertices = r.left_out_vertices;
  statistics.repair_refused_fillings = r.refused_fillings;
  statistics.repair_untried_regions = r.untried_regions;
  statistics.repair_seconds += outcome.repair_seconds;
  statistics.trimmed_rim_simplices = outcome.rim.trimmed;
  statistics.added_rim_simplices = outcome.rim.added;
}

// Removes the inconsistencies of the stars of `set`, round after round (Inconsistency_remover).
template <class ConcurrencyTag>
Removal_outcome remove_inconsistencies_of(Star_set& set, const Removal_settings& settings,
                                          Simplicial_complex_d::internal::Progress_reporter& progress);

// Compiled once by Explicit_instantiations.h (see internal/Star_pass.h).
#ifdef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED
extern template Removal_outcome remove_inconsistencies_of<CGAL::Sequential_tag>(
  Star_set&, const Removal_settings&, Simplicial_complex_d::internal::Progress_reporter&);
#ifdef CGAL_LINKED_WITH_TBB
extern template Removal_outcome remove_inconsistencies_of<CGAL::Parallel_tag>(
  Star_set&, const Removal_settings&, Simplicial_complex_d::internal::Progress_reporter&);
#endif
#endif

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_REMOVAL_TYPES_H
