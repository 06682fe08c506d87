// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A filling of a surface's hole (k = 2) from a chart of the hole, for holes
// that the search of internal/Hole_filling.h cannot fill: large ones, and
// ones that are not flat (a cap, a band around a leg), where no projection
// is a chart. The rim of the hole (its open faces) must be cycles: the
// longest is laid on the unit circle by arc length, the others on small
// circles inside it; each inner vertex goes to the mean of its neighbors
// along the given edges weighted by inverse length (a harmonic map: Tutte's
// embedding when the graph is planar); the filling is the chart's Delaunay
// triangulation without the small disks, a planar domain whose boundary is
// the rim, its chords shortened by flips (internal/Surface_patch.h). Or the
// small cycles are closed apart, each by itself. Refused unless it closes
// the hole into a manifold without a long simplex. With several cycles, both
// directions of each inner one are tried (up to three cycles) and the
// filling with the shortest edges is kept.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_CHART_FILLING_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_CHART_FILLING_H

#include <CGAL/Tangential_complex_reconstruction/Statistics.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Hole_filling.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Local_delaunay_faces.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Long_simplex.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Surface_patch.h>

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

class Chart_filling
{
public:
  // `edges_from`: simplices whose edges join the hole's vertices in the
  // chart (the stars' removed ones: edges along the surface);
  // `squared_spacing`: for the long simplices (nullptr: not checked).
  Chart_filling(const Simplicial_complex_d::Point_cloud_d& points, const Hole& hole,
                const std::vector<Simplex_key>& edges_from, const std::vector<double>* squared_spacing)
    : points_(points), hole_(hole), squared_spacing_(squared_spacing), cycles_(rim_cycles(hole))
  {
    if(hole.k != 2 || cycles_.empty() || cycles_[0].size() < 3) return;
    std::set<std::uint32_t> in_kept;
    for(const Simplex_key& s : hole.kept) in_kept.insert(s.begin(), s.end());
    for(const auto& c : cycles_)
      for(std::uint32_t v : c) add_vertex(v);
    rim_size_ = ids_.size();
    for(std::uint32_t v : hole.vertices)
      if(!in_kept.count(v)) add_vertex(v);
    for(const Simplex_key& s : edges_from)
      for(std::size_t a = 0; a < s.size(); ++a)
        for(std::size_t b = a + 1; b < s.size(); ++b) {
          auto i = index_.find(s[a]), j = index_.find(s[b]);
          if(i != index_.end() && j != index_.end() && (i->second >= rim_size_ || j->second >= rim_size_))
            edges_.emplace((std::min)(i->second, j->second), (std::max)(i->second, j->second));
        }
    for(const Simplex_key& s : hole.kept)
      for(const Simplex_key& e : facets_of(s)) ++kept_on_[e];
  }

  // The triangles of the charts that fill() tried, but the long ones: where
  // no chart gave a filling, candidates for the search of a filling.
  std::vector<Simplex_key> short_triangles() const
  {
    const std::set<Simplex_key> kept(hole_.kept.begin(), hole_.kept.end());
    std::vector<Simplex_key> result;
    for(const Simplex_key& t : tried_)
      if(!kept.count(t)) result.push_back(t);
    return result;
  }

  // The rim's cycles, the longest first (empty: the rim is not cycles).
  const std::vector<std::vector<std::uint32_t>>& cycles() const { return cycles_; }

  // The filling, or empty. The hole's vertices that the chart cannot place
  // (no path to the rim) are left out, for the caller to put back. With
  // `small_cycles_apart`, the cycles but the longest, of at most
  // max_polygon vertices each, are filled each by itself (the triangles
  // of shortest total length), and the chart is a disk: where a small cycle
  // is a pore of the kept simplices, that the hole touches at a vertex.
  std::vector<Simplex_key> fill(bool small_cycles_apart = false) const
  {
    if(rim_size_ == 0) return {};
    if(small_cycles_apart &&
       std::any_of(cycles_.begin() + 1, cycles_.end(), [](const auto& c) { return c.size() > max_polygon; }))
      return {};
    const std::size_t inner = small_cycles_apart ? 0 : cycles_.size() - 1;
    const std::size_t tries = inner <= 3 ? (std::size_t(1) << inner) : 1;
    std::vector<Simplex_key> best;
    double shortest = std::numeric_limits<double>::infinity();
    for(std::size_t flips = 0; flips < tries; ++flips) {
      std::vector<Simplex_key> chosen = fill_with(flips, small_cycles_apart);
      if(chosen.empty()) continue;
      double length = 0;
      for(const Simplex_key& s : chosen) length += distance(s[0], s[1]) + distance(s[1], s[2]) + distance(s[0], s[2]);
      if(length < shortest) {
        shortest = length;
        best.swap(chosen);
      }
    }
    return best;
  }

private:
  void add_vertex(std::uint32_t v)
  {
    if(index_.emplace(v, ids_.size()).second) ids_.push_back(v);
  }

