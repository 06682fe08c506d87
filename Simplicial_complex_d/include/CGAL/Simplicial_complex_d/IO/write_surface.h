// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_WRITE_SURFACE_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_WRITE_SURFACE_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes_projection.h>
#include <CGAL/Simplicial_complex_d/IO/internal/write_file.h>

#include <ostream>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Simplicial_complex_d {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The 3D coordinates to write and the comment that says where they come from.
inline Point_cloud_d surface_coordinates(const Point_cloud_d& points, const Abstract_simplicial_complex& complex,
                                         std::string& comment)
{
  if(complex.dimension() > 2)
    throw std::invalid_argument("OFF and PLY output hold complexes of dimension at most 2, this one has dimension " +
                                std::to_string(complex.dimension()) + ": use write_complex_text()");
  for(Simplex_handle v : complex.simplices(0))
    if(complex.vertices(v)[0] >= points.size())
      throw std::invalid_argument("the complex uses vertex id " + std::to_string(complex.vertices(v)[0]) +
                                  " but there are only " + std::to_string(points.size()) + " points");
  std::size_t D = points.dimension();
  comment = D == 3 ? "" : D < 3 ? "points of R^" + std::to_string(D) + " padded with zero coordinates"
                                 : "points of R^" + std::to_string(D) +
                                       " projected onto their first 3 principal axes";
  return Simplicial_complex_d::internal::principal_axes_projection(points, 3);
}

// The rows OFF and PLY share: one point a line, then `n v_1 ... v_n` a face.
inline void write_rows(std::ostream& out, const Point_cloud_d& p, const Abstract_simplicial_complex& complex,
                       const std::vector<Simplex_handle>& maximal)
{
  out.precision(17);
  for(std::size_t i = 0; i < p.size(); ++i)
    out << p.coordinate(i, 0) << ' ' << p.coordinate(i, 1) << ' ' << p.coordinate(i, 2) << '\n';
  for(Simplex_handle s : maximal) {
    out << s.dimension + 1;
    for(Vertex_id v : complex.vertices(s)) out << ' ' << v;
    out << '\n';
  }
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgSimplicialComplexDIO

Writes `points` and the maximal simplices of the complex `complex` (of
dimension at most 2) as an ASCII OFF file: triangles, and the maximal edges and
vertices as faces of 2 and 1 vertices. Points of R^D with D > 3 are written
through their projection onto their first 3 principal axes, with D < 3 padded
with zeros; a comment in the file says so.
\throws std::invalid_argument when the complex has dimension above 2 or uses
a vertex id that is not a point index.
*/
inline void write_OFF(std::ostream& out, const Point_cloud_d& points, const Abstract_simplicial_complex& complex)
{
  std::string comment;
  Point_cloud_d p = internal::surface_coordinates(points, complex, comment);
  std::vector<Simplex_handle> maximal = complex.maximal_simplices();
  out << "OFF\n";
  if(!comment.empty()) out << "# " << comment << '\n';
  out << p.size() << ' ' << maximal.size() << " 0\n";
  internal::write_rows(out, p, complex, maximal);
}

/*!
\ingroup PkgSimplicialComplexDIO
Writes an ASCII PLY file with the content `write_OFF()` writes (the comment as a PLY `comment`).
\throws std::invalid_argument as `write_OFF()`.
*/
inline void write_PLY(std::ostream& out, const Point_cloud_d& points, const Abstract_simplicial_complex& complex)
{
  std::string comment;
  Point_cloud_d p = internal::surface_coordinates(points, complex, comment);
  std::vector<Simplex_handle> maximal = complex.maximal_simplices();
  out << "ply\nformat ascii 1.0\n";
  if(!comment.empty()) out << "comment " << comment << '\n';
  out << "element vertex " << p.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << maximal.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  internal::write_rows(out, p, complex, maximal);
}

/// \ingroup PkgSimplicialComplexDIO
/// Writes the OFF file at `path` (atomically). \throws std::runtime_error when it cannot be written.
inline void write_OFF(const std::string& path, const Point_cloud_d& points, const Abstract_simplicial_complex& complex)
{
  internal::write_file(path, [&](std::ostream& out) { write_OFF(out, points, complex); });
}

/// \ingroup PkgSimplicialComplexDIO
/// Writes the PLY file at `path` (atomically). \throws std::runtime_error when it cannot be written.
inline void write_PLY(const std::string& path, const Point_cloud_d& points, const Abstract_simplicial_complex& complex)
{
  internal::write_file(path, [&](std::ostream& out) { write_PLY(out, points, complex); });
}

} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_WRITE_SURFACE_H
