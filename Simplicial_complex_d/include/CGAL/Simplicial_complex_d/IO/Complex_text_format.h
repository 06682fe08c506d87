// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_COMPLEX_TEXT_FORMAT_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_COMPLEX_TEXT_FORMAT_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/IO/Point_file_content.h>
#include <CGAL/Simplicial_complex_d/IO/internal/Line_reader.h>
#include <CGAL/Simplicial_complex_d/IO/internal/open_file.h>
#include <CGAL/Simplicial_complex_d/IO/internal/write_file.h>

#include <cstdint>
#include <istream>
#include <limits>
#include <ostream>
#include <string>

namespace CGAL {
namespace Simplicial_complex_d {
namespace IO {

/*!
\ingroup PkgSimplicialComplexDIO

Writes `points` and the maximal simplices of `complex` in the plain dD text
format, which holds complexes of any dimension in any ambient dimension:

\code
SIMPLICIAL_COMPLEX_D 1
dimension D
points N
x_1 ... x_D        (N rows)
maximal_simplices M
v_0 ... v_d        (M rows, vertex ids indexing the points)
\endcode

Coordinates are written with 17 significant digits, so they read back exactly.
\pre every vertex id of `complex` is below `points.size()`.
*/
inline void write_complex_text(std::ostream& out, const Point_cloud_d& points,
                               const Abstract_simplicial_complex& complex)
{
  out << "SIMPLICIAL_COMPLEX_D 1\ndimension " << points.dimension() << "\npoints " << points.size() << '\n';
  out.precision(17);
  for(std::size_t i = 0; i < points.size(); ++i) {
    for(std::size_t j = 0; j < points.dimension(); ++j) out << (j ? " " : "") << points.coordinate(i, j);
    out << '\n';
  }
  std::vector<Simplex_handle> maximal = complex.maximal_simplices();
  out << "maximal_simplices " << maximal.size() << '\n';
  for(Simplex_handle s : maximal) {
    bool first = true;
    for(Vertex_id v : complex.vertices(s)) {
      CGAL_precondition(v < points.size());
      out << (first ? "" : " ") << v;
      first = false;
    }
    out << '\n';
  }
}

/*!
\ingroup PkgSimplicialComplexDIO
Writes the file at `path` as `write_complex_text(std::ostream&, const Point_cloud_d&, const Abstract_simplicial_complex&)`.
\throws std::runtime_error when the file cannot be written.
*/
inline void write_complex_text(const std::string& path, const Point_cloud_d& points,
                               const Abstract_simplicial_complex& complex)
{
  internal::write_file(path, [&](std::ostream& out) { write_complex_text(out, points, complex); });
}

/*!
\ingroup PkgSimplicialComplexDIO
Reads the plain dD text format written by `write_complex_text()`; the maximal
simplices come back as `faces`. \throws Read_error on malformed input.
*/
inline Point_file_content read_complex_text(std::istream& in, const std::string& name)
{
  internal::Line_reader r(in, name);
  const std::uint64_t max_count = (std::numeric_limits<Vertex_id>::max)();
  const auto& t = r.tokens();
  auto keyword_line = [&](const char* keyword, const std::string& what, std::uint64_t limit) {
    if(!r.next()) r.fail(std::string("the file ends before '") + keyword + "'");
    if(t.size() != 2 || t[0] != keyword) r.fail(std::string("expected '") + keyword + " " + what + "'");
    return r.count(1, what, limit);
  };
  if(!r.next()) r.fail_file("the file is empty");
  if(t.size() != 2 || t[0] != "SIMPLICIAL_COMPLEX_D" || t[1] != "1")
    r.fail("expected the header 'SIMPLICIAL_COMPLEX_D 1'");
  Point_file_content result;
  result.format = "complex";
  std::uint64_t dimension = keyword_line("dimension", "D", 1u << 20);
  if(dimension == 0) r.fail("the dimension must be positive, found 0");
  result.points.set_dimension(dimension);
  std::uint64_t n = keyword_line("points", "N", max_count);
  std::vector<double> row;
  for(std::uint64_t i = 0; i < n; ++i) {
    if(!r.next()) r.fail("the file announces " + std::to_string(n) + " points, it ends after " + std::to_string(i));
    if(t.size() != dimension)
      r.fail("expected " + std::to_string(dimension) + " coordinates, found " + std::to_string(t.size()));
    row.clear();
    for(std::size_t j = 0; j < dimension; ++j) row.push_back(r.coordinate(j));
    result.points.push_back(row);
  }
  std::uint64_t m = keyword_line("maximal_simplices", "M", max_count);
  for(std::uint64_t i = 0; i < m; ++i) {
    if(!r.next())
      r.fail("the file announces " + std::to_string(m) + " simplices, it ends after " + std::to_string(i));
    std::vector<Vertex_id> simplex;
    for(std::size_t k = 0; k < t.size(); ++k) {
      std::uint64_t v = r.count(k, "a vertex id", max_count);
      if(v >= n) r.fail("vertex id " + std::to_string(v) + " is out of range: the file has " + std::to_string(n) + " points");
      simplex.push_back(Vertex_id(v));
    }
    result.faces.push_back(std::move(simplex));
  }
  if(r.next()) r.fail("more rows than the " + std::to_string(m) + " simplices the file announces");
  return result;
}

/*!
\ingroup PkgSimplicialComplexDIO
Reads the file at `path` as `read_complex_text(std::istream&, const std::string&)`.
*/
inline Point_file_content read_complex_text(const std::string& path)
{
  std::ifstream in = internal::open_file(path);
  return read_complex_text(in, path);
}

} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_COMPLEX_TEXT_FORMAT_H
