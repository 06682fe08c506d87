// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Loops over [0, n) that run sequentially or with TBB by concurrency tag:
// - parallel_for: each index must write only to its own slot, so that the
//   result does not depend on the scheduling;
// - parallel_then_in_order: a parallel part, then a part that runs one index
//   at a time in increasing order (a TBB pipeline), for work whose results
//   go into shared state in an order that must not depend on the threads;
// - Background_task: one task that runs beside the caller until waited for.
// With CGAL_SIMPLICIAL_COMPLEX_D_STD_THREADS the parallel parts run on
// std::threads instead of TBB's scheduler (as many as TBB's
// max_allowed_parallelism): for ThreadSanitizer, which cannot see the
// synchronization inside the uninstrumented libtbb and would report every
// hand-over of work as a race.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PARALLEL_FOR_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PARALLEL_FOR_H

#include <CGAL/assertions.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <utility>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_group.h>
#ifdef CGAL_SIMPLICIAL_COMPLEX_D_STD_THREADS
#include <atomic>
#include <future>
#include <thread>
#include <vector>
#endif
#endif

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

// Parallel_tag without TBB: an error at compile time, not a silent sequential run.
template <class ConcurrencyTag>
constexpr void require_tbb_for_parallel_tag()
{
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag needs TBB: link CGAL::TBB_support (CGAL_LINKED_WITH_TBB)");
#endif
}

// Calls f(i) for every i in [0, n); with Parallel_tag in parallel, in chunks of `grain`.
template <class ConcurrencyTag, class F>
void parallel_for(std::size_t n, F&& f, std::size_t grain = 64)
{
  require_tbb_for_parallel_tag<ConcurrencyTag>();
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
#endif
  (void)grain;
  for(std::size_t i = 0; i < n; ++i) f(i);
}

// Calls work(i, slot) for every i in [0, n), with Parallel_tag in parallel,
// and then(i, slot) after work(i, slot), one at a time, by increasing i.
// `slot` < `slots` is the same for both calls of one i, and no two indices
// in progress share it: buffers by slot carry what work finds to then.
template <class ConcurrencyTag, class Work, class Then>
void parallel_then_in_order(std::size_t n, std::size_t slots, Work&& work, Then&& then)
{
  require_tbb_for_parallel_tag<ConcurrencyTag>();
  CGAL_precondition(slots > 0);
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value) {
#ifdef CGAL_SIMPLICIAL_COMPLEX_D_STD_THREADS
    for(std::size_t begin = 0; begin < n; begin += slots) {
      const std::size_t size = (std::min)(slots, n - begin);
      parallel_for<CGAL::Parallel_tag>(size, [&](std::size_t k) { work(begin + k, k); }, 1);
      for(std::size_t k = 0; k < size; ++k) then(begin + k, k);
    }
    return;
#endif
    // At most `slots` indices are in the pipeline, and they leave it in
    // order: when i enters, i - slots has left, and i takes its slot.
    std::size_t next = 0;
    tbb::parallel_pipeline(slots,
        tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order, [&](tbb::flow_control& control) {
          if(next == n) control.stop();
          return next++;
        }) &
        tbb::make_filter<std::size_t, std::size_t>(tbb::filter_mode::parallel, [&](std::size_t i) {
          work(i, i % slots);
          return i;
        }) &
        tbb::make_filter<std::size_t, void>(tbb::filter_mode::serial_in_order, [&](std::size_t i) { then(i, i % slots); }));
    return;
  }
#endif
  (void)slots;
  for(std::size_t i = 0; i < n; ++i) {
    work(i, 0);
    then(i, 0);
  }
}

// With Parallel_tag, `run(f)` starts f beside the caller, and `wait()`
// returns once it is done, passing on what it threw; sequentially, `run(f)`
// calls f at once. One task at a time; the destructor waits for it.
template <class ConcurrencyTag>
class Background_task
{
public:
  Background_task() = default;
  Background_task(const Background_task&) = delete;
  Background_task& operator=(const Background_task&) = delete;
  ~Background_task()
  {
    try {
      wait();
    } catch(...) {
    }
  }

  template <class F>
  void run(F&& f)
  {
    require_tbb_for_parallel_tag<ConcurrencyTag>();
#ifdef CGAL_LINKED_WITH_TBB
    if constexpr(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value) {
      CGAL_precondition(!running_);
      running_ = true;
#ifdef CGAL_SIMPLICIAL_COMPLEX_D_STD_THREADS
      done_ = std::async(std::launch::async, std::forward<F>(f));
#else
      group_.run(std::forward<F>(f));
#endif
      return;
    }
#endif
    f();
  }

  void wait()
  {
#ifdef CGAL_LINKED_WITH_TBB
    if constexpr(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value) {
      if(!running_) return;
      running_ = false;
#ifdef CGAL_SIMPLICIAL_COMPLEX_D_STD_THREADS
      done_.get();
#else
      group_.wait();
#endif
    }
#endif
  }

private:
#ifdef CGAL_LINKED_WITH_TBB
  bool running_ = false;
#ifdef CGAL_SIMPLICIAL_COMPLEX_D_STD_THREADS
  std::future<void> done_;
#else
  tbb::task_group group_;
#endif
#endif
};

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_PARALLEL_FOR_H
