// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Helpers every test area shares: the bundled data and a complex's simplices
// as a set. One definition here keeps the areas' sources buildable as one
// translation unit each (CMake's unity build, see test/CMakeLists.txt).

#ifndef MANIFOLD_RECONSTRUCTION_TEST_TEST_DATA_H
#define MANIFOLD_RECONSTRUCTION_TEST_TEST_DATA_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <set>
#include <string>
#include <vector>

namespace mr_test {

// The points (i, j, 0) of a side x side grid, point i + side * j.
inline CGAL::Simplicial_complex_d::Point_cloud_d flat_grid(unsigned side)
{
  CGAL::Simplicial_complex_d::Point_cloud_d grid(3);
  for(unsigned j = 0; j < side; ++j)
    for(unsigned i = 0; i < side; ++i) {
      const double p[3] = {double(i), double(j), 0.};
      grid.push_back(p);
    }
  return grid;
}

// The path of a point cloud of the project's data/gudhi/ folder.
inline std::string gudhi_file(const std::string& name) { return std::string(MR_SOURCE_DIR) + "/data/gudhi/" + name; }

// The points of any point file.
inline CGAL::Simplicial_complex_d::Point_cloud_d read_points(const std::string& path)
{
  return CGAL::Simplicial_complex_d::IO::read_point_file(path).points;
}

// The points of a file of data/gudhi/.
inline CGAL::Simplicial_complex_d::Point_cloud_d read_gudhi(const std::string& name) { return read_points(gudhi_file(name)); }

// The simplices of a complex, as sorted vertex lists.
inline std::set<std::vector<CGAL::Simplicial_complex_d::Vertex_id>>
simplex_set(const CGAL::Simplicial_complex_d::Abstract_simplicial_complex& c)
{
  std::set<std::vector<CGAL::Simplicial_complex_d::Vertex_id>> out;
  for(int d = 0; d <= c.dimension(); ++d)
    for(CGAL::Simplicial_complex_d::Simplex_handle s : c.simplices(d)) {
      auto r = c.vertices(s);
      out.insert(std::vector<CGAL::Simplicial_complex_d::Vertex_id>(r.begin(), r.end()));
    }
  return out;
}

} // namespace mr_test

#endif // MANIFOLD_RECONSTRUCTION_TEST_TEST_DATA_H
