// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_ERROR_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_ERROR_H

#include <cstddef>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Simplicial_complex_d {
namespace IO {

/*!
\ingroup PkgSimplicialComplexDIO

Thrown by every reader on malformed input. `what()` reads
`FILE:LINE: MESSAGE`, or `FILE: MESSAGE` when the problem concerns the whole file.
*/
class Read_error : public std::runtime_error
{
public:
  /// An error in `file` at `line` (0 for the whole file).
  Read_error(const std::string& file, std::size_t line, const std::string& message)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message),
      file_(file), line_(line), message_(message) {}

  /// The file's name as given to the reader.
  const std::string& file() const { return file_; }
  /// The line (1-based), or 0 for the whole file.
  std::size_t line() const { return line_; }
  /// The message without file and line.
  const std::string& message() const { return message_; }

private:
  std::string file_;
  std::size_t line_;
  std::string message_;
};

} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_ERROR_H
