// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_RECONSTRUCTION_QUALITY_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_RECONSTRUCTION_QUALITY_H

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>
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

/*!
\ingroup PkgTangentialComplexReconstructionRef
The quality of the complex whose top-dimensional simplices are the
`simplices` (each a range of indices into `vertices`), against the
`input` points: the distance from an input point is measured to the
simplices around its nearest vertex.
*/
template <class SimplexRange>
Reconstruction_quality reconstruction_quality(const Simplicial_complex_d::Point_cloud_d& vertices,
                                              const SimplexRange& simplices,
                                              const Simplicial_complex_d::Point_cloud_d& input)
{
  Reconstruction_quality q;
  q.min_thickness = 1;
  std::vector<std::vector<std::uint32_t>> around(vertices.size());
  std::vector<std::uint32_t> flat;
  std::size_t width = 0;
  for(const auto& s : simplices) {
    std::vector<std::uint32_t> ids(std::begin(s), std::end(s));
    width = ids.size();
    const Simplicial_complex_d::Simplex_shape shape = Simplicial_complex_d::simplex_shape(vertices, ids.begin(), ids.end());
    ++q.simplices;
    q.min_thickness = (std::min)(q.min_thickness, shape.thickness);
    q.mean_thickness += shape.thickness;
    q.max_radius_edge_ratio = (std::max)(q.max_radius_edge_ratio, shape.radius_edge_ratio);
    q.mean_radius_edge_ratio += shape.radius_edge_ratio;
    for(std::uint32_t v : ids) around[v].push_back(std::uint32_t(flat.size()));
    flat.insert(flat.end(), ids.begin(), ids.end());
  }
  if(q.simplices == 0) { q.min_thickness = 0; return q; }
  q.mean_thickness /= double(q.simplices);
  q.mean_radius_edge_ratio /= double(q.simplices);
  // Input points that are the vertices are at distance 0 from the complex
  // (each is a vertex of it): no search needed, the common case.
  if(&input == &vertices || input.coordinates() == vertices.coordinates()) return q;
  // Input points against the simplices around their nearest vertex, found
  // among the neighbours of the point in the cloud of vertices and input points.
  const std::size_t m = vertices.size();
  const Eigen::Index D = Eigen::Index(vertices.dimension());
  Simplicial_complex_d::Point_cloud_d both(vertices.dimension());
  both.reserve(m + input.size());
  for(std::size_t v = 0; v < m; ++v) both.push_back(vertices.point(v));
  for(std::size_t i = 0; i < input.size(); ++i) both.push_back(input.point(i));
  Simplicial_complex_d::Neighbor_search_d search(both);
  for(std::size_t i = 0; i < input.size(); ++i) {
    Eigen::Map<const Eigen::VectorXd> x(input.point(i), D);
    std::uint32_t nearest = std::uint32_t(-1);
    double d2 = 0;
    for(std::size_t wanted = 8; nearest == std::uint32_t(-1); wanted *= 2) {
      for(const Simplicial_complex_d::Neighbor& nb : search.nearest_neighbors(m + i, wanted))
        if(nb.index < m) { nearest = nb.index; d2 = nb.squared_distance; break; }
      if(wanted >= both.size()) break;
    }
    if(nearest == std::uint32_t(-1) || d2 == 0) continue;
    double best = std::sqrt(d2);
    for(std::uint32_t s : around[nearest]) best = (std::min)(best, internal::distance_to_simplex(vertices, flat.data() + s, width, x));
    q.max_distance_to_complex = (std::max)(q.max_distance_to_complex, best);
  }
  return q;
}

} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_RECONSTRUCTION_QUALITY_H
