// A progress bar on stderr for the command-line tools, drawn only when
// stderr is a terminal: phase, percent, elapsed time.
#ifndef MANIFOLD_RECONSTRUCTION_EXAMPLES_PROGRESS_BAR_H
#define MANIFOLD_RECONSTRUCTION_EXAMPLES_PROGRESS_BAR_H

#include "interrupt.h"

#include <CGAL/Simplicial_complex_d/Progress.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace manifold_tools {

class Progress_bar
{
public:
  explicit Progress_bar(bool enabled) : enabled_(enabled && isatty(fileno(stderr))) {}
  ~Progress_bar() { done(); }

  // A callback that draws the bar and cancels once the tool is interrupted.
  CGAL::Simplicial_complex_d::Progress_callback callback()
  {
    return [this](const CGAL::Simplicial_complex_d::Progress& p) {
      draw(p);
      return !interrupted();
    };
  }

  void draw(const CGAL::Simplicial_complex_d::Progress& p)
  {
    if(!enabled_) return;
    const int width = 30, filled = int(p.fraction() * width + 0.5);
    double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "\r%-16s [%s%s] %3d%%  %6.1f s", p.phase, std::string(std::size_t(filled), '#').c_str(),
                 std::string(std::size_t(width - filled), '.').c_str(), int(p.fraction() * 100 + 0.5), elapsed);
    std::fflush(stderr);
    drawn_ = true;
  }

  // Ends the bar's line, so that later messages start on a fresh one.
  void done()
  {
    if(drawn_) std::fputc('\n', stderr);
    drawn_ = false;
  }

private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

} // namespace manifold_tools

#endif // MANIFOLD_RECONSTRUCTION_EXAMPLES_PROGRESS_BAR_H
