// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The stars of a Star_set computed from its points: the neighbor search,
// the tangent spaces (unless given), the certified stars and their
// inconsistencies, with the timings and counts of each phase.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_SET_CONSTRUCTION_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_SET_CONSTRUCTION_H

#include <CGAL/Tangential_complex_reconstruction/Statistics.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_consistency.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_pass.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_set.h>

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Noise_estimate.h>
#include <CGAL/Simplicial_complex_d/Progress.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// Refuses the first pair of identical (or too close) points the pass met,
// whatever the thread schedule.
inline void refuse_duplicates(const Simplicial_complex_d::Point_cloud_d& points, const std::vector<Star_pass_output>& out)
{
  for(std::size_t i = 0; i < out.size(); ++i)
    if(out[i].duplicate_of != std::uint32_t(-1)) {
      const std::string pair = "points " + std::to_string(i) + " and " + std::to_string(out[i].duplicate_of);
      const double *a = points.point(i), *b = points.point(out[i].duplicate_of);
      if(std::equal(a, a + points.dimension(), b))
        throw std::invalid_argument(pair + " are identical: remove duplicate points first");
      throw std::invalid_argument(pair + " differ, but their squared distance underflows to 0 in double precision: rescale the points");
    }
}

// Computes the stars of `set`, whose points, k, initial_neighbors and
// reach_factor are set, and whose bases are the given tangent spaces (then
// pca_neighbors is 0) or zeros of the right size (they are estimated from
// pca_neighbors neighbors). The weights are 0. Into `statistics`: the counts
// and timings of the phases; the pass's wall time is split between the
// neighbors, tangent spaces and stars in proportion to the CPU time of each.
template <class ConcurrencyTag>
void compute_stars(Star_set& set, std::size_t pca_neighbors, const Simplicial_complex_d::Progress_callback& callback,
                   Statistics& statistics)
{
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const std::size_t n = set.size();
  auto t = Clock::now();
  Simplicial_complex_d::Neighbor_search_d search(set.points);
  statistics.neighbor_search_dimension = search.projection_dimension();
  statistics.normal_spread = Simplicial_complex_d::estimate_normal_spread(set.points, search, set.k);
  const double tree_seconds = seconds(t);

  std::vector<Star_pass_output> out(n);
  t = Clock::now();
  {
    Simplicial_complex_d::internal::Progress_reporter progress(callback, "stars", n);
    star_pass<ConcurrencyTag>(star_pass_input(set, search, pca_neighbors), nullptr, set.bases, out, progress);
    progress.finish();
  }
  const double wall = seconds(t);
  refuse_duplicates(set.points, out);
  set.stars.resize(n);
  set.max_squared_radius.resize(n);
  set.truncated.assign(n, 0);
  set.nearest_squared_distance.resize(n);
  set.squared_spacing.resize(n);
  set.squared_weights.assign(n, 0.);
  double neighbor = 0, tangent = 0, star = 0;
  for(std::size_t i = 0; i < n; ++i) {
    set.max_squared_radius[i] = reach_of_star(out[i]);
    set.truncated[i] = out[i].star.truncated;
    set.nearest_squared_distance[i] = out[i].nearest_squared_distance;
    set.squared_spacing[i] = out[i].squared_spacing;
    neighbor += out[i].neighbor_seconds;
    tangent += out[i].tangent_seconds;
    star += out[i].star_seconds;
    statistics.incomplete_stars += !out[i].star.complete && !out[i].star.truncated;
    statistics.truncated_stars += out[i].star.truncated;
    statistics.neighborhood_enlargements += out[i].enlargements;
    statistics.mean_star_neighbors += double(out[i].neighbors_used) / double(n);
    statistics.max_star_neighbors = (std::max)(statistics.max_star_neighbors, std::size_t(out[i].neighbors_used));
    statistics.empty_stars += out[i].star.simplices.empty();
    set.stars[i] = std::move(out[i].star.simplices);
  }
  const double scale = neighbor + tangent + star > 0 ? wall / (neighbor + tangent + star) : 0.;
  statistics.neighbors_seconds = tree_seconds + scale * neighbor;
  statistics.tangent_spaces_seconds = scale * tangent;
  statistics.stars_seconds = scale * star;

  t = Clock::now();
  set.inconsistent = inconsistent_simplices<ConcurrencyTag>(set.stars, set.width());
  statistics.inconsistencies_seconds = seconds(t);
  statistics.initial_inconsistent_simplices = set.number_of_inconsistent_simplices();
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_SET_CONSTRUCTION_H
