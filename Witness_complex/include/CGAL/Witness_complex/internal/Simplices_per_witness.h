// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What each witness gives to the multi-scale complex (simplices of its
// nearest landmarks, each with the relaxation it needs), kept so that the
// counts of `Witness_counts` follow the witnesses' lists and the shrinking
// relaxation with as little work as possible:
// - a witness whose list changed is redone, but the simplices it gave and
//   still gives keep their counts: only the new ones are looked up (a
//   simplex is named by the set of its positions in the witness's list);
// - as the relaxation shrinks, each witness drops its entries above it,
//   found by a scan of the largest value each witness gives (a heap of
//   those values cost more: its pops miss the cache);
// - the witnesses to redo go by chunks: what a chunk gives is found apart
//   from the shared counts (in parallel with `Parallel_tag`), and the counts
//   take each chunk's changes in order, so that the result is the same for
//   any number of threads.

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_SIMPLICES_PER_WITNESS_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_SIMPLICES_PER_WITNESS_H

#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/internal/Witness_counts.h>
#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Witness_complex {
namespace internal {

class Simplices_per_witness
{
public:
  using Vertex = Simplicial_complex_d::Vertex_id;

  // `list_size` at most 32 (a simplex is a bit set of list positions).
  Simplices_per_witness(std::size_t witnesses, std::size_t list_size)
    : rows_(witnesses * row_width), row_size_(witnesses, 0), long_(witnesses), largest_(witnesses, 0.),
      listed_(witnesses * list_size, none), list_size_(list_size), dirty_(witnesses, 0)
  { CGAL_precondition(list_size <= 32); }

  // Notes that witness `w` must be redone.
  void mark(std::size_t w)
  {
    if(!dirty_[w]) { dirty_[w] = 1; to_redo_.push_back(std::uint32_t(w)); }
  }
  bool marked(std::size_t w) const { return dirty_[w] != 0; }

  // Drops, from every witness, what needs more than `value`: the witnesses
  // find it by chunks (in parallel with `Parallel_tag`), the counts take it
  // chunk after chunk.
  template <class ConcurrencyTag>
  void shrink(double value, Witness_counts& counts)
  {
    const std::size_t n = largest_.size(), chunks = (n + shrink_chunk_size - 1) / shrink_chunk_size;
    Simplicial_complex_d::internal::parallel_then_in_order<ConcurrencyTag>(chunks, changes_.size(),
      [&](std::size_t c, std::size_t slot) {
        auto& dropped = changes_[slot].dropped;
        dropped.clear();
        const std::uint32_t last = std::uint32_t((std::min)(n, (c + 1) * shrink_chunk_size));
        for(std::uint32_t w = std::uint32_t(c * shrink_chunk_size); w < last; ++w) {
          if(!(largest_[w] > value) || dirty_[w]) continue;  // a marked witness is redone anyway
          while(begin(w) != end(w) && end(w)[-1].value > value) {
            dropped.push_back({std::uint32_t(popcount(end(w)[-1].positions)), end(w)[-1].index});
            pop_back(w);
          }
          remember_largest(w);
        }
      },
      [&](std::size_t, std::size_t slot) {
        for(const auto& d : changes_[slot].dropped) counts.add(d.first, d.second, -1);
      });
  }

  // Redoes every marked witness: `enumerate(w, out)` calls `out(size,
  // increasing positions in the list, value)` for what `w` gives now, from
  // its list `list(w)`, and `vertex_of(landmark)` is the vertex of a landmark.
  // Each witness finds on its own what it gives now and what of it is new
  // (in parallel with `Parallel_tag`: this is most of the work); the shared
  // counts take the changes chunk after chunk in witness order, so that the
  // result does not depend on the threads, while the next chunks are redone.
  template <class ConcurrencyTag, class List, class VertexOf, class Enumerate>
  void redo_marked(const List& list, const VertexOf& vertex_of, const Enumerate& enumerate, Witness_counts& counts)
  {
    const std::size_t chunks = (to_redo_.size() + chunk_size - 1) / chunk_size;
    Simplicial_complex_d::internal::parallel_then_in_order<ConcurrencyTag>(chunks, changes_.size(),
      [&](std::size_t c, std::size_t slot) {
        Changes& changes = changes_[slot];
        changes.clear();
        const std::size_t last = (std::min)(to_redo_.size(), (c + 1) * chunk_size);
        for(std::size_t r = c * chunk_size; r < last; ++r) {
          const std::uint32_t w = to_redo_[r];
          redo(w, list(w), vertex_of, enumerate, changes);
          dirty_[w] = 0;
        }
      },
      [&](std::size_t, std::size_t slot) { apply(changes_[slot], counts); });
    to_redo_.clear();
  }

private:
  static constexpr std::uint32_t none = ~std::uint32_t(0);
  struct Given { Witness_counts::Index index; std::uint32_t positions; double value; };

