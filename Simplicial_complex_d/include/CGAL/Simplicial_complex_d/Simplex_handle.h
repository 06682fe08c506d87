// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_SIMPLEX_HANDLE_H
#define CGAL_SIMPLICIAL_COMPLEX_D_SIMPLEX_HANDLE_H

#include <cstddef>
#include <cstdint>
#include <iterator>

namespace CGAL {
namespace Simplicial_complex_d {

/// \ingroup PkgSimplicialComplexDRef
/// Integer id of a vertex of an abstract simplicial complex.
using Vertex_id = std::uint32_t;

/*!
\ingroup PkgSimplicialComplexDRef
Names a simplex of an `Abstract_simplicial_complex`: its dimension and its
index among the simplices of that dimension.
*/
struct Simplex_handle
{
  /// Index type.
  using Index = std::uint32_t;
  /// Dimension of the simplex.
  int dimension = -1;
  /// Index of the simplex among those of its dimension, in insertion order.
  Index index = 0;

  /// Equality.
  friend bool operator==(Simplex_handle a, Simplex_handle b)
  { return a.dimension == b.dimension && a.index == b.index; }
  /// Inequality.
  friend bool operator!=(Simplex_handle a, Simplex_handle b) { return !(a == b); }
  /// Order by dimension, then index.
  friend bool operator<(Simplex_handle a, Simplex_handle b)
  { return a.dimension < b.dimension || (a.dimension == b.dimension && a.index < b.index); }
};

/*!
\ingroup PkgSimplicialComplexDRef
A view of the sorted vertex ids of one simplex.
*/
class Vertex_range
{
public:
  /// Iterator type.
  using const_iterator = const Vertex_id*;
  /// Constructs the view of `[first, last)`.
  Vertex_range(const Vertex_id* first, const Vertex_id* last) : first_(first), last_(last) {}
  /// First vertex.
  const_iterator begin() const { return first_; }
  /// Past the last vertex.
  const_iterator end() const { return last_; }
  /// Number of vertices.
  std::size_t size() const { return std::size_t(last_ - first_); }
  /// The `i`-th vertex.
  Vertex_id operator[](std::size_t i) const { return first_[i]; }

private:
  const Vertex_id* first_;
  const Vertex_id* last_;
};

/*!
\ingroup PkgSimplicialComplexDRef
The handles of all simplices of one dimension, in index order.
*/
class Simplex_handle_range
{
public:
  /// Iterator over the handles.
  class iterator
  {
  public:
    /// \cond SKIP_IN_MANUAL
    using iterator_category = std::forward_iterator_tag;
    using value_type = Simplex_handle;
    using difference_type = std::ptrdiff_t;
    using pointer = const Simplex_handle*;
    using reference = Simplex_handle;
    iterator(int d, Simplex_handle::Index i) : h_{d, i} {}
    Simplex_handle operator*() const { return h_; }
    iterator& operator++() { ++h_.index; return *this; }
    iterator operator++(int) { iterator t = *this; ++h_.index; return t; }
    friend bool operator==(iterator a, iterator b) { return a.h_ == b.h_; }
    friend bool operator!=(iterator a, iterator b) { return !(a == b); }
    /// \endcond
  private:
    Simplex_handle h_;
  };

  /// The handles of the `n` simplices of dimension `d`.
  Simplex_handle_range(int d, Simplex_handle::Index n) : d_(d), n_(n) {}
  /// First handle.
  iterator begin() const { return iterator(d_, 0); }
  /// Past the last handle.
  iterator end() const { return iterator(d_, n_); }
  /// Number of handles.
  std::size_t size() const { return n_; }

private:
  int d_;
  Simplex_handle::Index n_;
};

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_SIMPLEX_HANDLE_H
