// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_XYZ_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_XYZ_H

#include <CGAL/Simplicial_complex_d/IO/Point_file_content.h>
#include <CGAL/Simplicial_complex_d/IO/internal/Line_reader.h>
#include <CGAL/Simplicial_complex_d/IO/internal/Normal_check.h>
#include <CGAL/Simplicial_complex_d/IO/internal/open_file.h>

#include <cstdint>
#include <istream>
#include <limits>
#include <string>

namespace CGAL {
namespace Simplicial_complex_d {
namespace IO {

/*!
\ingroup PkgSimplicialComplexDIO

Reads points of R<sup>3</sup> in %CGAL's XYZ convention (that of
<code>%CGAL::IO::read_XYZ()</code>, the `.xyz` and `.pwn` files of %CGAL's
data): one point a row, `x y z` or `x y z nx ny nz` (a position and its
normal), every row as wide as the first; a first row holding one whole number
alone (a point count) is skipped; `#` starts a comment. The normals go to
`Point_file_content::normals`, unless all of them are zero (files without
normals are written so), which is said in a warning.

\throws Read_error on malformed input, naming the file, line and problem; in
particular when a row has neither 3 nor 6 numbers, which says that text files
of other extensions hold points of any dimension.
*/
inline Point_file_content read_XYZ(std::istream& in, const std::string& name)
{
  internal::Line_reader r(in, name);
  Point_file_content result;
  result.format = "XYZ";
  if(!r.next()) r.fail_file(in.bad() ? "the file cannot be read" : "the file is empty or holds only comments");
  const auto& t = r.tokens();
  if(t.size() == 1) {  // the optional point count
    r.count(0, "a point count", (std::numeric_limits<std::uint32_t>::max)());
    if(!r.next()) r.fail_file("the file holds a point count but no points");
  }
  const std::size_t width = t.size(), first_row_line = r.line_number();
  for(std::size_t j = 0; j < width; ++j) r.coordinate(j);  // numbers first: binary junk is no row width
  if(width != 3 && width != 6)
    r.fail("expected 3 numbers a row (x y z) or 6 (x y z nx ny nz), as in CGAL's .xyz and .pwn files, found " +
           std::to_string(width) + ": points of another dimension go in a .txt, .csv or .tsv file");
  result.points.set_dimension(3);
  if(width == 6) result.normals.set_dimension(3);
  double buffer[6];
  const double* row = buffer;  // a pointer: the range overload would take all 6
  do {
    if(t.size() != width)
      r.fail("expected " + std::to_string(width) + " numbers as on the first row (line " +
             std::to_string(first_row_line) + "), found " + std::to_string(t.size()));
    for(std::size_t j = 0; j < width; ++j) buffer[j] = r.coordinate(j);
    result.points.push_back(row);
    if(width == 6) result.normals.push_back(row + 3);
  } while(r.next());
  internal::check_normals(result);
  return result;
}

/*!
\ingroup PkgSimplicialComplexDIO
Reads the file at `path` as `read_XYZ(std::istream&, const std::string&)`.
*/
inline Point_file_content read_XYZ(const std::string& path)
{
  std::ifstream in = internal::open_file(path);
  return read_XYZ(in, path);
}

} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_XYZ_H