  // What the redone witnesses of one chunk change in the shared counts: the
  // simplices they no longer give, (size, index); the entries of their rows
  // that name new simplices (index `npos` until these are looked up), and
  // these simplices' sorted vertices, one after the other.
  struct Fresh { std::uint32_t witness, entry; };
  struct Changes
  {
    std::vector<std::pair<std::uint32_t, Witness_counts::Index>> dropped;
    std::vector<Fresh> fresh;
    std::vector<Vertex> vertices;
    void clear() { dropped.clear(); fresh.clear(); vertices.clear(); }
  };

  template <class VertexOf, class Enumerate>
  void redo(std::uint32_t w, const std::vector<Landmark_distance>& list, const VertexOf& vertex_of,
            const Enumerate& enumerate, Changes& changes)
  {
    // Where the landmarks of the list last seen are now; the new ones.
    std::uint32_t* seen = listed_.data() + std::size_t(w) * list_size_;
    std::uint32_t moved[32], fresh = 0;
    for(std::size_t k = 0; k < list_size_; ++k) moved[k] = none;
    for(std::size_t j = 0; j < list.size(); ++j) {
      std::size_t k = 0;
      while(k < list_size_ && seen[k] != list[j].landmark) ++k;
      if(k < list_size_) moved[k] = std::uint32_t(j);
      else fresh |= std::uint32_t(1) << j;
    }
    // What the witness gave, renamed to positions in the new list.
    boost::container::small_vector<std::pair<std::uint32_t, Witness_counts::Index>, 64> kept;
    for(const Given* g = begin(w); g != end(w); ++g) {
      std::uint32_t now = 0;
      bool gone = false;
      for(std::uint32_t b = g->positions; b; b &= b - 1) {
        const std::uint32_t k = moved[count_trailing_zeros(b)];
        if(k == none) { gone = true; break; }
        now |= std::uint32_t(1) << k;
      }
      if(gone) changes.dropped.push_back({std::uint32_t(popcount(g->positions)), g->index});
      else kept.push_back({now, g->index});
    }
    // The kept simplex of some positions: for lists of up to 8 landmarks
    // (most), a direct table of the 256 sets; else a binary search.
    const bool direct = list_size_ <= 8;
    std::uint8_t kept_of[256];  // 1 + the rank of the kept simplex of a set, 0 for none
    if(direct) {
      std::fill(kept_of, kept_of + 256, std::uint8_t(0));
      for(std::size_t r = 0; r < kept.size(); ++r) kept_of[kept[r].first] = std::uint8_t(r + 1);
    }
    else std::sort(kept.begin(), kept.end());
    auto find_kept = [&](std::uint32_t positions) -> std::size_t {
      if(direct) return std::size_t(kept_of[positions]) - 1;
      const auto it = std::lower_bound(kept.begin(), kept.end(), std::make_pair(positions, Witness_counts::Index(0)));
      return it != kept.end() && it->first == positions ? std::size_t(it - kept.begin()) : npos_kept;
    };
    boost::container::small_vector<char, 64> reused(kept.size(), 0);
    boost::container::small_vector<Given, 64> given;
    bool gives_new = false;
    enumerate(w, [&](std::size_t size, const std::uint32_t* p, double value) {
      std::uint32_t positions = 0;
      for(std::size_t i = 0; i < size; ++i) positions |= std::uint32_t(1) << p[i];
      if(!(positions & fresh)) {
        const std::size_t r = find_kept(positions);
        if(r != npos_kept && !reused[r]) {
          reused[r] = 1;
          given.push_back({kept[r].second, positions, value});
          return;
        }
      }
      gives_new = true;
      given.push_back({Witness_counts::Table::npos, positions, value});
    });
    for(std::size_t r = 0; r < kept.size(); ++r)
      if(!reused[r]) changes.dropped.push_back({std::uint32_t(popcount(kept[r].first)), kept[r].second});
    for(std::size_t k = 0; k < list_size_; ++k) seen[k] = k < list.size() ? list[k].landmark : none;
    std::sort(given.begin(), given.end(), [](const Given& a, const Given& b) { return a.value < b.value; });
    Given* row = resize_row(w, given.size());
    for(std::size_t e = 0; e < given.size(); ++e) row[e] = given[e];  // a few entries: no memmove call
    remember_largest(w);
    if(!gives_new) return;
    // The new simplices' sorted vertices, in the order of the row.
    Vertex ids[32];
    for(std::size_t j = 0; j < list.size(); ++j) ids[j] = vertex_of(list[j].landmark);
    for(std::size_t e = 0; e < given.size(); ++e) {
      if(given[e].index != Witness_counts::Table::npos) continue;
      changes.fresh.push_back({w, std::uint32_t(e)});
      Vertex v[32];
      std::size_t size = 0;
      for(std::uint32_t b = given[e].positions; b; b &= b - 1) v[size++] = ids[count_trailing_zeros(b)];
      std::sort(v, v + size);
      for(std::size_t i = 0; i < size; ++i) changes.vertices.push_back(v[i]);
    }
  }

