// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Column reduction of a Z/2 boundary matrix with clearing (the "twist" of
// Chen and Kerber): columns are reduced from the top dimension down, and a
// column that is the pivot of a reduced column of the dimension above is
// zeroed without being reduced. Columns are sorted vectors of row positions;
// edges are paired by union-find instead of column additions.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_Z2_COLUMN_REDUCTION_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_Z2_COLUMN_REDUCTION_H

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

class Z2_column_reduction
{
public:
  using Position = std::uint32_t;
  static constexpr Position none = (std::numeric_limits<Position>::max)();

  /// `dimension_of[j]` is the dimension of the simplex at filtration position
  /// j; `boundary(j, column)` fills `column` with the sorted positions of its
  /// facets, which all come before j.
  template <class Boundary>
  void run(const std::vector<int>& dimension_of, Boundary boundary)
  {
    std::size_t n = dimension_of.size();
    pivot_of_column_.assign(n, none);
    column_of_pivot_.assign(n, none);
    cleared_.assign(n, 0);
    reduced_offsets_.assign(1, 0);
    reduced_entries_.clear();
    reduced_index_.assign(n, none);

    int top = 0;
    for(int d : dimension_of) top = (std::max)(top, d);
    std::vector<std::vector<Position>> by_dimension(top + 1);
    for(Position j = 0; j < Position(n); ++j) by_dimension[dimension_of[j]].push_back(j);

    std::vector<Position> column, scratch;
    for(int d = top; d >= 2; --d) {
      if(d == top && pair_top_by_dual_union_find(by_dimension[top], by_dimension[top - 1], boundary)) continue;
      for(Position j : by_dimension[d]) {
        if(cleared_[j]) continue;
        column.clear();
        boundary(j, column);
        while(!column.empty()) {
          Position other = column_of_pivot_[column.back()];
          if(other == none) break;
          add(reduced_index_[other], column, scratch);
        }
        if(column.empty()) continue;
        pair(column.back(), j);
        reduced_index_[j] = Position(reduced_offsets_.size() - 1);
        reduced_entries_.insert(reduced_entries_.end(), column.begin(), column.end());
        reduced_offsets_.push_back(reduced_entries_.size());
      }
    }
    if(top >= 1) reduce_edges(by_dimension[1], boundary);
  }

  /// The position paired with creator `i` as its destroyer, or `none`.
  Position destroyer_of(Position i) const { return column_of_pivot_[i]; }
  /// The creator destroyed by `j`, or `none` when `j` creates a class.
  Position pivot_of(Position j) const { return pivot_of_column_[j]; }

private:
  void pair(Position low, Position j)
  {
    pivot_of_column_[j] = low;
    column_of_pivot_[low] = j;
    cleared_[low] = 1;  // a creator's column reduces to zero: skip it
  }

  // Edges pair with vertices as in Kruskal's algorithm: an edge joining two
  // components kills the younger one, named by its oldest vertex (the
  // union-find root, the smallest position). This is the pairing the column
  // reduction would find, without its column additions.
  template <class Boundary>
  void reduce_edges(const std::vector<Position>& edges, Boundary& boundary)
  {
    std::vector<Position> parent(pivot_of_column_.size(), none), ends;
    auto root = [&](Position v) {
      while(parent[v] != none) {
        if(parent[parent[v]] != none) parent[v] = parent[parent[v]];
        v = parent[v];
      }
      return v;
    };
    for(Position j : edges) {
      if(cleared_[j]) continue;
      ends.clear();
      boundary(j, ends);
      Position a = root(ends[0]), b = root(ends[1]);
      if(a == b) continue;  // the edge closes a cycle
      if(a < b) std::swap(a, b);
      parent[a] = b;
      pair(a, j);
    }
  }

  // When every facet of the top dimension is in at most two top simplices,
  // the top pairs are found by Kruskal's algorithm on the dual graph, in
  // reverse filtration order, with a ground node for the facets in one top
  // simplex: this is the cohomology reduction of those two dimensions, whose
  // pairs are those of homology (de Silva, Morozov, Vejdemo-Johansson), and it
  // avoids the fill-in of reducing the top columns. Returns false, having
  // done nothing, when some facet has more than two top cofaces.
  template <class Boundary>
  bool pair_top_by_dual_union_find(const std::vector<Position>& tops, const std::vector<Position>& facets,
                                   Boundary& boundary)
  {
    const std::size_t n = pivot_of_column_.size();
    std::vector<std::array<Position, 2>> cofaces(n, {none, none});
    std::vector<Position> column;
    for(Position t : tops) {
      column.clear();
      boundary(t, column);
      for(Position f : column) {
        auto& c = cofaces[f];
        if(c[0] == none) c[0] = t;
        else if(c[1] == none) c[1] = t;
        else return false;
      }
    }
    // Roots are the latest top simplex of their component (the oldest in
    // reverse order), or the ground, older than all.
    const Position ground = Position(n);
    std::vector<Position> parent(n + 1, none);
    auto root = [&](Position v) {
      while(parent[v] != none) {
        if(parent[parent[v]] != none) parent[v] = parent[parent[v]];
        v = parent[v];
      }
      return v;
    };
    auto older_in_reverse = [&](Position a, Position b) { return a == ground || (b != ground && a > b); };
    for(auto f = facets.rbegin(); f != facets.rend(); ++f) {
      const auto& c = cofaces[*f];
      if(c[0] == none) continue;
      Position a = root(c[0]), b = c[1] == none ? ground : root(c[1]);
      if(a == b) continue;
      if(older_in_reverse(a, b)) std::swap(a, b);  // a is the younger root: it dies
      parent[a] = b;
      pair(*f, a);
    }
    return true;
  }

  // column <- column + reduced column r over Z/2 (symmetric difference of sorted lists).
  void add(Position r, std::vector<Position>& column, std::vector<Position>& scratch) const
  {
    scratch.clear();
    std::set_symmetric_difference(column.begin(), column.end(), reduced_entries_.begin() + reduced_offsets_[r],
                                  reduced_entries_.begin() + reduced_offsets_[r + 1], std::back_inserter(scratch));
    column.swap(scratch);
  }

  std::vector<Position> pivot_of_column_, column_of_pivot_, reduced_index_;
  std::vector<char> cleared_;
  // The reduced columns that have a pivot, one after the other.
  std::vector<std::size_t> reduced_offsets_;
  std::vector<Position> reduced_entries_;
};

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_Z2_COLUMN_REDUCTION_H
