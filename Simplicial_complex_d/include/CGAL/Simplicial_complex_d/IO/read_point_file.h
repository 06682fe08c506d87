// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_POINT_FILE_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_POINT_FILE_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/IO/Complex_text_format.h>
#include <CGAL/Simplicial_complex_d/IO/read_OFF.h>
#include <CGAL/Simplicial_complex_d/IO/read_PLY.h>
#include <CGAL/Simplicial_complex_d/IO/read_XYZ.h>
#include <CGAL/Simplicial_complex_d/IO/read_text_points.h>

#include <algorithm>
#include <cctype>
#include <string>

namespace CGAL {
namespace Simplicial_complex_d {
namespace IO {

/*!
\ingroup PkgSimplicialComplexDIO

Reads a point (or complex) file in any supported format. The extension decides
when it names a format (`.off`: OFF or nOFF, `.ply`: PLY, `.xyz` and `.pwn`:
%CGAL's XYZ points of R<sup>3</sup>, with or without normals, `.sc`: the plain
dD complex format), so that a file whose header is missing is reported rather
than read as something else; for any other extension the first word decides
(`OFF`, `nOFF`, `ply`, `SIMPLICIAL_COMPLEX_D`), and failing that the file is
read as text with one point a row.

\throws Read_error on malformed input, naming the file, line and problem.
*/
inline Point_file_content read_point_file(const std::string& path)
{
  std::string extension;
  std::size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if(dot != std::string::npos && (slash == std::string::npos || dot > slash)) extension = path.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if(extension == "off") return read_OFF(path);
  if(extension == "ply") return read_PLY(path);
  if(extension == "xyz" || extension == "pwn") return read_XYZ(path);
  if(extension == "sc") return read_complex_text(path);

  std::string word;
  {
    std::ifstream in = internal::open_file(path);
    in >> word;
  }
  if(word == "OFF" || word == "nOFF") return read_OFF(path);
  if(word == "ply") return read_PLY(path);
  if(word == "SIMPLICIAL_COMPLEX_D") return read_complex_text(path);
  return read_text_points(path);
}

/*!
\ingroup PkgSimplicialComplexDIO
The complex spanned by the faces that a reader returned, with their faces.
*/
inline Abstract_simplicial_complex complex_of_faces(const Point_file_content& content)
{
  Abstract_simplicial_complex complex;
  for(const auto& face : content.faces) complex.insert(face);
  return complex;
}

} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_POINT_FILE_H
