// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Storage of the simplices of one dimension: a flat array of sorted vertex
// ids (d+1 per simplex) indexed by an open-addressing hash table. Four bytes of
// table per slot and no per-simplex allocation keep 10^6 simplices cheap.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_SIMPLEX_TABLE_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_SIMPLEX_TABLE_H

#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

class Simplex_table
{
public:
  using Vertex = std::uint32_t;
  using Index = std::uint32_t;
  static constexpr Index npos = (std::numeric_limits<Index>::max)();

  explicit Simplex_table(std::size_t vertices_per_simplex = 1)
    : width_(vertices_per_simplex), slots_(16, npos) {}

  std::size_t width() const { return width_; }
  std::size_t size() const { return vertices_.size() / width_; }
  const Vertex* vertices(Index i) const { return vertices_.data() + std::size_t(i) * width_; }

  /// Index of the sorted simplex `v[0..width)`, or `npos`.
  Index find(const Vertex* v) const
  {
    std::size_t mask = slots_.size() - 1;
    for(std::size_t s = hash(v) & mask;; s = (s + 1) & mask) {
      Index i = slots_[s];
      if(i == npos || equal(vertices(i), v)) return i;
    }
  }

  /// Inserts the sorted simplex `v`; returns its index and whether it is new.
  std::pair<Index, bool> insert(const Vertex* v)
  {
    if(2 * (size() + 1) > slots_.size()) grow();
    std::size_t mask = slots_.size() - 1;
    std::size_t s = hash(v) & mask;
    for(;; s = (s + 1) & mask) {
      Index i = slots_[s];
      if(i == npos) break;
      if(equal(vertices(i), v)) return {i, false};
    }
    if(size() >= std::size_t(npos - 1))
      throw std::length_error("Simplicial_complex_d: too many simplices of one dimension");
    Index i = Index(size());
    vertices_.insert(vertices_.end(), v, v + width_);
    slots_[s] = i;
    return {i, true};
  }

  void reserve(std::size_t n)
  {
    vertices_.reserve(n * width_);
    std::size_t want = 16;
    while(want < 2 * n) want *= 2;
    if(want > slots_.size()) rehash(want);
  }

  std::size_t memory_bytes() const
  { return vertices_.capacity() * sizeof(Vertex) + slots_.capacity() * sizeof(Index); }

private:
  std::size_t hash(const Vertex* v) const
  {
    std::uint64_t h = 0x9E3779B97F4A7C15ull * (width_ + 1);
    for(std::size_t k = 0; k < width_; ++k) {
      h ^= v[k] + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
      h *= 0xBF58476D1CE4E5B9ull;
    }
    return std::size_t(h ^ (h >> 31));
  }

  bool equal(const Vertex* a, const Vertex* b) const
  {
    for(std::size_t k = 0; k < width_; ++k)
      if(a[k] != b[k]) return false;
    return true;
  }

  void grow() { rehash(2 * slots_.size()); }

  void rehash(std::size_t n)
  {
    slots_.assign(n, npos);
    std::size_t mask = n - 1;
    for(Index i = 0; i < Index(size()); ++i) {
      std::size_t s = hash(vertices(i)) & mask;
      while(slots_[s] != npos) s = (s + 1) & mask;
      slots_[s] = i;
    }
  }

  std::size_t width_;
  std::vector<Vertex> vertices_;
  std::vector<Index> slots_;
};

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_SIMPLEX_TABLE_H
