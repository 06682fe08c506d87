// Seconds elapsed since a time point, for the timings the tools report and
// the benchmarks print.
#ifndef MANIFOLD_RECONSTRUCTION_EXAMPLES_SECONDS_SINCE_H
#define MANIFOLD_RECONSTRUCTION_EXAMPLES_SECONDS_SINCE_H

#include <chrono>

namespace manifold_tools {

inline double since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace manifold_tools

#endif // MANIFOLD_RECONSTRUCTION_EXAMPLES_SECONDS_SINCE_H
