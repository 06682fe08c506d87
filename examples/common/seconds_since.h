// Seconds elapsed since a time point, for the timings the tools report and
// the benchmarks print; Phase_clock splits a run into consecutive phases.
#ifndef MANIFOLD_RECONSTRUCTION_EXAMPLES_SECONDS_SINCE_H
#define MANIFOLD_RECONSTRUCTION_EXAMPLES_SECONDS_SINCE_H

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace manifold_tools {

inline double since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Consecutive phases of a run: each lap() closes the phase that began at the
// previous lap (or at the start), so that the phases cover the whole run and
// their sum is the time up to the last lap.
class Phase_clock
{
public:
  explicit Phase_clock(std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now()) : last_(start) {}
  // Ends the current phase under `name` and returns its seconds.
  double lap(const std::string& name)
  {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    phases_.emplace_back(name, seconds);
    last_ = now;
    return seconds;
  }
  const std::vector<std::pair<std::string, double>>& phases() const { return phases_; }

private:
  std::chrono::steady_clock::time_point last_;
  std::vector<std::pair<std::string, double>> phases_;
};

} // namespace manifold_tools

#endif // MANIFOLD_RECONSTRUCTION_EXAMPLES_SECONDS_SINCE_H
