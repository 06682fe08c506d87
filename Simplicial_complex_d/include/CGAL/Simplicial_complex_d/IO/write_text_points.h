// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_WRITE_TEXT_POINTS_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_WRITE_TEXT_POINTS_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/IO/internal/write_file.h>

#include <ostream>
#include <string>

namespace CGAL {
namespace Simplicial_complex_d {
namespace IO {

/*!
\ingroup PkgSimplicialComplexDIO
Writes `points` one a row, coordinates separated by spaces with 17 significant
digits (they read back exactly with `read_text_points()`); with `separator`
`','` the file is CSV.
*/
inline void write_text_points(std::ostream& out, const Point_cloud_d& points, char separator = ' ')
{
  out.precision(17);
  for(std::size_t i = 0; i < points.size(); ++i) {
    for(std::size_t j = 0; j < points.dimension(); ++j) {
      if(j) out << separator;
      out << points.coordinate(i, j);
    }
    out << '\n';
  }
}

/// \ingroup PkgSimplicialComplexDIO
/// Writes the file at `path` (atomically) as `write_text_points(std::ostream&, const Point_cloud_d&, char)`.
/// \throws std::runtime_error when it cannot be written.
inline void write_text_points(const std::string& path, const Point_cloud_d& points, char separator = ' ')
{
  internal::write_file(path, [&](std::ostream& out) { write_text_points(out, points, separator); });
}

} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_WRITE_TEXT_POINTS_H
