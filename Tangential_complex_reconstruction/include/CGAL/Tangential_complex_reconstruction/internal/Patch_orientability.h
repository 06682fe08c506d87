// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Whether a hole's filling, with the kept simplices around the hole, can be
// oriented. The ring of kept simplices around a hole of a manifold and a
// filling that closes it into a larger disk are orientable even on a
// non-orientable manifold; a filling glued to the ring with a twist adds a
// cross-cap. Measured on CGAL's diplodocus.off (10^4 points by area), whose
// regions at sharp bends were retriangulated: a closed surface of R^3 with
// Z/2 Betti numbers 1 3 1, which no surface of R^3 has.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_PATCH_ORIENTABILITY_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_PATCH_ORIENTABILITY_H

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// `ring` and `filling`: k-simplices as sorted vertex ids. False when a
// (k-1)-face is in more than two of them, or when no choice of their
// orientations makes every two that share a face induce opposite ones on it.
inline bool is_orientable_patch(const std::vector<std::vector<std::uint32_t>>& ring,
                                const std::vector<std::vector<std::uint32_t>>& filling)
{
  std::vector<const std::vector<std::uint32_t>*> simplices;
  for(const auto& s : ring) simplices.push_back(&s);
  for(const auto& s : filling) simplices.push_back(&s);
  if(simplices.empty() || simplices.front()->size() < 2) return true;
  // Each face: its cofaces, and the sign (-1)^j of the vertex j each omits.
  std::map<std::vector<std::uint32_t>, std::vector<std::pair<std::size_t, int>>> cofaces;
  for(std::size_t i = 0; i < simplices.size(); ++i) {
    const auto& s = *simplices[i];
    for(std::size_t j = 0; j < s.size(); ++j) {
      std::vector<std::uint32_t> face;
      for(std::size_t t = 0; t < s.size(); ++t)
        if(t != j) face.push_back(s[t]);
      auto& list = cofaces[face];
      list.push_back({i, j % 2 == 0 ? 1 : -1});
      if(list.size() > 2) return false;
    }
  }
  std::vector<std::vector<std::pair<std::size_t, int>>> neighbors(simplices.size());
  for(const auto& f : cofaces) {
    if(f.second.size() != 2) continue;
    // Opposite induced orientations: orientation(a) * sign_a = -orientation(b) * sign_b.
    const int relation = -f.second[0].second * f.second[1].second;
    neighbors[f.second[0].first].push_back({f.second[1].first, relation});
    neighbors[f.second[1].first].push_back({f.second[0].first, relation});
  }
  std::vector<int> orientation(simplices.size(), 0);
  for(std::size_t start = 0; start < simplices.size(); ++start) {
    if(orientation[start] != 0) continue;
    orientation[start] = 1;
    std::vector<std::size_t> stack{start};
    while(!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      for(const auto& [b, relation] : neighbors[a]) {
        const int wanted = orientation[a] * relation;
        if(orientation[b] == 0) {
          orientation[b] = wanted;
          stack.push_back(b);
        } else if(orientation[b] != wanted) {
          return false;
        }
      }
    }
  }
  return true;
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_PATCH_ORIENTABILITY_H
