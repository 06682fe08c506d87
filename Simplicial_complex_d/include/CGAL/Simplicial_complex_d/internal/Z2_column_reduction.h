// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Column reduction of a Z/2 boundary matrix with clearing (the "twist" of
// Chen and Kerber): columns are reduced from the top dimension down, and a
// column that is the pivot of a reduced column of the dimension above is
// zeroed without being reduced. Columns are sorted vectors of row positions.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_Z2_COLUMN_REDUCTION_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_Z2_COLUMN_REDUCTION_H

#include <algorithm>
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
    reduced_.clear();
    reduced_index_.assign(n, none);

    int top = 0;
    for(int d : dimension_of) top = (std::max)(top, d);
    std::vector<std::vector<Position>> by_dimension(top + 1);
    for(Position j = 0; j < Position(n); ++j) by_dimension[dimension_of[j]].push_back(j);

    std::vector<Position> column, scratch;
    for(int d = top; d >= 1; --d) {
      for(Position j : by_dimension[d]) {
        if(cleared_[j]) continue;
        column.clear();
        boundary(j, column);
        while(!column.empty()) {
          Position other = column_of_pivot_[column.back()];
          if(other == none) break;
          add(reduced_[reduced_index_[other]], column, scratch);
        }
        if(column.empty()) continue;
        Position low = column.back();
        pivot_of_column_[j] = low;
        column_of_pivot_[low] = j;
        cleared_[low] = 1;  // a creator's column reduces to zero: skip it
        reduced_index_[j] = Position(reduced_.size());
        reduced_.push_back(column);
      }
    }
  }

  /// The position paired with creator `i` as its destroyer, or `none`.
  Position destroyer_of(Position i) const { return column_of_pivot_[i]; }
  /// The creator destroyed by `j`, or `none` when `j` creates a class.
  Position pivot_of(Position j) const { return pivot_of_column_[j]; }

private:
  // column <- column + other over Z/2 (symmetric difference of sorted lists).
  static void add(const std::vector<Position>& other, std::vector<Position>& column,
                  std::vector<Position>& scratch)
  {
    scratch.clear();
    std::set_symmetric_difference(column.begin(), column.end(), other.begin(), other.end(),
                                  std::back_inserter(scratch));
    column.swap(scratch);
  }

  std::vector<Position> pivot_of_column_, column_of_pivot_, reduced_index_;
  std::vector<char> cleared_;
  std::vector<std::vector<Position>> reduced_;
};

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_Z2_COLUMN_REDUCTION_H
