// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Union-find over [0, n), with path halving. The root of a set is its
// smallest element, so roots do not depend on the order of the unions.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_UNION_FIND_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_UNION_FIND_H

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

template <class Index = std::size_t>
class Union_find
{
public:
  explicit Union_find(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), Index(0)); }

  Index root(Index x)
  {
    while(parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }

  void unite(Index a, Index b)
  {
    a = root(a);
    b = root(b);
    if(a != b) parent_[(std::max)(a, b)] = (std::min)(a, b);
  }

private:
  std::vector<Index> parent_;
};

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_UNION_FIND_H
