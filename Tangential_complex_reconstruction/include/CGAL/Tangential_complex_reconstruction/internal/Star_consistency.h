// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Inconsistencies between stars: a k-simplex in the star of one of its
// vertices that is missing from the star of another.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_CONSISTENCY_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_CONSISTENCY_H

#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>

#include <algorithm>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// The simplices of the stars, each once (taken from the smallest of its
// vertices whose star has it), flattened (width ids each) in the order of that
// vertex and of its star; with `only_inconsistent`, only those missing from
// the star of one of their vertices. With Parallel_tag the points are
// checked in parallel, by blocks, with the same result.
template <class ConcurrencyTag = CGAL::Sequential_tag>
std::vector<std::uint32_t> simplices_of_stars(const std::vector<std::vector<std::uint32_t>>& stars, std::size_t width,
                                              bool only_inconsistent)
{
  constexpr std::size_t block = 4096;
  std::vector<std::vector<std::uint32_t>> found((stars.size() + block - 1) / block);
  Simplicial_complex_d::internal::parallel_for<ConcurrencyTag>(found.size(), [&](std::size_t b) {
    for(std::uint32_t p = std::uint32_t(b * block); p < (std::min)(stars.size(), (b + 1) * block); ++p) {
      for(const std::uint32_t* simplex : Flat_simplices(stars[p], width)) {
        bool seen_before = false, consistent = true;
        for(std::size_t i = 0; i < width && !seen_before; ++i) {
          std::uint32_t q = simplex[i];
          if(q == p || (!only_inconsistent && q > p)) continue;
          bool has = flat_contains(stars[q], simplex, width);
          if(!has) consistent = false;
          else if(q < p) seen_before = true;
        }
        if(!seen_before && (!only_inconsistent || !consistent)) found[b].insert(found[b].end(), simplex, simplex + width);
      }
    }
  }, 1);
  std::vector<std::uint32_t> all;
  for(const std::vector<std::uint32_t>& f : found) all.insert(all.end(), f.begin(), f.end());
  return all;
}

// The inconsistent simplices, each once, sorted, flattened (width ids each).
template <class ConcurrencyTag = CGAL::Sequential_tag>
std::vector<std::uint32_t> inconsistent_simplices(const std::vector<std::vector<std::uint32_t>>& stars,
                                                  std::size_t width)
{
  std::vector<std::uint32_t> all = simplices_of_stars<ConcurrencyTag>(stars, width, true);
  sort_flat_simplices(all, width);  // already unique; sorted for a deterministic order
  return all;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_CONSISTENCY_H
