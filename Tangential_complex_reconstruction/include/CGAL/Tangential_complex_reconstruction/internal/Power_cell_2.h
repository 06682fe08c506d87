// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The power cell of p (at the origin of a plane, weight w_0) among weighted
// points of that plane, by clipping a polygon with one half-plane a
// neighbor: 2 x.y_r <= |y_r|^2 - w_r + w_0. Its vertices are the power
// centers of the triangles of p's star in the regular triangulation, its
// edges the neighbors of p. This is the filter in front of CGAL's
// Regular_triangulation for k = 2: it answers only when every decision was
// far from a tie (no four points near a common power circle, no nearly
// parallel edges, a bounded cell), and otherwise says so, and the caller
// asks the triangulation, which perturbs ties symbolically.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_POWER_CELL_2_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_POWER_CELL_2_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

class Power_cell_2
{
  struct Line  // a x + b y <= c; row of the point it comes from (none: the frame)
  {
    double a, b, c;
    std::uint32_t row;
  };
  struct Corner  // where edge `in` (before it) meets edge `out` (after it)
  {
    double x, y;
  };

public:
  static constexpr std::uint32_t frame = std::uint32_t(-1);

  // Clips the cell of row 0 by rows 1..m-1 (`xy`: 2 coordinates a row,
  // `w`: weights). False when a decision was too close to call in doubles,
  // or the cell is unbounded or reaches the frame.
  bool compute(const double* xy, const double* w, std::size_t m)
  {
    double extent = 0;
    for(std::size_t r = 1; r < m; ++r) extent = (std::max)(extent, std::abs(xy[2 * r]) + std::abs(xy[2 * r + 1]));
    if(!(extent > 0) || !std::isfinite(extent)) return false;
    const double B = 1e3 * extent;  // a frame; a cell that reaches it goes to the triangulation
    lines_ = {{1, 0, B, frame}, {0, 1, B, frame}, {-1, 0, B, frame}, {0, -1, B, frame}};
    corners_ = {{B, B}, {-B, B}, {-B, -B}, {B, -B}};  // corner i: lines_[i] then lines_[i + 1]
    all_.clear();
    for(std::size_t r = 1; r < m; ++r) {
      const double x = xy[2 * r], y = xy[2 * r + 1];
      all_.push_back({2 * x, 2 * y, x * x + y * y - w[r] + w[0], std::uint32_t(r)});
      if(!clip(all_.back())) return false;
    }
    for(const Line& l : lines_)
      if(l.row == frame) return false;
    // A corner made after a line was clipped may lie near it (four points
    // near a power circle): every corner must be clearly inside every line
    // but its own two.
    for(std::size_t i = 0; i < lines_.size(); ++i) {
      const std::uint32_t r1 = lines_[i].row, r2 = lines_[(i + 1) % lines_.size()].row;
      for(const Line& h : all_)
        if(h.row != r1 && h.row != r2 && !(side(h, corners_[i]) < 0)) return false;
    }
    return true;
  }

  // After a successful compute(): the cell's edges in counter-clockwise
  // order (edge i by row edge_row(i)), corner i between edges i and i + 1.
  std::size_t size() const { return lines_.size(); }
  std::uint32_t edge_row(std::size_t i) const { return lines_[i].row; }
  double corner_x(std::size_t i) const { return corners_[i].x; }
  double corner_y(std::size_t i) const { return corners_[i].y; }

private:
  // Relative margin under which a corner counts as on a line, and smallest
  // sine of the angle between two edges that meet: with it the corners are
  // exact to about 1e-12 of their size, far inside the margin.
  static constexpr double margin = 1e-9, min_sine = 1e-4;

  bool clip(const Line& h)
  {
    const std::size_t n = lines_.size();
    side_.resize(n);
    std::size_t out = 0;
    for(std::size_t i = 0; i < n; ++i) {
      const double s = side(h, corners_[i]);
      if(s == 0) return false;
      side_[i] = s > 0;
      out += side_[i];
    }
    if(out == 0) return true;   // h misses the cell
    if(out == n) return false;  // cannot happen: the origin is strictly inside every half-plane
    // The corners out of h are consecutive (the cell is convex): the edges
    // between them go, the two edges that cross h are cut, h comes in.
    std::size_t first = 0;  // first corner out, after one in
    while(!(side_[first] && !side_[(first + n - 1) % n])) ++first;
    const std::size_t last = (first + out - 1) % n;  // last corner out
    // Edge (first) ends at corner first; edge (last + 1) starts at corner last.
    const Line enter = lines_[first], leave = lines_[(last + 1) % n];
    Corner c1, c2;
    if(!meet(enter, h, c1) || !meet(h, leave, c2)) return false;
    std::vector<Line>& L = scratch_lines_;
    std::vector<Corner>& C = scratch_corners_;
    L.clear();
    C.clear();
    // Rebuild from edge (last + 1) around to edge (first), then h.
    for(std::size_t j = (last + 1) % n;; j = (j + 1) % n) {
      L.push_back(lines_[j]);
      if(j == first) break;
      C.push_back(corners_[j]);
    }
    C.push_back(c1);
    L.push_back(h);
    C.push_back(c2);
    lines_.swap(L);
    corners_.swap(C);
    return true;
  }

  // +1 when p is clearly out of h, -1 clearly in, 0 too close to call (or not finite).
  static int side(const Line& h, const Corner& p)
  {
    const double s = h.a * p.x + h.b * p.y - h.c;
    const double scale = std::abs(h.a * p.x) + std::abs(h.b * p.y) + std::abs(h.c);
    if(!(std::abs(s) > margin * scale)) return 0;
    return s > 0 ? 1 : -1;
  }

  // The point on both lines, refused when they are nearly parallel.
  static bool meet(const Line& u, const Line& v, Corner& p)
  {
    const double det = u.a * v.b - u.b * v.a;
    if(!(std::abs(det) > min_sine * std::hypot(u.a, u.b) * std::hypot(v.a, v.b))) return false;
    p.x = (u.c * v.b - u.b * v.c) / det;
    p.y = (u.a * v.c - u.c * v.a) / det;
    return true;
  }

  std::vector<Line> all_, lines_, scratch_lines_;
  std::vector<Corner> corners_, scratch_corners_;
  std::vector<char> side_;
};

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_POWER_CELL_2_H
