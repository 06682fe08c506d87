// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The consistent simplices around a hole of the repair (k = 2,
// internal/Star_repair.h), reached from the hole's rim cycles: whether they
// join two cycles (a filling that joins those would make a handle), and the
// small parts that a hole encloses (islands where the stars happen to agree
// inside a region), which the last try takes into the hole.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_RIM_PARTS_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_RIM_PARTS_H

#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Hole_filling.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Surface_patch.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

class Rim_parts
{
public:
  // `stars`: flat, of width `width`; `consistent`: whether a simplex is in
  // the stars of all its vertices.
  Rim_parts(const std::vector<std::vector<std::uint32_t>>& stars, std::size_t width,
            std::function<bool(const Simplex_key&)> consistent)
    : stars_(stars), width_(width), consistent_(std::move(consistent))
  {}

  // The vertices joined to cycle `c` of `cycles` by consistent simplices
  // outside the hole (not `removed`), into `part`; false when the walk meets
  // another cycle or more than `limit` vertices.
  bool part_of_rim(const std::vector<std::vector<std::uint32_t>>& cycles, std::size_t c,
                   const std::set<Simplex_key>& removed, std::size_t limit, std::set<std::uint32_t>& part) const
  {
    std::set<std::uint32_t> others;
    for(std::size_t d = 0; d < cycles.size(); ++d)
      if(d != c) others.insert(cycles[d].begin(), cycles[d].end());
    part.clear();
    part.insert(cycles[c].begin(), cycles[c].end());
    std::vector<std::uint32_t> todo(cycles[c].begin(), cycles[c].end());
    while(!todo.empty()) {
      const std::uint32_t v = todo.back();
      todo.pop_back();
      if(others.count(v) || part.size() > limit) return false;
      for(const std::uint32_t* s : Flat_simplices(stars_[v], width_)) {
        const Simplex_key key(s, s + width_);
        if(removed.count(key) || !consistent_(key)) continue;
        for(std::uint32_t w : key)
          if(part.insert(w).second) todo.push_back(w);
      }
    }
    return true;
  }

  // Whether no two of the rim's `cycles` are joined by the consistent
  // simplices outside the hole: a filling that joins them then joins parts
  // (a band around a leg) and makes no handle.
  bool apart(const std::vector<std::vector<std::uint32_t>>& cycles, const std::set<Simplex_key>& removed) const
  {
    std::set<std::uint32_t> part;
    for(std::size_t c = 0; c < cycles.size(); ++c)
      if(!part_of_rim(cycles, c, removed, stars_.size(), part)) return false;
    return true;
  }

  // The last try (k = 2): the small parts that the hole encloses (a rim
  // cycle, not the longest, whose consistent part is within island_vertices
  // and meets no other cycle), whose stars agree inside a region, join the
  // hole, so that it becomes a disk. Whether any did.
  bool take_in_islands(const Hole& hole, std::set<std::uint32_t>& vertices, std::set<Simplex_key>& removed) const
  {
    const std::vector<std::vector<std::uint32_t>> cycles = rim_cycles(hole);
    bool any = false;
    std::set<std::uint32_t> part;
    for(std::size_t c = 1; c < cycles.size(); ++c) {
      if(!part_of_rim(cycles, c, removed, island_vertices, part)) continue;
      for(std::uint32_t v : part)
        for(const std::uint32_t* s : Flat_simplices(stars_[v], width_)) {
          const Simplex_key key(s, s + width_);
          if(std::all_of(key.begin(), key.end(), [&](std::uint32_t w) { return part.count(w) != 0; })) removed.insert(key);
        }
      vertices.insert(part.begin(), part.end());
      any = true;
    }
    return any;
  }

  static constexpr std::size_t island_vertices = 100;

private:
  const std::vector<std::vector<std::uint32_t>>& stars_;
  std::size_t width_;
  std::function<bool(const Simplex_key&)> consistent_;
};

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_RIM_PARTS_H
