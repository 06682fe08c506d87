// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Boundary evidence about single points of a surface sample (k = 2), asked
// of a few points only and remembered: whether a point looks like a
// boundary point (the core's test: its 16 nearest neighbors leave an
// angular gap over 120 degrees), the direction out of the sample there, and
// whether it lies on a long rim: the walk from it to such points among each
// one's 16 nearest neighbors reaches at least `long_rim_points` of them.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_RIM_EVIDENCE_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_RIM_EVIDENCE_H

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Angular_gap.h>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

class Rim_evidence
{
public:
  // A random sample of a closed surface has small voids whose points look
  // like boundary points, few together: joined to such points among their 16
  // nearest neighbors, they make groups of at most 15 on the 21 development
  // meshes' closed ones at 10^4 points, the rims of `blobby_3cc`'s gaps
  // groups of 70 to 160 (a prototype's count of the groups, which the walk
  // from one point reaches at most).
  static constexpr std::size_t long_rim_points = 24;

  explicit Rim_evidence(const Simplicial_complex_d::Point_cloud_d& points) : points_(points) {}

  bool looks_like_boundary(std::uint32_t v) { return info(v).boundary; }

  // Unit, in the ambient space; meaningful where looks_like_boundary().
  const Eigen::VectorXd& outward(std::uint32_t v) { return info(v).gap.outward; }

  bool on_long_rim(std::uint32_t v)
  {
    Point_info& first = info(v);
    if(!first.boundary) return false;
    if(first.long_rim >= 0) return first.long_rim == 1;
    // The chain through v, walked until it is long enough.
    std::vector<std::uint32_t> chain{v}, todo{v};
    std::unordered_set<std::uint32_t> seen{v};
    bool known_long = false;
    while(!todo.empty() && chain.size() < long_rim_points && !known_long) {
      const std::uint32_t u = todo.back();
      todo.pop_back();
      for(const std::uint32_t w : neighbors(u)) {
        if(!seen.insert(w).second || !info(w).boundary) continue;
        known_long = known_long || info(w).long_rim == 1;
        chain.push_back(w);
        todo.push_back(w);
      }
    }
    const bool is_long = known_long || chain.size() >= long_rim_points;
    // The points walked reach no more than v does: when v's walk ended short,
    // theirs would too; when it was long, theirs may not be.
    if(is_long) first.long_rim = 1;
    else for(const std::uint32_t u : chain) info(u).long_rim = 0;
    return is_long;
  }

private:
  static constexpr std::size_t neighbor_count = Simplicial_complex_d::internal::boundary_gap_neighbors;

  struct Point_info
  {
    bool boundary = false;
    signed char long_rim = -1;
    Simplicial_complex_d::internal::Angular_gap gap;
    std::vector<std::uint32_t> neighbors;
  };

  Point_info& info(std::uint32_t v)
  {
    auto found = info_.find(v);
    if(found != info_.end()) return found->second;
    Point_info& in = info_[v];
    if(points_.size() <= neighbor_count) return in;  // as looks_like_boundary_point(): too few points say nothing
    if(!search_) search_ = std::make_unique<Simplicial_complex_d::Neighbor_search_d>(points_);
    const std::vector<Simplicial_complex_d::Neighbor> nn = search_->nearest_neighbors(v, neighbor_count);
    for(const Simplicial_complex_d::Neighbor& q : nn) in.neighbors.push_back(std::uint32_t(q.index));
    in.gap = Simplicial_complex_d::internal::largest_angular_gap_about(points_, v, nn);
    in.boundary = in.gap.radians > Simplicial_complex_d::internal::boundary_gap_radians();
    return in;
  }

  const std::vector<std::uint32_t>& neighbors(std::uint32_t v) { return info(v).neighbors; }

  const Simplicial_complex_d::Point_cloud_d& points_;
  std::unique_ptr<Simplicial_complex_d::Neighbor_search_d> search_;
  std::unordered_map<std::uint32_t, Point_info> info_;
};

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_RIM_EVIDENCE_H
