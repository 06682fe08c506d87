// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_COFACE_INDEX_H
#define CGAL_SIMPLICIAL_COMPLEX_D_COFACE_INDEX_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef

For each vertex of a complex, the simplices of positive dimension that contain
it; answers stars and links in time proportional to the star of one vertex.

The index is a snapshot: simplices inserted into the complex after its
construction are not seen.
*/
class Coface_index
{
public:
  /// Builds the index of `complex`, which must outlive it.
  explicit Coface_index(const Abstract_simplicial_complex& complex) : complex_(complex)
  {
    std::size_t n = complex.number_of_vertices();
    // Vertex ids to positions by an array when the ids are dense enough (the
    // usual case: point indices), else by the complex's hash table.
    Vertex_id largest = 0;
    for(Simplex_handle v : complex.simplices(0)) largest = (std::max)(largest, complex.vertices(v)[0]);
    if(n > 0 && std::size_t(largest) < 4 * n + 1024) {
      position_of_id_.assign(std::size_t(largest) + 1, Simplex_handle::Index(-1));
      for(Simplex_handle v : complex.simplices(0)) position_of_id_[complex.vertices(v)[0]] = v.index;
    }
    offsets_.assign(n + 1, 0);
    for(int d = 1; d <= complex.dimension(); ++d)
      for(Simplex_handle s : complex.simplices(d))
        for(Vertex_id v : complex.vertices(s)) ++offsets_[position(v) + 1];
    for(std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
    cofaces_.resize(offsets_[n]);
    std::vector<std::size_t> next(offsets_.begin(), offsets_.end() - 1);
    for(int d = 1; d <= complex.dimension(); ++d)
      for(Simplex_handle s : complex.simplices(d))
        for(Vertex_id v : complex.vertices(s)) cofaces_[next[position(v)]++] = s;
  }

  /// The simplices that contain `s`, `s` included, by increasing dimension.
  std::vector<Simplex_handle> star(Simplex_handle s) const
  {
    Vertex_range sv = complex_.vertices(s);
    // Scan the shortest vertex list: every coface of s is in each of them.
    std::size_t best = position(sv[0]);
    for(Vertex_id v : sv)
      if(degree(position(v)) < degree(best)) best = position(v);
    std::vector<Simplex_handle> result{s};
    if(s.dimension == 0) {  // every simplex on a vertex's list contains it
      result.insert(result.end(), cofaces_.begin() + std::ptrdiff_t(offsets_[best]),
                    cofaces_.begin() + std::ptrdiff_t(offsets_[best + 1]));
      return result;
    }
    for(std::size_t k = offsets_[best]; k < offsets_[best + 1]; ++k) {
      Simplex_handle t = cofaces_[k];
      if(t.dimension <= s.dimension) continue;
      Vertex_range tv = complex_.vertices(t);
      if(std::includes(tv.begin(), tv.end(), sv.begin(), sv.end())) result.push_back(t);
    }
    return result;
  }

  /// The link of `s`: the faces `t - s` of the simplices `t` that contain `s`
  /// strictly, as a complex over the same vertex ids (empty for a maximal simplex).
  Abstract_simplicial_complex link(Simplex_handle s) const
  {
    Abstract_simplicial_complex result;
    Vertex_range sv = complex_.vertices(s);
    std::vector<Vertex_id> rest;
    for(Simplex_handle t : star(s)) {
      if(t == s) continue;
      Vertex_range tv = complex_.vertices(t);
      rest.clear();
      std::set_difference(tv.begin(), tv.end(), sv.begin(), sv.end(), std::back_inserter(rest));
      result.insert(rest);
    }
    return result;
  }

  /// Number of simplices of positive dimension that contain the vertex `v`.
  std::size_t degree_of_vertex(Vertex_id v) const { return degree(position(v)); }

private:
  std::size_t position(Vertex_id v) const
  {
    if(!position_of_id_.empty()) {
      CGAL_precondition_msg(v < position_of_id_.size() && position_of_id_[v] != Simplex_handle::Index(-1),
                            "vertex is not in the complex");
      return position_of_id_[v];
    }
    auto h = complex_.find_sorted(&v, 0);
    CGAL_precondition_msg(bool(h), "vertex is not in the complex");
    return h->index;
  }
  std::size_t degree(std::size_t p) const { return offsets_[p + 1] - offsets_[p]; }

  const Abstract_simplicial_complex& complex_;
  std::vector<Simplex_handle::Index> position_of_id_;  // empty: positions from the complex's hash table
  std::vector<std::size_t> offsets_;
  std::vector<Simplex_handle> cofaces_;
};

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_COFACE_INDEX_H
