// Writes a complex in the format its file name's extension names.
#ifndef MANIFOLD_RECONSTRUCTION_EXAMPLES_WRITE_COMPLEX_FILE_H
#define MANIFOLD_RECONSTRUCTION_EXAMPLES_WRITE_COMPLEX_FILE_H

#include <CGAL/Simplicial_complex_d/IO/Complex_text_format.h>
#include <CGAL/Simplicial_complex_d/IO/write_surface.h>

#include <stdexcept>
#include <string>

namespace manifold_tools {

inline std::string extension_of(const std::string& path)
{
  std::size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return path.substr(dot);
}

// Throws std::invalid_argument for an unknown extension, or one that cannot
// hold complexes of `dimension` (when known, >= 0), before any work is done.
inline void check_output_extension(const std::string& path, int dimension = -1)
{
  std::string e = extension_of(path);
  if(e != ".off" && e != ".ply" && e != ".txt" && e != ".sc")
    throw std::invalid_argument("unknown output format '" + e + "' for " + path +
                                ": use .off or .ply (complexes of dimension 2 at most) or .txt (any dimension)");
  if((e == ".off" || e == ".ply") && dimension > 2)
    throw std::invalid_argument("--output " + path + ": OFF and PLY files hold complexes of dimension at most 2, not " +
                                std::to_string(dimension) + ": use .txt");
}

// .off and .ply: points (projected to R^3 if needed) and faces; .txt and .sc: the plain dD format.
inline void write_complex_file(const std::string& path, const CGAL::Simplicial_complex_d::Point_cloud_d& points,
                               const CGAL::Simplicial_complex_d::Abstract_simplicial_complex& complex)
{
  namespace IO = CGAL::Simplicial_complex_d::IO;
  check_output_extension(path);
  std::string e = extension_of(path);
  if(e == ".off") IO::write_OFF(path, points, complex);
  else if(e == ".ply") IO::write_PLY(path, points, complex);
  else IO::write_complex_text(path, points, complex);
}

} // namespace manifold_tools

#endif // MANIFOLD_RECONSTRUCTION_EXAMPLES_WRITE_COMPLEX_FILE_H