  double distance(std::uint32_t a, std::uint32_t b) const { return patch_distance(points_, a, b); }

  struct Disk
  {
    double x, y, r;
  };

  static constexpr std::size_t max_polygon = 6;

  // The filling with inner cycle j reversed when bit j of `flips` is set,
  // or with the cycles but the longest filled apart.
  std::vector<Simplex_key> fill_with(std::size_t flips, bool apart) const
  {
    const std::size_t n = ids_.size(), inner = apart ? 0 : cycles_.size() - 1;
    Eigen::MatrixXd chart(Eigen::Index(n), 2);
    std::vector<Disk> disks;  // of the inner cycles
    const double pi = 3.14159265358979323846;
    auto perimeter_of = [&](const std::vector<std::uint32_t>& c) {
      double p = 0;
      for(std::size_t i = 0; i < c.size(); ++i) p += distance(c[i], c[(i + 1) % c.size()]);
      return p;
    };
    const double outer_perimeter = perimeter_of(cycles_[0]);
    if(!(outer_perimeter > 0)) return {};
    std::vector<char> state(n, free_vertex);
    for(std::size_t j = 0; j < cycles_.size(); ++j) {
      for(std::uint32_t v : cycles_[j]) state[index_.at(v)] = j == 0 || !apart ? fixed_vertex : left_vertex;
      if(j > inner) continue;
      std::vector<std::uint32_t> c = cycles_[j];
      Disk disk{0, 0, 1};
      if(j > 0) {
        // Centers spread on a circle, radii by perimeter, kept apart.
        const double room = inner == 1 ? 0.45 : 0.4 * std::sin(pi / double(inner));
        const double angle = 2 * pi * double(j - 1) / double(inner);
        disk = Disk{inner == 1 ? 0. : 0.5 * std::cos(angle), inner == 1 ? 0. : 0.5 * std::sin(angle),
                    (std::max)(0.02, (std::min)(room, perimeter_of(c) / outer_perimeter))};
        // Start at the vertex nearest the outer cycle's first, so that the map does not twist.
        std::size_t start = 0;
        for(std::size_t i = 1; i < c.size(); ++i)
          if(distance(c[i], cycles_[0][0]) < distance(c[start], cycles_[0][0])) start = i;
        std::rotate(c.begin(), c.begin() + std::ptrdiff_t(start), c.end());
        if(flips & (std::size_t(1) << (j - 1))) std::reverse(c.begin() + 1, c.end());
        disks.push_back(disk);
      }
      const double perimeter = perimeter_of(c);
      if(!(perimeter > 0)) return {};
      double along = 0;
      for(std::size_t i = 0; i < c.size(); ++i) {
        const double a = 2 * pi * along / perimeter;
        chart(Eigen::Index(index_.at(c[i])), 0) = disk.x + disk.r * std::cos(a);
        chart(Eigen::Index(index_.at(c[i])), 1) = disk.y + disk.r * std::sin(a);
        along += distance(c[i], c[(i + 1) % c.size()]);
      }
    }
    std::vector<char> placed(n, 0);
    if(!place_inner_vertices(chart, state, placed)) return {};

    Eigen::MatrixXd rows(Eigen::Index(std::count(placed.begin(), placed.end(), 1)), 2);
    std::vector<std::uint32_t> row_ids;
    for(std::size_t i = 0; i < n; ++i)
      if(placed[i]) {
        rows.row(Eigen::Index(row_ids.size())) = chart.row(Eigen::Index(i));
        row_ids.push_back(ids_[i]);
      }
    std::vector<Simplex_key> chosen;
    for(const Simplex_key& t : delaunay_cells_of_rows(rows, row_ids)) {
      double x = 0, y = 0;
      for(std::uint32_t v : t) {
        x += chart(Eigen::Index(index_.at(v)), 0) / 3;
        y += chart(Eigen::Index(index_.at(v)), 1) / 3;
      }
      const bool in_disk = std::any_of(disks.begin(), disks.end(), [&](const Disk& d) {
        return (x - d.x) * (x - d.x) + (y - d.y) * (y - d.y) < d.r * d.r;
      });
      if(!in_disk) chosen.push_back(t);
    }
    if(apart)
      for(std::size_t j = 1; j < cycles_.size(); ++j) add_polygon_triangles(points_, cycles_[j], chosen);
    shorten_by_flips(points_, kept_on_, chosen);
    bool any_long = false;
    for(const Simplex_key& t : chosen) {
      const bool long_one = is_long(t);
      any_long |= long_one;
      if(!long_one) tried_.insert(t);
    }
    return !any_long && closes_hole(hole_, kept_on_, chosen) ? chosen : std::vector<Simplex_key>();
  }

