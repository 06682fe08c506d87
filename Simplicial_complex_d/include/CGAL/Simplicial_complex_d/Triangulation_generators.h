// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_TRIANGULATION_GENERATORS_H
#define CGAL_SIMPLICIAL_COMPLEX_D_TRIANGULATION_GENERATORS_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/// \cond SKIP_IN_MANUAL
namespace internal {
// The square grid of n x m vertices with its last row glued to the first
// (reversed when `twisted`) and its last column to the first, two triangles a square.
inline Abstract_simplicial_complex glued_grid(Vertex_id n, Vertex_id m, bool twisted)
{
  CGAL_precondition_msg(n >= 3 && m >= 3, "a glued grid needs at least 3 x 3 vertices");
  auto id = [&](Vertex_id i, Vertex_id j) -> Vertex_id {
    j %= m;
    if(i == n) return twisted ? Vertex_id((m - j) % m) : j;
    return i * m + j;
  };
  Abstract_simplicial_complex c;
  c.reserve(2, 2 * std::size_t(n) * m);
  c.reserve(1, 3 * std::size_t(n) * m);
  c.reserve(0, std::size_t(n) * m);
  for(Vertex_id i = 0; i < n; ++i)
    for(Vertex_id j = 0; j < m; ++j) {
      c.insert({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      c.insert({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
    }
  return c;
}
} // namespace internal
/// \endcond

/// \ingroup PkgSimplicialComplexDRef
/// A triangulated torus: the `n` x `m` grid (n, m >= 3) with opposite sides glued; 2nm triangles.
inline Abstract_simplicial_complex triangulated_torus(Vertex_id n, Vertex_id m)
{ return internal::glued_grid(n, m, false); }

/// \ingroup PkgSimplicialComplexDRef
/// A triangulated Klein bottle: the `n` x `m` grid (n, m >= 3) with one pair of sides glued reversed.
inline Abstract_simplicial_complex triangulated_klein_bottle(Vertex_id n, Vertex_id m)
{ return internal::glued_grid(n, m, true); }

/// \ingroup PkgSimplicialComplexDRef
/// A triangulated 3-torus: the periodic `n` x `n` x `n` grid of cubes (n >= 3),
/// each cut into 6 tetrahedra around its main diagonal (Freudenthal's
/// triangulation); 6n^3 tetrahedra, 26n^3 simplices, Betti numbers 1 3 3 1.
inline Abstract_simplicial_complex triangulated_3_torus(Vertex_id n)
{
  CGAL_precondition_msg(n >= 3, "a periodic grid needs at least 3 vertices a side");
  auto id = [n](Vertex_id x, Vertex_id y, Vertex_id z) { return ((x % n) * n + (y % n)) * n + (z % n); };
  const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  Abstract_simplicial_complex c;
  c.reserve(3, 6 * std::size_t(n) * n * n);
  for(Vertex_id x = 0; x < n; ++x)
    for(Vertex_id y = 0; y < n; ++y)
      for(Vertex_id z = 0; z < n; ++z)
        for(const auto& order : orders) {
          Vertex_id p[3] = {x, y, z};
          std::vector<Vertex_id> tetrahedron{id(p[0], p[1], p[2])};
          for(int axis : order) {
            ++p[axis];
            tetrahedron.push_back(id(p[0], p[1], p[2]));
          }
          c.insert(tetrahedron);
        }
  return c;
}

/// \ingroup PkgSimplicialComplexDRef
/// The boundary of the `d`-simplex on vertices 0..d: a triangulated `(d-1)`-sphere. \pre `d >= 1`.
inline Abstract_simplicial_complex boundary_of_simplex(int d)
{
  CGAL_precondition(d >= 1);
  Abstract_simplicial_complex c;
  std::vector<Vertex_id> facet;
  for(int omitted = 0; omitted <= d; ++omitted) {
    facet.clear();
    for(int v = 0; v <= d; ++v)
      if(v != omitted) facet.push_back(Vertex_id(v));
    c.insert(facet);
  }
  return c;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_TRIANGULATION_GENERATORS_H
