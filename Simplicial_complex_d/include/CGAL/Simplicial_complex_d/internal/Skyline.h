// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The skyline of a weight assignment (Boissonnat and Ghosh for the tangential
// complex, Boissonnat, Guibas and Oudot for the witness complex): over the range
// [0, W] of one point's squared weight, each candidate configuration is
// present on an interval of weights and has a quality (its thickness, small
// for a sliver); the skyline at w is the lowest quality of the configurations
// present at w (1 where none is). The chosen weight is the middle of the
// widest stretch where the skyline is highest.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_SKYLINE_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_SKYLINE_H

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

struct Weight_interval
{
  double low, high;  // the configuration is present for low < w < high
  double quality;    // in [0, 1]
};

struct Skyline_choice
{
  double weight = 0;  // the chosen squared weight
  double height = 1;  // the skyline there
};

// Intervals are clipped to [0, range]; an empty or single-point interval
// forbids nothing (a weight is never chosen at a breakpoint).
inline Skyline_choice highest_point_of_skyline(const std::vector<Weight_interval>& intervals, double range)
{
  std::vector<double> breaks{0., range};
  for(const Weight_interval& i : intervals) {
    if(i.low > 0 && i.low < range) breaks.push_back(i.low);
    if(i.high > 0 && i.high < range) breaks.push_back(i.high);
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  Skyline_choice best;
  best.height = -1;
  double best_width = -1;
  // The skyline is constant between consecutive breakpoints; adjacent stretches
  // of the same height join into one.
  double run_start = 0, run_height = -1;
  auto close_run = [&](double end) {
    double width = end - run_start;
    if(run_height > best.height || (run_height == best.height && width > best_width)) {
      best.height = run_height;
      best.weight = 0.5 * (run_start + end);
      best_width = width;
    }
  };
  for(std::size_t s = 0; s + 1 < breaks.size(); ++s) {
    const double a = breaks[s], b = breaks[s + 1], mid = 0.5 * (a + b);
    double height = 1;
    for(const Weight_interval& i : intervals)
      if(i.low < mid && mid < i.high) height = (std::min)(height, i.quality);
    if(height != run_height) {
      if(run_height >= 0) close_run(a);
      run_start = a;
      run_height = height;
    }
  }
  if(run_height >= 0) close_run(breaks.back());
  if(best.height < 0) best.height = 1;  // range 0: no choice
  return best;
}

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_SKYLINE_H
