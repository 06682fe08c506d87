// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_TEXT_POINTS_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_TEXT_POINTS_H

#include <CGAL/Simplicial_complex_d/IO/Point_file_content.h>
#include <CGAL/Simplicial_complex_d/IO/internal/Line_reader.h>
#include <CGAL/Simplicial_complex_d/IO/internal/open_file.h>

#include <algorithm>
#include <istream>
#include <string>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {
namespace IO {

/*!
\ingroup PkgSimplicialComplexDIO

Reads points written one a row, coordinates separated by white space, commas
or semicolons (plain text, CSV, TSV). `#` starts a comment. A first row made
only of names (a CSV header such as `x,y,z`) is skipped with a warning. Every
row must have as many coordinates as the first.

\throws Read_error on malformed input, naming the file, line and problem.
*/
inline Point_file_content read_text_points(std::istream& in, const std::string& name)
{
  internal::Line_reader r(in, name, true);
  Point_file_content result;
  result.format = "text";
  if(!r.next()) r.fail_file(in.bad() ? "the file cannot be read" : "the file is empty or holds only comments");
  const auto& t = r.tokens();
  // A header is a row of names: no number, nothing unprintable (binary junk is not a header).
  auto is_name = [](std::string_view token) {
    return !internal::Line_reader::is_number(token) &&
           std::all_of(token.begin(), token.end(), [](unsigned char c) { return c > 32 && c < 127; });
  };
  if(std::all_of(t.begin(), t.end(), is_name)) {
    result.warnings.push_back("line " + std::to_string(r.line_number()) + " holds no number: skipped as a header");
    if(!r.next()) r.fail_file("the file holds a header row but no points");
  }
  std::size_t width = t.size(), first_row_line = r.line_number();
  result.points.set_dimension(width);
  std::vector<double> row;
  do {
    if(t.size() != width)
      r.fail("expected " + std::to_string(width) + " coordinates as on the first row (line " +
             std::to_string(first_row_line) + "), found " + std::to_string(t.size()));
    row.clear();
    for(std::size_t j = 0; j < width; ++j) row.push_back(r.coordinate(j));
    result.points.push_back(row);
  } while(r.next());
  return result;
}

/*!
\ingroup PkgSimplicialComplexDIO
Reads the point file at `path` as `read_text_points(std::istream&, const std::string&)`.
*/
inline Point_file_content read_text_points(const std::string& path)
{
  std::ifstream in = internal::open_file(path);
  return read_text_points(in, path);
}

} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_TEXT_POINTS_H
