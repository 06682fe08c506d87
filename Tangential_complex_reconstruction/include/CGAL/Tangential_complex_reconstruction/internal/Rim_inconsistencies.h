// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Inconsistencies at the boundary of the sample: a simplex that some partial
// stars have at their rim (a facet through their point in no other simplex
// of the star) and other stars lack. Taking it out of the stars that have it
// keeps each of them a fan (a half-ball), and invents nothing: the sample's
// boundary moves in by one simplex instead of being closed over. When it is
// inside a star that has it, but fits at the rim of every partial star that
// lacks it, it goes into those instead.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_RIM_INCONSISTENCIES_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_RIM_INCONSISTENCIES_H

#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// The simplices of `star` other than the one at `skip` that have the facet of
// `s` without its vertex s[drop].
inline std::size_t simplices_on_facet(const std::vector<std::uint32_t>& star, const std::uint32_t* s, std::size_t drop,
                                      std::size_t width, std::size_t skip = std::size_t(-1))
{
  std::size_t count = 0;
  for(std::size_t at = 0; at < star.size(); at += width) {
    if(at == skip) continue;
    const std::uint32_t* t = star.data() + at;
    std::size_t common = 0;
    for(std::size_t i = 0; i < width; ++i)
      if(i != drop && std::find(t, t + width, s[i]) != t + width) ++common;
    count += common == width - 1;
  }
  return count;
}

// Whether the simplex at `at` in the star of p has a facet through p that no
// other simplex of the star has.
inline bool at_rim(const std::vector<std::uint32_t>& star, std::size_t at, std::uint32_t p, std::size_t width)
{
  const std::uint32_t* s = star.data() + at;
  for(std::size_t drop = 0; drop < width; ++drop)
    if(s[drop] != p && simplices_on_facet(star, s, drop, width, at) == 0) return true;
  return false;
}

// Whether s fits at the rim of the star of p, which lacks it: each facet of s
// through p is in at most one simplex of the star, and one is in exactly one
// (the star stays one fan, or closes).
inline bool fits_at_rim(const std::vector<std::uint32_t>& star, const std::uint32_t* s, std::uint32_t p, std::size_t width)
{
  bool touches = false;
  for(std::size_t drop = 0; drop < width; ++drop) {
    if(s[drop] == p) continue;
    const std::size_t on_facet = simplices_on_facet(star, s, drop, width);
    if(on_facet > 1) return false;
    touches |= on_facet == 1;
  }
  return touches;
}

struct Rim_resolution
{
  std::size_t trimmed = 0;  // taken out of the stars that had them
  std::size_t added = 0;    // put into the stars that lacked them
};

// Resolves the inconsistent simplices at the rims of truncated stars: one at
// the rim of every star that has it (all truncated) is taken out of them;
// otherwise one that fits at the rim of every star that lacks it (all
// truncated) is put into them. Repeats while that changes something;
// `inconsistent` (flat, sorted) loses the simplices resolved.
inline Rim_resolution resolve_rim_inconsistencies(std::vector<std::vector<std::uint32_t>>& stars,
                                                  const std::vector<char>& truncated, std::size_t width,
                                                  std::vector<std::uint32_t>& inconsistent)
{
  Rim_resolution done;
  for(bool again = true; again;) {
    again = false;
    std::vector<std::uint32_t> left;
    for(std::size_t i = 0; i < inconsistent.size(); i += width) {
      const std::uint32_t* s = inconsistent.data() + i;
      bool removable = true;
      std::vector<std::pair<std::uint32_t, std::size_t>> holders;  // star, position
      for(std::size_t j = 0; j < width && removable; ++j) {
        const std::vector<std::uint32_t>& star = stars[s[j]];
        for(std::size_t at = 0; at < star.size(); at += width)
          if(std::equal(s, s + width, star.data() + at)) {
            removable = truncated[s[j]] && at_rim(star, at, s[j], width);
            holders.emplace_back(s[j], at);
            break;
          }
      }
      if(removable && !holders.empty()) {
        for(const auto& h : holders) {
          std::vector<std::uint32_t>& star = stars[h.first];
          star.erase(star.begin() + std::ptrdiff_t(h.second), star.begin() + std::ptrdiff_t(h.second + width));
        }
        ++done.trimmed;
        again = true;
        continue;
      }
      std::vector<std::uint32_t> lacking;
      bool addable = true;
      for(std::size_t j = 0; j < width && addable; ++j) {
        if(flat_contains(stars[s[j]], s, width)) continue;
        addable = truncated[s[j]] && fits_at_rim(stars[s[j]], s, s[j], width);
        lacking.push_back(s[j]);
      }
      if(addable && !lacking.empty()) {
        for(std::uint32_t q : lacking) {
          stars[q].insert(stars[q].end(), s, s + width);
          sort_flat_simplices(stars[q], width);
        }
        ++done.added;
        again = true;
        continue;
      }
      left.insert(left.end(), s, s + width);
    }
    inconsistent.swap(left);
  }
  return done;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_RIM_INCONSISTENCIES_H
