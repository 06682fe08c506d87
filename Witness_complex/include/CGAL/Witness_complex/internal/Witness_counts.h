// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The simplices witnessed during the multi-scale reconstruction, each with
// the number of witnesses that give it, and the largest complex of the
// simplices given at least once. Every simplex is stored with its faces and
// the indices of its facets, and the simplices with a positive count are
// kept on a list, so that a step finds its complex and Betti numbers in time
// proportional to that complex, without hashing and without looking at the
// many simplices no witness gives any more.

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_WITNESS_COUNTS_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_WITNESS_COUNTS_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/internal/Simplex_table.h>
#include <CGAL/Simplicial_complex_d/internal/Z2_column_reduction.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Witness_complex {
namespace internal {

class Witness_counts
{
public:
  using Vertex = Simplicial_complex_d::Vertex_id;
  using Table = Simplicial_complex_d::internal::Simplex_table;
  using Index = Table::Index;
  using Members = std::vector<std::vector<Index>>;

  // The index of the sorted simplex `v` of `size` vertices; a new one is
  // stored with its faces, at count 0.
  Index index(const Vertex* v, std::size_t size)
  {
    while(levels_.size() < size) levels_.emplace_back(levels_.size() + 1);
    Level& level = levels_[size - 1];
    // Witnesses redone one after the other are neighbors and name the same
    // simplices: a small table of the last index met at each hash answers
    // most lookups from the cache, without probing the large table.
    std::uint64_t h = 0;
    for(std::size_t k = 0; k < size; ++k) h = (h + v[k]) * 0x9E3779B97F4A7C15ull;
    Index& recent = level.recent[std::size_t(h >> 52)];
    if(recent != Table::npos && same_vertices(v, level.table.vertices(recent), size)) return recent;
    const auto inserted = level.table.insert(v);
    recent = inserted.first;
    if(!inserted.second) return inserted.first;
    level.count.push_back(0);
    level.listed.push_back(0);
    level.stamp.push_back(0);
    level.rank.push_back(0);
    if(size > 1) {
      std::array<Vertex, 32> facet;
      CGAL_assertion(size <= facet.size());
      std::array<Index, 33> facets;
      for(std::size_t drop = 0; drop < size; ++drop) {
        std::copy(v, v + drop, facet.begin());
        std::copy(v + drop + 1, v + size, facet.begin() + std::ptrdiff_t(drop));
        facets[drop] = index(facet.data(), size - 1);
      }
      level.facets.insert(level.facets.end(), facets.begin(), facets.begin() + std::ptrdiff_t(size));
    }
    return inserted.first;
  }

  // Adds `delta` witnesses to simplex `i` of `size` vertices.
  void add(std::size_t size, Index i, int delta)
  {
    Level& level = levels_[size - 1];
    level.count[i] += delta;
    CGAL_assertion(level.count[i] >= 0);
    if(level.count[i] > 0 && !level.listed[i]) {
      level.listed[i] = 1;
      level.live.push_back(i);
    }
  }

  int count(std::size_t size, Index i) const { return levels_[size - 1].count[i]; }

  // Finds the complex: the simplices with a positive count whose facets are all in it.
  void update_complex()
  {
    ++stamp_;
    for(std::size_t d = 0; d < levels_.size(); ++d) {
      Level& level = levels_[d];
      std::size_t kept = 0;
      level.members.clear();
      for(Index i : level.live) {
        if(level.count[i] == 0) { level.listed[i] = 0; continue; }
        level.live[kept++] = i;
        if(d > 0 && !facets_in(d, i)) continue;
        level.stamp[i] = stamp_;
        level.rank[i] = Index(level.members.size());
        level.members.push_back(i);
      }
      level.live.resize(kept);
    }
  }

  // The complex found by the last `update_complex()`, by dimension.
  Members members() const
  {
    Members m;
    for(const Level& level : levels_) m.push_back(level.members);
    return m;
  }

  // Calls `f(size, sorted vertices)` for each simplex of the complex found last.
  template <class F>
  void for_each_member(const F& f) const
  {
    for(std::size_t d = 0; d < levels_.size(); ++d)
      for(Index i : levels_[d].members) f(d + 1, levels_[d].table.vertices(i));
  }

  std::size_t number_of_simplices() const
  {
    std::size_t n = 0;
    for(const Level& level : levels_) n += level.members.size();
    return n;
  }

