// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The multi-scale complex while there are few landmarks, found from scratch
// at each step. With few landmarks most witnesses' lists change at every
// insertion, so updating the counts witness by witness (`Witness_counts`,
// `Simplices_per_witness`) redoes nearly every witness anyway, and keeps
// rows that are then longest. One pass that marks each set of landmarks a
// witness gives, in a byte array indexed by the set, costs less and keeps
// nothing per witness.

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_WITNESSED_LANDMARK_SETS_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_WITNESSED_LANDMARK_SETS_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>
#include <CGAL/assertions.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace CGAL {
namespace Witness_complex {
namespace internal {

class Witnessed_landmark_sets
{
public:
  using Vertex = Simplicial_complex_d::Vertex_id;
  // A set of landmarks is a bit set of their positions: 2^20 bytes at most.
  static constexpr std::size_t max_landmarks = 20;

  // The largest complex whose simplices are all given by some witness:
  // `enumerate(list(w), out)` calls `out(size, increasing positions in the
  // list, value)` for what witness `w` gives, and `vertex_of[p]` is the
  // vertex of the landmark of position `p` (of the `landmarks` first).
  template <class ConcurrencyTag, class List, class Enumerate>
  Simplicial_complex_d::Abstract_simplicial_complex
  complex(std::size_t witnesses, std::size_t landmarks, const List& list, const Enumerate& enumerate,
             const std::vector<Vertex>& vertex_of)
  {
    CGAL_precondition(landmarks >= 1 && landmarks <= max_landmarks && vertex_of.size() >= landmarks);
    const std::size_t sets = std::size_t(1) << landmarks;
    if(capacity_ < sets) {
      given_.reset(new std::atomic<unsigned char>[sets]);
      capacity_ = sets;
    }
    for(std::size_t s = 0; s < sets; ++s) given_[s].store(0, std::memory_order_relaxed);
    // Witnesses of one thread mark sets that others may mark too: only a
    // set not marked yet is written, so that the threads mostly read.
    Simplicial_complex_d::internal::parallel_for<ConcurrencyTag>(witnesses, [&](std::size_t w) {
      const auto& l = list(w);
      enumerate(l, [&](std::size_t size, const std::uint32_t* positions, double) {
        std::uint32_t set = 0;
        for(std::size_t i = 0; i < size; ++i) set |= std::uint32_t(1) << l[positions[i]].landmark;
        if(!given_[set].load(std::memory_order_relaxed)) given_[set].store(1, std::memory_order_relaxed);
      });
    }, 1024);
    // A facet's set is smaller as a number: by increasing sets, a set is in
    // when it is given and its facets are in.
    std::vector<char> in(sets, 0);
    Simplicial_complex_d::Abstract_simplicial_complex c;
    std::vector<Vertex> simplex;
    for(std::uint32_t set = 1; set < sets; ++set) {
      if(!given_[set].load(std::memory_order_relaxed)) continue;
      bool facets_in = true;
      for(std::uint32_t b = set; b && facets_in; b &= b - 1) {
        const std::uint32_t facet = set & ~(b & (~b + 1));
        facets_in = facet == 0 || in[facet];
      }
      if(!facets_in) continue;
      in[set] = 1;
      simplex.clear();
      for(std::size_t p = 0; p < landmarks; ++p)
        if(set & (std::uint32_t(1) << p)) simplex.push_back(vertex_of[p]);
      c.insert(simplex);
    }
    return c;
  }

private:
  std::unique_ptr<std::atomic<unsigned char>[]> given_;
  std::size_t capacity_ = 0;
};

} // namespace internal
} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_WITNESSED_LANDMARK_SETS_H
