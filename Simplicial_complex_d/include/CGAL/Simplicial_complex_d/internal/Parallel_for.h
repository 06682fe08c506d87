// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One loop over [0, n) that runs sequentially or with TBB by concurrency tag.
// Each index must write only to its own slot, so that the result does not
// depend on the scheduling. With CGAL_SIMPLICIAL_COMPLEX_D_STD_THREADS the
// parallel loop runs on std::threads instead of TBB's scheduler (as many as
// TBB's max_allowed_parallelism): for ThreadSanitizer, which cannot see the
// synchronisation inside the uninstrumented libtbb and would report every
// hand-over of work as a race.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PARALLEL_FOR_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PARALLEL_FOR_H

#include <CGAL/tags.h>

#include <cstddef>
#include <type_traits>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#ifdef CGAL_SIMPLICIAL_COMPLEX_D_STD_THREADS
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>
#endif
#endif

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

// Calls f(i) for every i in [0, n); with Parallel_tag in parallel, in chunks of `grain`.
template <class ConcurrencyTag, class F>
void parallel_for(std::size_t n, F&& f, std::size_t grain = 64)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value) {
#ifdef CGAL_SIMPLICIAL_COMPLEX_D_STD_THREADS
    const std::size_t threads = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
    std::atomic<std::size_t> next{0};
    auto work = [&] {
      for(std::size_t begin; (begin = next.fetch_add(grain)) < n;)
        for(std::size_t i = begin; i < (std::min)(n, begin + grain); ++i) f(i);
    };
    std::vector<std::thread> pool;
    for(std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for(std::thread& t : pool) t.join();
    return;
#endif
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
    return;
  }
#else
  static_assert(!std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag needs TBB: link CGAL::TBB_support (CGAL_LINKED_WITH_TBB)");
#endif
  (void)grain;
  for(std::size_t i = 0; i < n; ++i) f(i);
}

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PARALLEL_FOR_H
