// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How much of a complex is a cone over one vertex. While the landmarks are
// too few to sample the manifold, most witnesses see the same few landmarks
// and the witness complex is nearly a cone over its most connected vertex:
// contractible whatever the data, so its plateau of Betti numbers 1 0 ... 0
// says nothing about the manifold. At a scale that resolves a k-manifold,
// a vertex's star holds a bounded number of simplices and the fraction falls
// like 1 / (number of landmarks).

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_CONE_FRACTION_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_CONE_FRACTION_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <algorithm>
#include <cstddef>
#include <unordered_map>

namespace CGAL {
namespace Witness_complex {
namespace internal {

// The cone fraction of the complex whose simplices `for_each(f)` lists as
// `f(size, vertices)`, dimensions up to `max_dimension`: with `a` the vertex
// on most edges, the share of the simplices of dimension below
// `max_dimension` without `a` whose join with `a` is in the complex (each
// simplex of the star of `a` but `a` itself is one such join). 1 for a
// single vertex.
template <class ForEachSimplex>
double cone_fraction(int max_dimension, const ForEachSimplex& for_each)
{
  using Vertex = Simplicial_complex_d::Vertex_id;
  std::unordered_map<Vertex, std::size_t> degree;
  for_each([&](std::size_t size, const Vertex* v) {
    if(size == 2) { ++degree[v[0]]; ++degree[v[1]]; }
  });
  if(degree.empty()) return 1.;
  Vertex apex = degree.begin()->first;
  std::size_t most = 0;
  for(const auto& d : degree)
    if(d.second > most || (d.second == most && d.first < apex)) { apex = d.first; most = d.second; }
  std::size_t coned = 0, without = 0;
  for_each([&](std::size_t size, const Vertex* v) {
    const bool has_apex = std::find(v, v + size, apex) != v + size;
    if(has_apex && size > 1) ++coned;
    if(!has_apex && int(size) <= max_dimension) ++without;
  });
  return without == 0 ? 1. : double(coned) / double(without);
}

// The cone fraction of `c`.
inline double cone_fraction(int max_dimension, const Simplicial_complex_d::Abstract_simplicial_complex& c)
{
  return cone_fraction(max_dimension, [&](auto f) {
    for(int d = 0; d <= (std::min)(c.dimension(), max_dimension); ++d)
      for(auto h : c.simplices(d)) f(c.vertices(h).size(), c.vertices(h).begin());
  });
}

} // namespace internal
} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_CONE_FRACTION_H
