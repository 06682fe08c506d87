// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_INTERNAL_WRITE_FILE_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_INTERNAL_WRITE_FILE_H

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Simplicial_complex_d {
namespace IO {
namespace internal {

// Writes through `write(std::ostream&)` into a temporary file next to
// `path`, then renames it: a failed or interrupted write leaves no partial file.
template <class Writer>
void write_file(const std::string& path, Writer write)
{
  const std::string temporary = path + ".part";
  {
    std::ofstream out(temporary, std::ios::binary);
    if(!out) throw std::runtime_error(path + ": cannot write the file: " + std::strerror(errno));
    try {
      write(out);
    } catch(...) {
      out.close();
      std::remove(temporary.c_str());
      throw;
    }
    out.flush();
    if(!out) {
      std::remove(temporary.c_str());
      throw std::runtime_error(path + ": writing the file failed");
    }
  }
  if(std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot write the file: " + std::strerror(errno));
  }
}

} // namespace internal
} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_INTERNAL_WRITE_FILE_H
