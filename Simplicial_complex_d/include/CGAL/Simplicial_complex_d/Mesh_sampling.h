// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_MESH_SAMPLING_H
#define CGAL_SIMPLICIAL_COMPLEX_D_MESH_SAMPLING_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/Simplex_handle.h>
#include <CGAL/Simplicial_complex_d/internal/Random_source.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDSamples

`n` points sampled uniformly by area on the triangles of a mesh: its
`vertices` (of any dimension) and `faces` (vertex ids; polygons are split into
fans, faces of fewer than three vertices are skipped), as a reader returns
them (`IO::Point_file_content`). Seeded: the same seed gives the same points.
This is how a mesh becomes a point sample whose truth (the mesh's topology)
is known.

\throws std::invalid_argument when a face uses a vertex id out of range or
the mesh has no triangle of positive area.
*/
inline Point_cloud_d sample_by_area(const Point_cloud_d& vertices, const std::vector<std::vector<Vertex_id>>& faces,
                                    std::size_t n, std::uint64_t seed)
{
  const std::size_t D = vertices.dimension();
  std::vector<Vertex_id> triangles;  // three ids each
  std::vector<double> cumulative;    // of the triangles' areas
  double total = 0;
  for(const auto& f : faces)
    for(std::size_t j = 1; j + 1 < f.size(); ++j) {
      const Vertex_id t[3] = {f[0], f[j], f[j + 1]};
      for(Vertex_id v : t)
        if(v >= vertices.size())
          throw std::invalid_argument("a face uses vertex " + std::to_string(v) + ", out of range: the mesh has " +
                                      std::to_string(vertices.size()) + " vertices");
      // Area from the Gram determinant of the two edges, in any dimension.
      double uu = 0, vv = 0, uv = 0;
      for(std::size_t c = 0; c < D; ++c) {
        const double u = vertices.coordinate(t[1], c) - vertices.coordinate(t[0], c);
        const double w = vertices.coordinate(t[2], c) - vertices.coordinate(t[0], c);
        uu += u * u, vv += w * w, uv += u * w;
      }
      const double area = 0.5 * std::sqrt((std::max)(0., uu * vv - uv * uv));
      if(!(area > 0)) continue;
      triangles.insert(triangles.end(), t, t + 3);
      total += area;
      cumulative.push_back(total);
    }
  if(cumulative.empty()) throw std::invalid_argument("the mesh has no triangle of positive area to sample");
  internal::Random_source random(seed);
  Point_cloud_d out(D);
  out.reserve(n);
  std::vector<double> p(D);
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t t = std::size_t(std::lower_bound(cumulative.begin(), cumulative.end(), random.uniform() * total) -
                                      cumulative.begin());
    const Vertex_id* c = &triangles[3 * (std::min)(t, cumulative.size() - 1)];
    // Uniform in the triangle: the square root folds the unit square onto it.
    const double s = std::sqrt(random.uniform()), r = random.uniform();
    for(std::size_t d = 0; d < D; ++d)
      p[d] = (1 - s) * vertices.coordinate(c[0], d) + s * (1 - r) * vertices.coordinate(c[1], d) +
             s * r * vertices.coordinate(c[2], d);
    out.push_back(p);
  }
  return out;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_MESH_SAMPLING_H
