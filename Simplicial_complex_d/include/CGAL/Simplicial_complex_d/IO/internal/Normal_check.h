// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the readers that find normals say about them: files without normals
// are often written with zero ones, which are no normals at all.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_INTERNAL_NORMAL_CHECK_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_INTERNAL_NORMAL_CHECK_H

#include <CGAL/Simplicial_complex_d/IO/Point_file_content.h>

#include <string>

namespace CGAL {
namespace Simplicial_complex_d {
namespace IO {
namespace internal {

// Drops the normals when all are zero, and warns about zero ones otherwise.
inline void check_normals(Point_file_content& content)
{
  const Point_cloud_d& normals = content.normals;
  std::size_t zero = 0, first = 0;
  for(std::size_t i = 0; i < normals.size(); ++i) {
    bool is_zero = true;
    for(std::size_t j = 0; j < normals.dimension(); ++j) is_zero = is_zero && normals.coordinate(i, j) == 0;
    if(is_zero && zero++ == 0) first = i;
  }
  if(zero == 0) return;
  if(zero == normals.size()) {
    content.normals = Point_cloud_d();
    content.warnings.push_back("every normal is zero: the points are read without normals");
    return;
  }
  content.warnings.push_back(std::to_string(zero) + " of the " + std::to_string(normals.size()) +
                             " normals are zero (the first at point " + std::to_string(first) +
                             "): they cannot give tangent spaces");
}

} // namespace internal
} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_INTERNAL_NORMAL_CHECK_H
