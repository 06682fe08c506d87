// The worker threads of a command-line tool: `--threads N`, or all cores by
// default; while a Thread_limit lives, TBB uses at most that many. Without
// TBB there is one.
#ifndef MANIFOLD_TOOLS_THREAD_LIMIT_H
#define MANIFOLD_TOOLS_THREAD_LIMIT_H

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <cstddef>
#include <memory>
#include <thread>

namespace manifold_tools {

class Thread_limit
{
public:
  // `requested` 0: all cores.
  explicit Thread_limit(int requested)
  {
#ifdef CGAL_LINKED_WITH_TBB
    threads_ = requested > 0 ? requested : int((std::max)(1u, std::thread::hardware_concurrency()));
    limit_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, std::size_t(threads_));
#else
    (void)requested;
#endif
  }

  int threads() const { return threads_; }

private:
  int threads_ = 1;
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> limit_;
#endif
};

} // namespace manifold_tools

#endif // MANIFOLD_TOOLS_THREAD_LIMIT_H
