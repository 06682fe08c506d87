// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_RECONSTRUCTION_QUALITY_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_RECONSTRUCTION_QUALITY_H

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>
#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Projection_onto_simplex.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {

/*!
\ingroup PkgTangentialComplexReconstructionRef
Shape and closeness of a reconstruction (see `Simplicial_complex_d::Simplex_shape`).
*/
struct Reconstruction_quality
{
  /// Number of top-dimensional simplices measured.
  std::size_t simplices = 0;
  /// Smallest thickness of the simplices (1 for a regular simplex; a sliver is close to 0).
  double min_thickness = 0;
  /// Mean thickness of the simplices.
  double mean_thickness = 0;
  /// Largest radius-edge ratio.
  double max_radius_edge_ratio = 0;
  /// Mean radius-edge ratio.
  double mean_radius_edge_ratio = 0;
  /// Largest distance from an input point to the complex (0 when every
  /// input point is a vertex at its place).
  double max_distance_to_complex = 0;
};

namespace internal {

// Distance from x to the simplex of vertices `ids` (all faces tried: fine for small k).
inline double distance_to_simplex(const Simplicial_complex_d::Point_cloud_d& points, const std::uint32_t* ids,
                                  std::size_t width, const Eigen::Ref<const Eigen::VectorXd>& x)
{
  double best = std::numeric_limits<double>::infinity();
  for(unsigned mask = 1; mask < (1u << width); ++mask) {
    std::vector<std::uint32_t> face;
    for(std::size_t i = 0; i < width; ++i)
      if(mask & (1u << i)) face.push_back(ids[i]);
    const Projection_onto_simplex projection = project_onto_simplex(points, face.data(), face.size(), x);
    if(!projection.inside()) continue;  // outside this face: a smaller face is nearer
    best = (std::min)(best, projection.distance);
  }
  return best;
}

} // namespace internal

namespace internal {

// reconstruction_quality() of the simplices given flat, `width` ids each.
template <class ConcurrencyTag>
Reconstruction_quality flat_reconstruction_quality(const Simplicial_complex_d::Point_cloud_d& vertices,
                                                   const std::vector<std::uint32_t>& flat, std::size_t width,
                                                   const Simplicial_complex_d::Point_cloud_d& input)
{
  namespace SC = Simplicial_complex_d;
  Reconstruction_quality q;
  q.simplices = width == 0 ? 0 : flat.size() / width;
  if(q.simplices == 0) return q;
  // Shapes in parallel by blocks of simplices, the blocks' sums added in
  // block order: the same sums on any number of threads.
  struct Partial { double min_thickness = 1, thickness = 0, max_ratio = 0, ratio = 0; };
  constexpr std::size_t block = 4096;
  std::vector<Partial> partial((q.simplices + block - 1) / block);
  SC::internal::parallel_for<ConcurrencyTag>(partial.size(), [&](std::size_t b) {
    Partial& p = partial[b];
    for(std::size_t i = b * block; i < (std::min)(q.simplices, (b + 1) * block); ++i) {
      const std::uint32_t* ids = flat.data() + i * width;
      const SC::Simplex_shape shape = SC::simplex_shape(vertices, ids, ids + width);
      p.min_thickness = (std::min)(p.min_thickness, shape.thickness);
      p.thickness += shape.thickness;
      p.max_ratio = (std::max)(p.max_ratio, shape.radius_edge_ratio);
      p.ratio += shape.radius_edge_ratio;
    }
  }, 1);
  q.min_thickness = 1;
  for(const Partial& p : partial) {
    q.min_thickness = (std::min)(q.min_thickness, p.min_thickness);
    q.mean_thickness += p.thickness;
    q.max_radius_edge_ratio = (std::max)(q.max_radius_edge_ratio, p.max_ratio);
    q.mean_radius_edge_ratio += p.ratio;
  }
  q.mean_thickness /= double(q.simplices);
  q.mean_radius_edge_ratio /= double(q.simplices);
  // Input points at the place of the vertex of their index are at distance 0
  // from the complex: only the others are searched for (none in the common
  // case, the points the removal moved, or those sparsification left out).
  const std::size_t m = vertices.size(), D = vertices.dimension();
  std::vector<std::uint32_t> off;
  if(&input != &vertices)
    for(std::size_t i = 0; i < input.size(); ++i)
      if(i >= m || !std::equal(input.point(i), input.point(i) + D, vertices.point(i))) off.push_back(std::uint32_t(i));
  if(off.empty()) return q;
  // Those against the simplices around their nearest vertex (the simplices
  // of each vertex in `around`, by offsets), found among the neighbors of
  // the point in the cloud of the vertices and these points.
  std::vector<std::uint32_t> first(m + 1, 0), around(flat.size());
  for(std::uint32_t v : flat) ++first[v + 1];
  for(std::size_t v = 0; v < m; ++v) first[v + 1] += first[v];
  {
    std::vector<std::uint32_t> next(first.begin(), first.end() - 1);
    for(std::size_t i = 0; i < flat.size(); ++i) around[next[flat[i]]++] = std::uint32_t(i - i % width);
  }
  SC::Point_cloud_d both(D);
  both.reserve(m + off.size());
  for(std::size_t v = 0; v < m; ++v) both.push_back(vertices.point(v));
  for(std::uint32_t i : off) both.push_back(input.point(i));
  const SC::Neighbor_search_d search(both);
  std::vector<double> distance(off.size(), 0.);
  SC::internal::parallel_for<ConcurrencyTag>(off.size(), [&](std::size_t j) {
    Eigen::Map<const Eigen::VectorXd> x(input.point(off[j]), Eigen::Index(D));
    std::uint32_t nearest = std::uint32_t(-1);
    double d2 = 0;
    for(std::size_t wanted = 8; nearest == std::uint32_t(-1); wanted *= 2) {
      for(const SC::Neighbor& nb : search.nearest_neighbors(m + j, wanted))
        if(nb.index < m) { nearest = nb.index; d2 = nb.squared_distance; break; }
      if(wanted >= both.size()) break;
    }
    if(nearest == std::uint32_t(-1) || d2 == 0) return;
    double best = std::sqrt(d2);
    for(std::uint32_t a = first[nearest]; a < first[nearest + 1]; ++a)
      best = (std::min)(best, distance_to_simplex(vertices, flat.data() + around[a], width, x));
    distance[j] = best;
  });
  for(double d : distance) q.max_distance_to_complex = (std::max)(q.max_distance_to_complex, d);
  return q;
}

} // namespace internal

/*!
\ingroup PkgTangentialComplexReconstructionRef
The quality of the complex whose top-dimensional simplices are the
`simplices` (each a range of indices into `vertices`), against the
`input` points: the distance from an input point is measured to the
simplices around its nearest vertex. With `CGAL::Parallel_tag` (which needs
TBB) the shapes and the distances are computed in parallel, with the same
result.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class SimplexRange>
Reconstruction_quality reconstruction_quality(const Simplicial_complex_d::Point_cloud_d& vertices,
                                              const SimplexRange& simplices,
                                              const Simplicial_complex_d::Point_cloud_d& input)
{
  std::vector<std::uint32_t> flat;
  std::size_t width = 0;
  for(const auto& s : simplices) {
    const std::size_t before = flat.size();
    flat.insert(flat.end(), std::begin(s), std::end(s));
    width = flat.size() - before;
  }
  return internal::flat_reconstruction_quality<ConcurrencyTag>(vertices, flat, width, input);
}

} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_RECONSTRUCTION_QUALITY_H
