// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_ABSTRACT_SIMPLICIAL_COMPLEX_H
#define CGAL_SIMPLICIAL_COMPLEX_D_ABSTRACT_SIMPLICIAL_COMPLEX_H

#include <CGAL/Simplicial_complex_d/Simplex_handle.h>
#include <CGAL/Simplicial_complex_d/internal/Simplex_table.h>
#include <CGAL/assertions.h>

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef

An abstract simplicial complex over integer vertex ids, of any dimension.

Inserting a simplex inserts all its faces, so the complex is always closed
under taking faces. The simplices of each dimension are stored contiguously as
sorted vertex arrays and found through a hash table; a simplex is named by a
`Simplex_handle`, its dimension and its index among the simplices of that
dimension. Indices are given in insertion order and never change, so they can
index user arrays (for example filtration values).
*/
class Abstract_simplicial_complex
{
public:
  /// Vertex id.
  using Vertex = Vertex_id;
  /// A simplex given by its vertices, sorted increasingly.
  using Simplex = std::vector<Vertex>;

  /// Inserts the simplex spanned by `vertices` (any order, repetitions
  /// ignored) and all its faces; returns the simplex's handle.
  /// \pre `vertices` is not empty.
  template <class VertexRange>
  Simplex_handle insert(const VertexRange& vertices)
  {
    Buffer v(std::begin(vertices), std::end(vertices));
    CGAL_precondition_msg(!v.empty(), "a simplex needs at least one vertex");
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    int d = int(v.size()) - 1;
    while(int(tables_.size()) <= d) tables_.emplace_back(tables_.size() + 1);
    return Simplex_handle{d, insert_sorted(v.data(), d)};
  }

  /// \overload
  Simplex_handle insert(std::initializer_list<Vertex> vertices)
  { return insert<std::initializer_list<Vertex>>(vertices); }

  /// Returns the handle of the simplex spanned by `vertices`, if it is in the complex.
  template <class VertexRange>
  std::optional<Simplex_handle> find(const VertexRange& vertices) const
  {
    Buffer v(std::begin(vertices), std::end(vertices));
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return find_sorted(v.data(), int(v.size()) - 1);
  }

  /// \overload
  std::optional<Simplex_handle> find(std::initializer_list<Vertex> vertices) const
  { return find<std::initializer_list<Vertex>>(vertices); }

  /// Handle of the simplex given by the `d + 1` sorted vertices `v`, if present.
  std::optional<Simplex_handle> find_sorted(const Vertex* v, int d) const
  {
    if(d < 0 || d >= int(tables_.size())) return std::nullopt;
    auto i = tables_[d].find(v);
    if(i == internal::Simplex_table::npos) return std::nullopt;
    return Simplex_handle{d, i};
  }

  /// Dimension of the complex: the largest dimension of its simplices, -1 when empty.
  int dimension() const
  {
    int d = int(tables_.size()) - 1;
    while(d >= 0 && tables_[d].size() == 0) --d;
    return d;
  }

  /// Number of simplices of dimension `d` (zero outside `[0, dimension()]`).
  std::size_t number_of_simplices(int d) const
  { return (d < 0 || d >= int(tables_.size())) ? 0 : tables_[d].size(); }

  /// Number of simplices of all dimensions.
  std::size_t number_of_simplices() const
  {
    std::size_t n = 0;
    for(const auto& t : tables_) n += t.size();
    return n;
  }

  /// Number of vertices (0-simplices).
  std::size_t number_of_vertices() const { return number_of_simplices(0); }

  /// The f-vector: entry `d` is the number of `d`-simplices, for `d` in `[0, dimension()]`.
  std::vector<std::size_t> f_vector() const
  {
    std::vector<std::size_t> f;
    for(int d = 0; d <= dimension(); ++d) f.push_back(number_of_simplices(d));
    return f;
  }

