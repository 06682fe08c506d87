// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_PLY_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_PLY_H

#include <CGAL/Simplicial_complex_d/IO/Point_file_content.h>
#include <CGAL/Simplicial_complex_d/IO/internal/Line_reader.h>
#include <CGAL/Simplicial_complex_d/IO/internal/Normal_check.h>
#include <CGAL/Simplicial_complex_d/IO/internal/open_file.h>

#include <CGAL/IO/PLY.h>
#include <CGAL/IO/read_ply_points.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <istream>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

// Byte size of a PLY scalar type, 0 when the type is unknown.
inline std::size_t ply_type_size(const std::string& type)
{
  static const std::map<std::string, std::size_t> sizes = {
    {"char", 1}, {"int8", 1}, {"uchar", 1}, {"uint8", 1}, {"short", 2}, {"int16", 2}, {"ushort", 2},
    {"uint16", 2}, {"int", 4}, {"int32", 4}, {"uint", 4}, {"uint32", 4}, {"float", 4}, {"float32", 4},
    {"double", 8}, {"float64", 8}};
  auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

struct Ply_element_header
{
  std::string name;
  std::uint64_t count = 0;
  std::vector<std::string> properties;
  std::vector<char> lists;             // whether each property is a list
  std::uint64_t min_binary_bytes = 0;  // of one item
  std::vector<std::string> count_types;  // of each list property ("" for a scalar)
  std::vector<std::string> types;        // of each scalar, or of each list entry
  std::vector<std::size_t> sizes;        // bytes of each scalar, or of each list entry

  // Index of the first property named `p` (the one CGAL's reader uses), or -1.
  std::ptrdiff_t find(const std::string& p) const
  {
    auto it = std::find(properties.begin(), properties.end(), p);
    return it == properties.end() ? -1 : it - properties.begin();
  }
  // Whether the first property named `p` is a scalar of one of `types`.
  bool scalar_of(const std::string& p, std::initializer_list<const char*> allowed) const
  {
    const std::ptrdiff_t i = find(p);
    if(i < 0 || lists[std::size_t(i)]) return false;
    for(const char* t : allowed)
      if(types[std::size_t(i)] == t) return true;
    return false;
  }
};

// The element names CGAL's PLY reader gives a meaning to.
inline bool is_ply_vertex_element(const std::string& name) { return name == "vertex" || name == "vertices"; }
inline bool is_ply_face_element(const std::string& name) { return name == "face" || name == "faces"; }

// CGAL's reader takes properties by the types it expects, and asserts (or,
// without assertions, dereferences a null pointer) when a property of that
// name has another type: refuse those headers first, as it would decide.
inline void check_ply_property_types(const Line_reader& r, const Ply_element_header& e)
{
  auto wrong = [&](const std::string& p, const std::string& wanted) {
    const std::ptrdiff_t i = e.find(p);
    const std::string found = e.lists[std::size_t(i)] ? "a list" : "of type '" + e.types[std::size_t(i)] + "'";
    r.fail_file("the '" + e.name + "' property '" + p + "' is " + found + ": CGAL's PLY reader needs " + wanted);
  };
  const std::initializer_list<const char*> uchar = {"uchar", "uint8"};
  if(is_ply_vertex_element(e.name))
    for(const char* p : {"x", "y", "z"}) {
      if(e.find(p) < 0) r.fail_file("the " + e.name + " element has no property '" + p + "'");
      if(!e.scalar_of(p, {"float", "float32", "double", "float64"})) wrong(p, "a float or a double");
    }
  if(is_ply_vertex_element(e.name) || is_ply_face_element(e.name)) {
    // Colors, read when red (or r), green (or g) and blue (or b) are all uchar.
    const bool colors = (e.scalar_of("red", uchar) || e.scalar_of("r", uchar)) &&
                         (e.scalar_of("green", uchar) || e.scalar_of("g", uchar)) &&
                         (e.scalar_of("blue", uchar) || e.scalar_of("b", uchar));
    static const char* const long_names[] = {"red", "green", "blue"};
    static const char* const short_names[] = {"r", "g", "b"};
    if(colors)
      for(const char* p : e.scalar_of("red", uchar) ? long_names : short_names)
        if(!e.scalar_of(p, uchar)) {
          if(e.find(p) < 0) r.fail_file("the '" + e.name + "' element has colors without a property '" + p + "'");
          wrong(p, "a uchar");
        }
  }
  if(is_ply_face_element(e.name)) {
    auto index_list = [&](const char* p) {
      const std::ptrdiff_t i = e.find(p);
      if(i < 0 || !e.lists[std::size_t(i)]) return false;
      const std::string& t = e.types[std::size_t(i)];
      return t == "int" || t == "int32" || t == "uint" || t == "uint32";
    };
    if(!index_list("vertex_indices") && !index_list("vertex_index"))
      r.fail_file("the '" + e.name + "' element has no list 'vertex_indices' of int or uint: CGAL's PLY reader needs one");
  }
  if(e.name == "halfedge")
    for(const char* p : {"source", "target"})
      if(e.find(p) >= 0 && !e.scalar_of(p, {"uint", "uint32"})) wrong(p, "a uint");
}

// The binary body, walked without reading it: each list length must fit in
// the bytes left, so that no length read from the data makes CGAL's reader
// allocate more than the file could hold, and each face needs a vertex.
inline void check_ply_binary_rows(std::istream& in, const std::string& name, const std::vector<Ply_element_header>& elements,
                                  bool big_endian, std::uint64_t file_size)
{
  std::uint64_t at = std::uint64_t(in.tellg());
  auto ends = [&](const Ply_element_header& e) {
    throw Read_error(name, 0, "the file ends in the middle of the '" + e.name + "' rows the header announces");
  };
  for(const Ply_element_header& e : elements) {
    if(std::find(e.lists.begin(), e.lists.end(), char(1)) == e.lists.end()) {
      if(e.count > 0 && e.min_binary_bytes > (file_size - at) / e.count) ends(e);
      at += e.count * e.min_binary_bytes;
      continue;
    }
    for(std::uint64_t row = 0; row < e.count; ++row)
      for(std::size_t p = 0; p < e.properties.size(); ++p) {
        if(!e.lists[p]) {
          if(e.sizes[p] > file_size - at) ends(e);
          at += e.sizes[p];
          continue;
        }
        const std::size_t c = ply_type_size(e.count_types[p]);
        if(c > file_size - at) ends(e);
        unsigned char b[8] = {0, 0, 0, 0, 0, 0, 0, 0};
        in.clear();
        in.seekg(std::streamoff(at));
        in.read(reinterpret_cast<char*>(b), std::streamsize(c));
        at += c;
        std::uint64_t n = 0;
        for(std::size_t k = 0; k < c; ++k) n |= std::uint64_t(b[big_endian ? c - 1 - k : k]) << (8 * k);
        const std::string& t = e.count_types[p];
        const bool is_signed = t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
        if(is_signed && (n >> (8 * c - 1)) != 0)
          throw Read_error(name, 0, "a '" + e.name + "' row has a negative length for its list '" + e.properties[p] + "'");
        if(is_ply_face_element(e.name) && n == 0) throw Read_error(name, 0, "a face needs at least one vertex");
        if(n > (file_size - at) / e.sizes[p])
          throw Read_error(name, 0, "a '" + e.name + "' row's list '" + e.properties[p] + "' announces " + std::to_string(n) +
                                        " entries, more than the " + std::to_string(file_size - at) + " bytes left can hold");
        at += n * e.sizes[p];
      }
  }
}

// The ASCII body, row by row: each row of an element has exactly the values
// its properties need, all numbers (CGAL's reader reads values across line
// ends, so that a short row would silently shift everything after it), and
// each face at least one vertex.
inline void check_ply_ascii_rows(Line_reader& r, const std::vector<Ply_element_header>& elements)
{
  for(const Ply_element_header& e : elements)
    for(std::uint64_t row = 0; row < e.count; ++row) {
      if(!r.next())
        r.fail_file("the file ends after " + std::to_string(row) + " of the " + std::to_string(e.count) + " '" + e.name +
                    "' rows the header announces");
      const auto& t = r.tokens();
      std::size_t at = 0;
      for(std::size_t p = 0; p < e.properties.size(); ++p) {
        if(at >= t.size()) r.fail("a '" + e.name + "' row has " + std::to_string(t.size()) + " values, too few for its properties");
        if(!e.lists[p]) {
          if(!Line_reader::is_number(t[at])) r.fail("expected a number, found " + quote_token(t[at]));
          ++at;
          continue;
        }
        const std::uint64_t n = r.count(at, "the length of list '" + e.properties[p] + "'", t.size());
        if(is_ply_face_element(e.name) && n == 0) r.fail("a face needs at least one vertex");
        for(std::uint64_t k = 1; k <= n; ++k)
          if(at + k >= t.size() || !Line_reader::is_number(t[at + k]))
            r.fail(at + k >= t.size() ? "a '" + e.name + "' row has " + std::to_string(t.size()) + " values, too few for its list"
                                      : "expected a number, found " + quote_token(t[at + k]));
        at += std::size_t(n) + 1;
      }
      if(at != t.size())
        r.fail("a '" + e.name + "' row has " + std::to_string(t.size()) + " values, its properties need " + std::to_string(at));
    }
}

// Checks the header thoroughly (CGAL's reader skips unknown types silently,
// which misaligns the data) and that the announced items can fit in the file.
inline std::vector<Ply_element_header> check_ply_header(std::istream& in, const std::string& name,
                                                        std::uint64_t file_size)
{
  Line_reader r(in, name, false, false);
  if(!r.next()) r.fail_file("the file is empty");
  if(r.tokens()[0] != "ply" || r.line_number() != 1 || r.tokens().size() != 1)
    r.fail("expected 'ply' alone on the first line");
  if(!r.next() || r.tokens()[0] != "format" || r.tokens().size() != 3)
    r.fail("expected 'format ascii 1.0' (or binary_little_endian, binary_big_endian)");
  std::string format(r.tokens()[1]);
  if(format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    r.fail("unknown PLY format " + quote_token(format));
  std::vector<Ply_element_header> elements;
  for(;;) {
    if(!r.next()) r.fail("the file ends before 'end_header'");
    const auto& t = r.tokens();
    if(t[0] == "end_header") break;
    if(t[0] == "comment" || t[0] == "obj_info") continue;
    if(t[0] == "element") {
      if(t.size() != 3) r.fail("expected 'element NAME COUNT'");
      elements.push_back({std::string(t[1]), r.count(2, "the element count", (std::numeric_limits<Vertex_id>::max)()), {}, {}, 0, {}, {}});
    } else if(t[0] == "property") {
      if(elements.empty()) r.fail("a property comes before any element");
      bool list = t.size() == 5 && t[1] == "list";
      if(!list && t.size() != 3) r.fail("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      for(std::size_t k = 1; k + 1 < t.size(); ++k)
        if(t[k] != "list" && ply_type_size(std::string(t[k])) == 0) r.fail("unknown PLY type " + quote_token(t[k]));
      elements.back().properties.push_back(std::string(t.back()));
      elements.back().lists.push_back(list);
      elements.back().count_types.push_back(list ? std::string(t[2]) : std::string());
      elements.back().types.push_back(std::string(t[list ? 3 : 1]));
      elements.back().sizes.push_back(ply_type_size(std::string(t[list ? 3 : 1])));
      elements.back().min_binary_bytes += ply_type_size(std::string(t[list ? 2 : 1]));
    } else {
      r.fail("unexpected header line starting with " + quote_token(t[0]));
    }
  }
  std::uint64_t vertices = 0;
  bool has_vertex_element = false;
  for(const Ply_element_header& e : elements) {
    check_ply_property_types(r, e);
    if(is_ply_vertex_element(e.name)) {
      has_vertex_element = true;
      vertices += e.count;
    }
  }
  if(!has_vertex_element) r.fail_file("the header declares no 'vertex' element");
  if(vertices == 0) r.fail_file("the header announces no vertices");
  // No allocation on the header's word alone: the items must fit in the bytes left.
  std::uint64_t header_bytes = std::uint64_t(in.tellg()), needed = 0;
  for(const auto& e : elements)
    needed += e.count * (format == "ascii" ? 2 * e.properties.size() : e.min_binary_bytes);
  if(header_bytes + needed > file_size + 1)
    r.fail_file("the header announces " + std::to_string(vertices) + " vertices, more than the " +
                std::to_string(file_size - header_bytes) + " bytes after the header can hold");
  if(format == "ascii") check_ply_ascii_rows(r, elements);
  else check_ply_binary_rows(in, name, elements, format == "binary_big_endian", file_size);
  return elements;
}


// Whether the vertices have normals CGAL's point reader takes (nx, ny, nz,
// floats or doubles); a warning when they have some of them, not usable.
inline bool ply_has_normals(const std::vector<Ply_element_header>& elements, std::vector<std::string>& warnings)
{
  for(const Ply_element_header& e : elements) {
    if(!is_ply_vertex_element(e.name)) continue;
    std::string missing;
    for(const char* p : {"nx", "ny", "nz"})
      if(!e.scalar_of(p, {"float", "float32", "double", "float64"})) missing += std::string(missing.empty() ? "" : ", ") + p;
    if(missing.empty()) return true;
    if(e.find("nx") >= 0 || e.find("ny") >= 0 || e.find("nz") >= 0)
      warnings.push_back("the vertex normals are not read: " + missing + " missing or not a float or a double");
    return false;
  }
  return false;
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgSimplicialComplexDIO

Reads a 3D PLY file, ASCII or binary, with CGAL's PLY reader: the `vertex`
element's `x`, `y`, `z` properties, its normals `nx`, `ny`, `nz` when it has
them (as <code>%CGAL::IO::read_PLY_with_properties()</code> with
<code>%CGAL::IO::make_ply_normal_reader()</code>), and, if present, the `face`
element's vertex indices. The header is checked first, so that unknown types, missing
properties and counts the file cannot hold are reported precisely.

\throws Read_error on malformed input, naming the file, line and problem.
*/
inline Point_file_content read_PLY(const std::string& path)
{
  std::ifstream in = internal::open_file(path);
  in.seekg(0, std::ios::end);
  std::uint64_t size = std::uint64_t(in.tellg());
  in.seekg(0);
  std::vector<internal::Ply_element_header> elements = internal::check_ply_header(in, path, size);
  in.clear();
  in.seekg(0);

  using Point_3 = CGAL::Simple_cartesian<double>::Point_3;
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    ok = CGAL::IO::read_PLY(in, points, polygons, CGAL::parameters::verbose(false));
  } catch(const std::exception& e) {
    throw Read_error(path, 0, std::string("the PLY data cannot be read: ") + e.what());
  }
  std::uint64_t expected = 0;
  for(const auto& e : elements)
    if(internal::is_ply_vertex_element(e.name)) expected += e.count;
  if(!ok || points.size() != expected)
    throw Read_error(path, 0, "the PLY data do not match the header: read " + std::to_string(points.size()) +
                                  " of the " + std::to_string(expected) + " vertices it announces" +
                                  (ok ? "" : ", then the data stopped making sense"));

  Point_file_content result;
  result.format = "PLY";
  if(internal::ply_has_normals(elements, result.warnings)) {
    using Vector_3 = CGAL::Simple_cartesian<double>::Vector_3;
    std::vector<Vector_3> normals;
    in.clear();
    in.seekg(0);
    if(!CGAL::IO::read_PLY_with_properties(in, std::back_inserter(normals),
                                           CGAL::IO::make_ply_normal_reader(CGAL::Identity_property_map<Vector_3>())) ||
       normals.size() != points.size())
      throw Read_error(path, 0, "the PLY vertex normals cannot be read");
    result.normals.set_dimension(3);
    for(std::size_t i = 0; i < normals.size(); ++i) {
      const double n[3] = {normals[i].x(), normals[i].y(), normals[i].z()};
      if(!std::isfinite(n[0]) || !std::isfinite(n[1]) || !std::isfinite(n[2]))
        throw Read_error(path, 0, "the normal of vertex " + std::to_string(i) + " has a coordinate that is not finite");
      result.normals.push_back(n);
    }
    internal::check_normals(result);
  }
  result.points.set_dimension(3);
  result.points.reserve(points.size());
  for(std::size_t i = 0; i < points.size(); ++i) {
    double p[3] = {points[i].x(), points[i].y(), points[i].z()};
    if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw Read_error(path, 0, "vertex " + std::to_string(i) + " has a coordinate that is not finite");
    result.points.push_back(p);
  }
  for(const auto& polygon : polygons) {
    if(polygon.empty()) throw Read_error(path, 0, "a face needs at least one vertex");
    std::vector<Vertex_id> face;
    for(std::size_t v : polygon) {
      if(v >= points.size())
        throw Read_error(path, 0, "a face uses vertex index " + std::to_string(v) + ", out of range: the file has " +
                                      std::to_string(points.size()) + " vertices");
      face.push_back(Vertex_id(v));
    }
    result.faces.push_back(std::move(face));
  }
  return result;
}

} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_READ_PLY_H
