// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_BOUNDARY_EVIDENCE_H
#define CGAL_SIMPLICIAL_COMPLEX_D_BOUNDARY_EVIDENCE_H

#include <CGAL/Simplicial_complex_d/internal/Compiled_functions.h>
#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef
What `boundary_point_chains()` finds: the points of a surface sample that
look like boundary points, and the chains they form.
*/
struct Boundary_point_chains
{
  /// The points whose neighbors leave an angular gap (see `boundary_point_chains()`).
  std::size_t boundary_points = 0;
  /// The sizes of the chains of at least `min_chain` such points, largest first.
  std::vector<std::size_t> chains;
};

/*!
\ingroup PkgSimplicialComplexDRef

The evidence a sample of a surface (`k = 2`) gives of its boundary, with no
reconstruction: a point is a boundary point when its `neighbors` nearest
neighbors, projected on their plane of largest variance (two principal
axes), leave an angular gap of more than `gap_degrees` about it; boundary
points that are among each other's 8 nearest neighbors form chains, and the
chains of at least `min_chain` points are kept. The rim of a hole a few
spacings across is such a chain; on a closed surface sampled uniformly a
few isolated points have such a gap, and chains of them are rare.

Measured on 2026-12-24 (the defaults; 10^4 points by area unless said):
0 or 1 chain on closed meshes and seeded closed surfaces (CGAL's elephant,
femur, helmet, pipe; chains of tori, two linked tori, a knotted tube), 9 to
10 on spheres with 4 to 20 holes of 4 to 12 spacings in radius, 7 on 3000
points of a sphere with 12 holes of 2.8 spacings, but 1 to 3 on samples
whose holes are 2.2 to 2.5 spacings in radius (their rims are too short to
be told from isolated gaps), 9 to 14 on meshes with boundary loops (CGAL's
lion, polygon_mesh, blobby_3cc), 5 to 6 where a thin part looks like an
edge (CGAL's cheese and elk).

Returns no chain when there are at most `neighbors` points.
*/
CGAL_SIMPLICIAL_COMPLEX_D_INLINE Boundary_point_chains boundary_point_chains(const Point_cloud_d& points,
                                                                            const Neighbor_search_d& search,
                                                                            std::size_t neighbors = 16,
                                                                            double gap_degrees = 120,
                                                                            std::size_t min_chain = 12);

} // namespace Simplicial_complex_d
} // namespace CGAL

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED
#include <CGAL/Simplicial_complex_d/internal/Boundary_evidence_impl.h>
#endif

#endif // CGAL_SIMPLICIAL_COMPLEX_D_BOUNDARY_EVIDENCE_H