  /// Euler characteristic, the alternating sum of the f-vector.
  long long euler_characteristic() const
  {
    long long chi = 0;
    for(int d = 0; d <= dimension(); ++d)
      chi += (d % 2 == 0 ? 1 : -1) * static_cast<long long>(number_of_simplices(d));
    return chi;
  }

  /// The sorted vertices of `s`.
  Vertex_range vertices(Simplex_handle s) const
  {
    CGAL_precondition(s.dimension >= 0 && s.dimension < int(tables_.size()));
    CGAL_precondition(s.index < tables_[s.dimension].size());
    const Vertex* v = tables_[s.dimension].vertices(s.index);
    return Vertex_range(v, v + s.dimension + 1);
  }

  /// A copy of the sorted vertices of `s`.
  Simplex simplex(Simplex_handle s) const
  {
    Vertex_range r = vertices(s);
    return Simplex(r.begin(), r.end());
  }

  /// The handles of all simplices of dimension `d`, in index order.
  Simplex_handle_range simplices(int d) const
  { return Simplex_handle_range(d, Simplex_handle::Index(number_of_simplices(d))); }

  /// Writes the handles of the `d + 1` facets of the `d`-simplex `s` to `out`
  /// (nothing for a vertex); facet `k` omits the `k`-th vertex of `s`.
  template <class OutputIterator>
  OutputIterator facets(Simplex_handle s, OutputIterator out) const
  {
    if(s.dimension == 0) return out;
    Vertex_range v = vertices(s);
    Buffer f(v.size() - 1);
    for(std::size_t k = 0; k < v.size(); ++k) {
      std::copy(v.begin(), v.begin() + k, f.begin());
      std::copy(v.begin() + k + 1, v.end(), f.begin() + k);
      auto i = tables_[s.dimension - 1].find(f.data());
      CGAL_assertion(i != internal::Simplex_table::npos);
      *out++ = Simplex_handle{s.dimension - 1, i};
    }
    return out;
  }

  /// The simplices that are the face of no other simplex, by increasing dimension.
  std::vector<Simplex_handle> maximal_simplices() const
  {
    std::vector<Simplex_handle> result;
    std::vector<char> has_coface;
    std::vector<Simplex_handle> f;
    for(int d = 0; d <= dimension(); ++d) {
      has_coface.assign(number_of_simplices(d), 0);
      for(Simplex_handle s : simplices(d + 1)) {
        f.clear();
        facets(s, std::back_inserter(f));
        for(Simplex_handle g : f) has_coface[g.index] = 1;
      }
      for(Simplex_handle s : simplices(d))
        if(!has_coface[s.index]) result.push_back(s);
    }
    return result;
  }

  /// Prepares room for `n` simplices of dimension `d`.
  void reserve(int d, std::size_t n)
  {
    CGAL_precondition(d >= 0);
    while(int(tables_.size()) <= d) tables_.emplace_back(tables_.size() + 1);
    tables_[d].reserve(n);
  }

  /// Removes all simplices.
  void clear() { tables_.clear(); }

  /// Bytes held by the complex's storage.
  std::size_t memory_bytes() const
  {
    std::size_t b = sizeof(*this);
    for(const auto& t : tables_) b += t.memory_bytes();
    return b;
  }

private:
  using Buffer = boost::container::small_vector<Vertex, 16>;

  // Inserts the sorted d-simplex v, then, only when it is new, its facets:
  // a face of a present simplex is present, so recursion stops early.
  Simplex_handle::Index insert_sorted(const Vertex* v, int d)
  {
    auto inserted = tables_[d].insert(v);
    if(inserted.second && d > 0) {
      Buffer f(static_cast<std::size_t>(d));
      for(int k = 0; k <= d; ++k) {
        std::copy(v, v + k, f.begin());
        std::copy(v + k + 1, v + d + 1, f.begin() + k);
        insert_sorted(f.data(), d - 1);
      }
    }
    return inserted.first;
  }

  std::vector<internal::Simplex_table> tables_;
};

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_ABSTRACT_SIMPLICIAL_COMPLEX_H
