// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The state of a tangential complex, owned by one object: the points, their
// tangent spaces and weights, the star of every point with what it depends
// on, and the inconsistent simplices. The star pass fills it; the removal,
// the touched stars, the skyline, the configurations and the warnings take
// it whole.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_SET_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_SET_H

#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

struct Star_set
{
  int k = 0;
  Simplicial_complex_d::Point_cloud_d points;           // current positions
  Simplicial_complex_d::Point_cloud_d original_points;  // before the first moves; empty while none moved
  std::vector<double> bases;                            // D x k per point, orthonormal columns
  std::vector<double> squared_weights;
  // The k-simplices of each point's star: sorted ids, flat, sorted (Flat_simplex_list.h).
  std::vector<std::vector<std::uint32_t>> stars;
  std::vector<double> max_squared_radius;        // of each star's cells, or its reach (reach_of_star())
  std::vector<char> truncated;                   // stars with cells left out beyond their reach
  std::vector<double> nearest_squared_distance;  // l_p^2
  std::vector<double> squared_spacing;           // to each point's m-th nearest neighbor (spacing_rank())
  std::vector<std::uint32_t> inconsistent;       // the inconsistent k-simplices, flat, sorted
  std::size_t initial_neighbors = 0;             // first neighborhood of a star
  double reach_factor = 0;                       // of the stars, in units of the local spacing

  std::size_t size() const { return points.size(); }
  std::size_t dimension() const { return points.dimension(); }
  std::size_t width() const { return std::size_t(k) + 1; }
  // The positions the moves start from.
  const Simplicial_complex_d::Point_cloud_d& original() const
  {
    return original_points.empty() ? points : original_points;
  }

  Flat_simplices star(std::size_t p) const { return Flat_simplices(stars[p], width()); }
  Flat_simplices inconsistent_simplices() const { return Flat_simplices(inconsistent, width()); }
  std::size_t number_of_inconsistent_simplices() const { return inconsistent.size() / width(); }

  // The tangent space at p, D x k.
  Eigen::Map<const Eigen::MatrixXd> basis(std::size_t p) const
  {
    const std::size_t D = dimension();
    return Eigen::Map<const Eigen::MatrixXd>(bases.data() + p * D * std::size_t(k), Eigen::Index(D), k);
  }

  // The vertices of the star of q, q included, sorted.
  std::vector<std::uint32_t> link_of(std::uint32_t q) const
  {
    std::vector<std::uint32_t> link(stars[q]);
    std::sort(link.begin(), link.end());
    link.erase(std::unique(link.begin(), link.end()), link.end());
    return link;
  }
};

// Runs `change` (a function of a Star_set&) on a copy of `set` that then
// replaces it; when `change` throws (a cancellation), `set` is left as it
// was. What the removal of inconsistencies only reads (the tangent spaces,
// the distances, the positions the moves start from) is lent to the copy,
// not copied.
template <class Change>
auto on_copy_for_removal(Star_set& set, Change&& change)
{
  Star_set work;
  work.k = set.k;
  work.points = set.points;
  work.squared_weights = set.squared_weights;
  work.stars = set.stars;
  work.max_squared_radius = set.max_squared_radius;
  work.truncated = set.truncated;
  work.inconsistent = set.inconsistent;
  work.initial_neighbors = set.initial_neighbors;
  work.reach_factor = set.reach_factor;
  // Before any move, the positions the moves start from are the present ones.
  const bool had_original = !set.original_points.empty();
  Simplicial_complex_d::Point_cloud_d& original = had_original ? set.original_points : set.points;
  auto lend = [&] {
    std::swap(work.bases, set.bases);
    std::swap(work.nearest_squared_distance, set.nearest_squared_distance);
    std::swap(work.squared_spacing, set.squared_spacing);
    std::swap(work.original_points, original);
  };
  lend();
  try {
    auto result = change(work);
    if(!had_original && !result.moved_points) work.original_points = Simplicial_complex_d::Point_cloud_d();
    set = std::move(work);
    return result;
  } catch(...) {
    lend();  // gives back
    throw;
  }
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_SET_H
