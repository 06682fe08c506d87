// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Point indices along a Hilbert curve (CGAL's median Hilbert sort), for
// loops whose neighboring iterations should touch neighboring memory.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_HILBERT_ORDER_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_HILBERT_ORDER_H

#include <CGAL/hilbert_sort.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

// What CGAL's median Hilbert sort needs of a SpatialSortingTraits_d, on
// point indices into `m` coordinates a point, stored point after point.
struct Index_sort_traits
{
  using Point_d = std::uint32_t;
  const double* base;
  int m;
  struct Point_dimension_d
  {
    int m;
    int operator()(Point_d) const { return m; }
  };
  struct Less_coordinate_d
  {
    const double* base;
    int m;
    bool operator()(Point_d p, Point_d q, int c) const
    { return base[std::size_t(p) * std::size_t(m) + std::size_t(c)] < base[std::size_t(q) * std::size_t(m) + std::size_t(c)]; }
  };
  Point_dimension_d point_dimension_d_object() const { return {m}; }
  Less_coordinate_d less_coordinate_d_object() const { return {base, m}; }
};

// The `n` points of `m` coordinates at `base`, as indices along a Hilbert
// curve. Deterministic.
inline std::vector<std::uint32_t> hilbert_order(const double* base, std::size_t n, int m)
{
  std::vector<std::uint32_t> order(n);
  for(std::size_t i = 0; i < n; ++i) order[i] = std::uint32_t(i);
  if(n > 1) CGAL::hilbert_sort(order.begin(), order.end(), Index_sort_traits{base, m}, CGAL::Hilbert_sort_median_policy());
  return order;
}

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_HILBERT_ORDER_H