  void apply(const Changes& changes, Witness_counts& counts)
  {
    for(const auto& d : changes.dropped) counts.add(d.first, d.second, -1);
    const Vertex* v = changes.vertices.data();
    for(const Fresh& f : changes.fresh) {
      Given& g = begin(f.witness)[f.entry];
      const std::size_t size = popcount(g.positions);
      g.index = counts.index(v, size);
      counts.add(size, g.index, 1);
      v += size;
    }
  }

  void remember_largest(std::uint32_t w) { largest_[w] = begin(w) == end(w) ? 0. : end(w)[-1].value; }

  // What witness `w` gives, by increasing value: in its row of `rows_` when
  // it fits (most witnesses: one array, no allocation, neighbors in
  // memory), else in a vector of its own (`row_size_` is then `in_long`).
  Given* begin(std::uint32_t w)
  { return row_size_[w] == in_long ? long_[w].data() : rows_.data() + std::size_t(w) * row_width; }
  Given* end(std::uint32_t w)
  { return row_size_[w] == in_long ? long_[w].data() + long_[w].size() : begin(w) + row_size_[w]; }
  void pop_back(std::uint32_t w)
  {
    if(row_size_[w] == in_long) long_[w].pop_back();
    else --row_size_[w];
  }
  // The row of `w`, made of `size` entries (their values are the caller's to write).
  Given* resize_row(std::uint32_t w, std::size_t size)
  {
    if(size <= row_width) {
      row_size_[w] = std::uint8_t(size);
      std::vector<Given>().swap(long_[w]);
      return rows_.data() + std::size_t(w) * row_width;
    }
    long_[w].resize(size);
    row_size_[w] = in_long;
    return long_[w].data();
  }

  // Bit tricks: std::bitset's count calls a library function unless the
  // target has a popcount instruction.
  static std::size_t popcount(std::uint32_t b)
  {
    b = b - ((b >> 1) & 0x55555555u);
    b = (b & 0x33333333u) + ((b >> 2) & 0x33333333u);
    return std::size_t((((b + (b >> 4)) & 0x0F0F0F0Fu) * 0x01010101u) >> 24);
  }
  // Of `b != 0`.
  static std::size_t count_trailing_zeros(std::uint32_t b)
  {
#if defined(__GNUC__) || defined(__clang__)
    return std::size_t(__builtin_ctz(b));
#else
    std::size_t k = 0;
    while(!(b & 1)) { b >>= 1; ++k; }
    return k;
#endif
  }

  static constexpr std::size_t chunk_size = 256;  // witnesses redone by one task
  static constexpr std::size_t shrink_chunk_size = 4096;  // witnesses a task of the shrink scans
  static constexpr std::size_t row_width = 16;  // enough for 80% of the redos of the benchmark's flat torus
  static constexpr std::uint8_t in_long = 255;
  static constexpr std::size_t npos_kept = ~std::size_t(0);
  std::vector<Given> rows_;
  std::vector<std::uint8_t> row_size_;
  std::vector<std::vector<Given>> long_;
  std::vector<double> largest_;           // the largest value each witness gives
  std::vector<std::uint32_t> listed_;     // each witness's list when last redone (`list_size_` entries)
  std::size_t list_size_;
  std::vector<char> dirty_;
  std::vector<std::uint32_t> to_redo_;
  std::vector<Changes> changes_ = std::vector<Changes>(8);  // by slot of the chunks in progress
};

} // namespace internal
} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_SIMPLICES_PER_WITNESS_H