  enum : char { free_vertex, fixed_vertex, left_vertex };

  bool is_long(const Simplex_key& s) const
  {
    return squared_spacing_ && is_long_simplex(points_, *squared_spacing_, s.data(), s.size(), Statistics::long_simplex_factor);
  }

  // The harmonic map of the free vertices with a path to the fixed ones
  // (`placed`, with the fixed ones), the left ones left out.
  bool place_inner_vertices(Eigen::MatrixXd& chart, const std::vector<char>& state, std::vector<char>& placed) const
  {
    const std::size_t n = ids_.size();
    for(std::size_t i = 0; i < n; ++i) placed[i] = state[i] == fixed_vertex;
    auto usable = [&](const std::pair<std::size_t, std::size_t>& e) {
      return state[e.first] != left_vertex && state[e.second] != left_vertex;
    };
    for(bool grew = true; grew;) {
      grew = false;
      for(const auto& e : edges_)
        if(usable(e) && placed[e.first] != placed[e.second]) {
          placed[e.first] = placed[e.second] = 1;
          grew = true;
        }
    }
    std::vector<Eigen::Index> unknown(n, -1);
    Eigen::Index u = 0;
    for(std::size_t i = 0; i < n; ++i)
      if(placed[i] && state[i] == free_vertex) unknown[i] = u++;
    if(u == 0) return true;
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(u, 2);
    std::vector<double> diagonal(std::size_t(u), 0.);
    for(const auto& e : edges_) {
      if(!usable(e)) continue;
      const double w = 1. / (std::max)(distance(ids_[e.first], ids_[e.second]), 1e-300);
      const Eigen::Index a = unknown[e.first], b = unknown[e.second];
      if(a >= 0) diagonal[std::size_t(a)] += w;
      if(b >= 0) diagonal[std::size_t(b)] += w;
      if(a >= 0 && b >= 0) {
        entries.emplace_back(a, b, -w);
        entries.emplace_back(b, a, -w);
      } else if(a >= 0) {
        rhs.row(a) += w * chart.row(Eigen::Index(e.second));
      } else if(b >= 0) {
        rhs.row(b) += w * chart.row(Eigen::Index(e.first));
      }
    }
    for(Eigen::Index a = 0; a < u; ++a) entries.emplace_back(a, a, diagonal[std::size_t(a)]);
    Eigen::SparseMatrix<double> laplacian(u, u);
    laplacian.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
    if(solver.info() != Eigen::Success) return false;
    const Eigen::MatrixXd solution = solver.solve(rhs);
    if(solver.info() != Eigen::Success || !solution.allFinite()) return false;
    for(std::size_t i = 0; i < n; ++i)
      if(unknown[i] >= 0) chart.row(Eigen::Index(i)) = solution.row(unknown[i]);
    return true;
  }

  const Simplicial_complex_d::Point_cloud_d& points_;
  const Hole& hole_;
  const std::vector<double>* squared_spacing_;
  std::vector<std::vector<std::uint32_t>> cycles_;
  std::vector<std::uint32_t> ids_;             // the chart's vertices: the rim's, then the inner ones
  std::map<std::uint32_t, std::size_t> index_;  // into ids_
  std::size_t rim_size_ = 0;
  std::set<std::pair<std::size_t, std::size_t>> edges_;  // of the harmonic map, by index
  std::map<Simplex_key, int> kept_on_;                   // kept triangles on each edge
  mutable std::set<Simplex_key> tried_;                  // see short_triangles()
};

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_CHART_FILLING_H
