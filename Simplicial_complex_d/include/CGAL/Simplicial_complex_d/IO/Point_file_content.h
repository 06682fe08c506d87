// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_POINT_FILE_CONTENT_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_POINT_FILE_CONTENT_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/Simplex_handle.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {
namespace IO {

/*!
\ingroup PkgSimplicialComplexDIO
What a reader found in a file: its points, their normals and its faces (if
the format has them), and warnings about tolerated irregularities (for example a header whose
dimension disagrees with the rows).
*/
struct Point_file_content
{
  /// Name of the format read: `OFF`, `nOFF`, `text`, `XYZ`, `PLY` or `complex`.
  std::string format;
  /// The points, in file order; vertex ids index them.
  Point_cloud_d points;
  /// The normals of the points, in the same order, when the file gives them
  /// (`.xyz` and `.pwn` rows of 6 numbers, PLY vertices with `nx`, `ny`, `nz`);
  /// empty otherwise. Not normalized; a zero one (said in a warning) is no normal.
  Point_cloud_d normals;
  /// The faces or simplices, each as the vertex ids of its corners in file order.
  std::vector<std::vector<Vertex_id>> faces;
  /// Irregularities the reader accepted, one sentence each.
  std::vector<std::string> warnings;
};

} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_POINT_FILE_CONTENT_H
