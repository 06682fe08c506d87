// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_INTERNAL_OPEN_FILE_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_INTERNAL_OPEN_FILE_H

#include <CGAL/Simplicial_complex_d/IO/Read_error.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <sys/stat.h>

namespace CGAL {
namespace Simplicial_complex_d {
namespace IO {
namespace internal {

// Opens `path` for reading in binary mode (text readers see the bytes as
// they are), or throws a Read_error saying why not.
inline std::ifstream open_file(const std::string& path)
{
  struct stat info;
  if(::stat(path.c_str(), &info) != 0)
    throw Read_error(path, 0, std::string("cannot open the file: ") + std::strerror(errno));
  if(S_ISDIR(info.st_mode)) throw Read_error(path, 0, "cannot open the file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if(!in) throw Read_error(path, 0, std::string("cannot open the file: ") + std::strerror(errno));
  return in;
}

} // namespace internal
} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_INTERNAL_OPEN_FILE_H
