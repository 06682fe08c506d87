// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_OFF_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_OFF_H

#include <CGAL/Simplicial_complex_d/IO/Point_file_content.h>
#include <CGAL/Simplicial_complex_d/IO/internal/Line_reader.h>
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

Reads an OFF or nOFF file: `OFF` then the vertex, face and (optional) edge
counts, or `nOFF` then the dimension and the counts (on one line or two),
then one vertex a line, then the faces as `n i_1 ... i_n`. `#` starts a comment.

The row width is measured on the first vertex row and must then be the same
on every row. When it disagrees with the header (an `OFF` file with 4
coordinates a row, say) the rows win, with a warning. A file that announces
faces but ends right after its vertices (common for point clouds) is read with
a warning; a face section cut short is an error.

\throws Read_error on malformed input, naming the file, line and problem.
*/
inline Point_file_content read_OFF(std::istream& in, const std::string& name)
{
  internal::Line_reader r(in, name);
  const std::uint64_t max_count = (std::numeric_limits<Vertex_id>::max)();
  if(!r.next()) r.fail_file("the file is empty or holds only comments");
  const auto& t = r.tokens();
  Point_file_content result;
  result.format = std::string(t[0]);
  if(t[0] != "OFF" && t[0] != "nOFF")
    r.fail("expected the header 'OFF' or 'nOFF', found " + internal::quote_token(t[0]));
  bool n_off = t[0] == "nOFF";

  // Header numbers, read line by line after the keyword: nOFF needs the
  // dimension then the counts; the edge count is optional.
  std::size_t first = 1;
  auto header_line = [&](const char* what) {
    if(first >= t.size()) {
      if(!r.next()) r.fail(std::string("the file ends before the ") + what);
      first = 0;
    }
  };
  std::uint64_t dimension = 3;
  if(n_off) {
    header_line("dimension");
    dimension = r.count(first, "the dimension", 1u << 20);
    if(dimension == 0) r.fail("the dimension must be positive, found 0");
    ++first;
  }
  header_line("vertex and face counts");
  if(t.size() - first < 2 || t.size() - first > 3)
    r.fail("expected the vertex, face and edge counts, found " + std::to_string(t.size() - first) +
           (t.size() - first == 1 ? " number" : " numbers"));
  std::uint64_t nv = r.count(first, "the vertex count", max_count);
  std::uint64_t nf = r.count(first + 1, "the face count", max_count);
  if(t.size() - first == 3) r.count(first + 2, "the edge count", (std::numeric_limits<std::uint64_t>::max)());
  if(nv == 0) r.fail("the header announces no vertices");

  std::size_t width = 0, first_row_line = 0;
  std::vector<double> row;
  for(std::uint64_t i = 0; i < nv; ++i) {
    if(!r.next())
      r.fail("the header announces " + std::to_string(nv) + " vertices, the file ends after " + std::to_string(i));
    if(i == 0) {
      width = t.size();
      first_row_line = r.line_number();
      if(width != dimension)
        result.warnings.push_back("the header implies " + std::to_string(dimension) +
                                  " coordinates a vertex, but the rows have " + std::to_string(width) +
                                  ": reading " + std::to_string(width) + "-dimensional points");
      result.points.set_dimension(width);
    } else if(t.size() != width) {
      r.fail("expected " + std::to_string(width) + " coordinates as on the first vertex row (line " +
             std::to_string(first_row_line) + "), found " + std::to_string(t.size()));
    }
    row.clear();
    for(std::size_t j = 0; j < width; ++j) row.push_back(r.coordinate(j));
    result.points.push_back(row);
  }

  for(std::uint64_t f = 0; f < nf; ++f) {
    if(!r.next()) {
      if(f == 0) {
        result.warnings.push_back("the header announces " + std::to_string(nf) +
                                  " faces but the file has none: reading the points only");
        return result;
      }
      r.fail("the header announces " + std::to_string(nf) + " faces, the file ends after " + std::to_string(f));
    }
    std::uint64_t n = r.count(0, "the face's vertex count", max_count);
    if(n == 0) r.fail("a face needs at least one vertex");
    if(t.size() - 1 < n)
      r.fail("the face announces " + std::to_string(n) + " vertices, the row lists " + std::to_string(t.size() - 1));
    std::vector<Vertex_id> face;
    for(std::size_t k = 1; k <= n; ++k) {
      std::uint64_t v = r.count(k, "a vertex index", max_count);
      if(v >= nv)
        r.fail("vertex index " + std::to_string(v) + " is out of range: the file has " + std::to_string(nv) +
               " vertices");
      face.push_back(Vertex_id(v));
    }
    result.faces.push_back(std::move(face));
  }
  if(r.next())
    r.fail(nf == 0 ? "more rows than the " + std::to_string(nv) + " vertices the header announces"
                   : "more rows than the " + std::to_string(nf) + " faces the header announces");
  return result;
}

/*!
\ingroup PkgSimplicialComplexDIO
Reads the OFF or nOFF file at `path`. \throws Read_error as `read_OFF(std::istream&, const std::string&)`,
and when the file cannot be opened.
*/
inline Point_file_content read_OFF(const std::string& path)
{
  std::ifstream in = internal::open_file(path);
  return read_OFF(in, path);
}

} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_OFF_H
