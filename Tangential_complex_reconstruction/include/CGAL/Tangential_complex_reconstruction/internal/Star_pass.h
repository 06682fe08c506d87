// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The star pass's input and output, and its declaration: what the tangential
// complex needs without the local triangulations (Star_pass_impl.h).

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_PASS_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_PASS_H

#include <CGAL/Tangential_complex_reconstruction/internal/Local_star_result.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_set.h>

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/Progress.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

struct Star_pass_input
{
  const Simplicial_complex_d::Point_cloud_d& points;
  const Simplicial_complex_d::Neighbor_search_d& search;
  int k;
  std::size_t pca_neighbors;      // 0 when the tangent spaces are given
  std::size_t initial_neighbors;  // first neighborhood of a star
  // The reach of a star, in units of its point's local spacing (the
  // distance to its m-th nearest neighbor, spacing_rank()): cells whose power center is
  // farther from the point are left out, so that a star at the boundary of
  // the sample stays local. Infinite: whole stars.
  double reach_factor = std::numeric_limits<double>::infinity();
  // The points' own squared weights (nullptr: all 0) and a bound on all of
  // them, present and future, which the certificates hold against.
  const std::vector<double>* squared_weights = nullptr;
  double max_squared_weight = 0;

  double squared_weight(std::uint32_t i) const { return squared_weights ? (*squared_weights)[i] : 0.; }
};

// The input of a pass over the stars of `set`, without weights; pca_neighbors 0: the tangent spaces are set's.
inline Star_pass_input star_pass_input(const Star_set& set, const Simplicial_complex_d::Neighbor_search_d& search,
                                       std::size_t pca_neighbors)
{
  Star_pass_input in{set.points, search, set.k, pca_neighbors, set.initial_neighbors};
  in.reach_factor = set.reach_factor;
  return in;
}

// What the pass found at one point.
struct Star_pass_output
{
  Local_star_result star;
  std::uint32_t enlargements = 0, neighbors_used = 0;
  std::uint32_t duplicate_of = std::uint32_t(-1);
  double nearest_squared_distance = 0;  // to p's nearest neighbor
  double squared_spacing = 0;           // to p's m-th nearest neighbor (spacing_rank())
  double squared_reach = std::numeric_limits<double>::infinity();  // of its star's cells
  double neighbor_seconds = 0, tangent_seconds = 0, star_seconds = 0;  // CPU time of each step
};

// The rank m of the neighbor whose distance is a point's local spacing:
// 2k, but at least 6, since the gaps of a random sample of a curve make the
// distance to a point's second neighbor vary too much.
inline std::size_t spacing_rank(int k) { return (std::max)(std::size_t(6), 2 * std::size_t(k)); }

// The squared radius that bounds where the star's cells reach: its cells'
// largest power radius, or the reach when cells were left out (a point
// anywhere within the reach may then change the star).
inline double reach_of_star(const Star_pass_output& out)
{
  return out.star.truncated ? out.squared_reach : out.star.max_squared_radius;
}

// Runs the pass over the points of `subset` (nullptr: all points), output j
// for subset[j]; `bases` holds the given tangent spaces, or receives the
// estimated ones. Defined in internal/Star_pass_impl.h.
template <class ConcurrencyTag>
void star_pass(const Star_pass_input& in, const std::vector<std::uint32_t>* subset, std::vector<double>& bases,
               std::vector<Star_pass_output>& outputs, Simplicial_complex_d::internal::Progress_reporter& progress);

// The star pass instantiates four regular triangulations, most of the
// compile time of a file using the package. A project that compiles it once
// (Explicit_instantiations.h, as this one's build does in src/instances.cpp)
// defines CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED: its
// other units see this declaration only (Tangential_complex.h then does not
// include the definitions).
#ifdef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED
extern template void star_pass<CGAL::Sequential_tag>(const Star_pass_input&, const std::vector<std::uint32_t>*,
                                                     std::vector<double>&, std::vector<Star_pass_output>&,
                                                     Simplicial_complex_d::internal::Progress_reporter&);
#ifdef CGAL_LINKED_WITH_TBB
extern template void star_pass<CGAL::Parallel_tag>(const Star_pass_input&, const std::vector<std::uint32_t>*,
                                                   std::vector<double>&, std::vector<Star_pass_output>&,
                                                   Simplicial_complex_d::internal::Progress_reporter&);
#endif
#endif

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_PASS_H
