// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_PROGRESS_H
#define CGAL_SIMPLICIAL_COMPLEX_D_PROGRESS_H

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef
Where a long computation stands: the phase it is in and how far along.
*/
struct Progress
{
  /// Name of the phase, such as `"stars"`.
  const char* phase;
  /// Work items of the phase done so far.
  std::size_t done;
  /// Work items of the phase in all.
  std::size_t total;
  /// `done / total`, 1 for an empty phase.
  double fraction() const { return total == 0 ? 1. : double(done) / double(total); }
};

/*!
\ingroup PkgSimplicialComplexDRef
Called with the progress of a long computation at most about a hundred times
a phase (and at its start and end); returning `false` cancels the computation.
It may be called from a worker thread, but never from two threads at once.
*/
using Progress_callback = std::function<bool(const Progress&)>;

/*!
\ingroup PkgSimplicialComplexDRef
Thrown by a computation that its progress callback cancelled; the object that
ran it stays valid, as it was before the computation started.
*/
class Cancelled : public std::runtime_error
{
public:
  /// The computation was cancelled during `phase`.
  explicit Cancelled(const std::string& phase) : std::runtime_error("cancelled during the " + phase + " phase") {}
};

namespace internal {

// Reports a phase's progress through the callback from any number of threads.
class Progress_reporter
{
public:
  // Reports every `step` items (0: about a hundred times in all).
  Progress_reporter(const Progress_callback& callback, const char* phase, std::size_t total, std::size_t step = 0)
    : callback_(callback), phase_(phase), total_(total), step_(step > 0 ? step : total / 100 + 1)
  {
    report(0);
  }

  // Counts `n` more items done; returns false once the computation is cancelled.
  bool advance(std::size_t n = 1)
  {
    std::size_t before = done_.fetch_add(n, std::memory_order_relaxed);
    if(callback_ && (before + n) / step_ != before / step_) report(before + n);
    return !cancelled_.load(std::memory_order_relaxed);
  }

  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

  // Calls the callback again with the progress so far, so that a long step
  // that advances nothing can still be cancelled; false once cancelled.
  bool poll()
  {
    report(done_.load(std::memory_order_relaxed));
    return !cancelled();
  }

  // Reports the end of the phase; throws Cancelled if it was cancelled.
  void finish()
  {
    if(!cancelled()) report(total_);
    if(cancelled()) throw Cancelled(phase_);
  }

private:
  void report(std::size_t done)
  {
    if(!callback_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if(!callback_(Progress{phase_, (std::min)(done, total_), total_})) cancelled_ = true;
  }

  const Progress_callback& callback_;
  const char* phase_;
  std::size_t total_, step_;
  std::atomic<std::size_t> done_{0};
  std::atomic<bool> cancelled_{false};
  std::mutex mutex_;
};

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_PROGRESS_H