  // The Z/2 Betti numbers of the complex found last, in dimensions 0 to its dimension.
  std::vector<std::size_t> betti_numbers() const
  {
    using Position = Simplicial_complex_d::internal::Z2_column_reduction::Position;
    std::size_t top = levels_.size();
    while(top > 0 && levels_[top - 1].members.empty()) --top;
    if(top == 0) return {};
    std::vector<Position> offset(top + 1, 0);
    for(std::size_t d = 0; d < top; ++d) offset[d + 1] = offset[d] + Position(levels_[d].members.size());
    std::vector<int> dimension_of(offset[top]);
    for(std::size_t d = 0; d < top; ++d)
      std::fill(dimension_of.begin() + offset[d], dimension_of.begin() + offset[d + 1], int(d));
    Simplicial_complex_d::internal::Z2_column_reduction reduction;
    reduction.run(dimension_of, [&](Position j, std::vector<Position>& column) {
      const std::size_t d = std::size_t(dimension_of[j]);
      const Index i = levels_[d].members[j - offset[d]];
      for(std::size_t k = 0; k <= d; ++k)
        column.push_back(offset[d - 1] + levels_[d - 1].rank[levels_[d].facets[i * (d + 1) + k]]);
      std::sort(column.begin(), column.end());
    });
    std::vector<std::size_t> betti(top, 0);
    for(Position j = 0; j < Position(dimension_of.size()); ++j)
      if(reduction.pivot_of(j) == reduction.none && reduction.destroyer_of(j) == reduction.none)
        ++betti[std::size_t(dimension_of[j])];
    return betti;
  }

  // The complex made of `members` (the complex found last by default).
  Simplicial_complex_d::Abstract_simplicial_complex complex(const Members& members) const
  {
    Simplicial_complex_d::Abstract_simplicial_complex c;
    for(std::size_t d = 0; d < members.size() && d < levels_.size(); ++d) {
      c.reserve(int(d), members[d].size());
      for(Index i : members[d]) {
        const Vertex* v = levels_[d].table.vertices(i);
        c.insert(std::vector<Vertex>(v, v + d + 1));
      }
    }
    return c;
  }

  Simplicial_complex_d::Abstract_simplicial_complex complex() const { return complex(members()); }

  // The edges with a positive count, as sorted vertex pairs (the lazy
  // complex's 1-skeleton, whose vertices are all landmarks, counted or not).
  // Exact after `update_complex()`, which drops the stale ones.
  std::vector<std::array<Vertex, 2>> counted_edges() const
  {
    std::vector<std::array<Vertex, 2>> e;
    if(levels_.size() < 2) return e;
    for(Index i : levels_[1].live)
      if(levels_[1].count[i] > 0) {
        const Vertex* v = levels_[1].table.vertices(i);
        e.push_back({v[0], v[1]});
      }
    return e;
  }

private:
  // A loop, not std::equal: that calls memcmp, slow for the few vertices of a simplex.
  static bool same_vertices(const Vertex* a, const Vertex* b, std::size_t size)
  {
    for(std::size_t k = 0; k < size; ++k)
      if(a[k] != b[k]) return false;
    return true;
  }

  struct Level
  {
    explicit Level(std::size_t width) : table(width), recent(std::size_t(1) << 12, Table::npos) {}
    Table table;
    std::vector<Index> recent;       // by a hash of the vertices: an index met lately
    std::vector<int> count;
    std::vector<Index> facets;       // (d + 1) per simplex, facet k omits vertex k
    std::vector<char> listed;        // on `live`
    std::vector<std::uint32_t> stamp;  // `stamp_` when in the complex found last
    std::vector<Index> rank;         // position in `members` when in it
    std::vector<Index> live;         // simplices with a positive count (and some stale ones)
    std::vector<Index> members;      // the complex found last
  };

  bool facets_in(std::size_t d, Index i) const
  {
    const Level& below = levels_[d - 1];
    const Index* f = levels_[d].facets.data() + std::size_t(i) * (d + 1);
    for(std::size_t k = 0; k <= d; ++k)
      if(below.stamp[f[k]] != stamp_) return false;
    return true;
  }

  std::vector<Level> levels_;
  std::uint32_t stamp_ = 0;
};

} // namespace internal
} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_WITNESS_COUNTS_H
