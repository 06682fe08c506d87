// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_CONSISTENT_PART_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_CONSISTENT_PART_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {

/*!
\ingroup PkgTangentialComplexReconstructionRef
A region cut out of the tangential complex by `Tangential_complex::consistent_part()`:
simplices joined where they share a vertex.
*/
struct Cut_region
{
  /// `k`-simplices cut out.
  std::size_t simplices = 0;
  /// Their vertices.
  std::size_t vertices = 0;
  /// Where it is: the mean of its vertices, at their input positions.
  std::vector<double> center;
  /// The largest distance from `center` to one of its vertices.
  double radius = 0;
};

/*!
\ingroup PkgTangentialComplexReconstructionRef
The part of a tangential complex that the stars agree on, made a manifold
(possibly with boundary): what `Tangential_complex::consistent_part()` returns.
When inconsistencies are left, the complex is partial and says so.
*/
struct Consistent_part
{
  /// The kept `k`-simplices and their faces, over the point indices.
  Simplicial_complex_d::Abstract_simplicial_complex complex;
  /// Nothing was cut out where the stars disagree or at the pinches a cut leaves: `complex` is the whole
  /// tangential complex, less its long simplices (`long_simplices_cut`) when they were cut.
  bool complete = true;
  /// `k`-simplices cut out, in all regions.
  std::size_t cut_simplices = 0;
  /// `k`-simplices cut out because they are long (an edge over `Statistics::long_simplex_factor`
  /// local spacings, or, for `k = 2`, over 3 with every vertex on a hole's rim): they would span holes of the
  /// sample; with them (`k = 2`), a triangle the cut leaves hanging at a rim vertex by that vertex alone.
  /// Not counted in `cut_simplices`.
  std::size_t long_simplices_cut = 0;
  /// Points of the sample that are vertices of no kept simplex, though a star had them.
  std::size_t cut_vertices = 0;
  /// The regions cut out, the largest (most simplices) first.
  std::vector<Cut_region> regions;
};

} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_CONSISTENT_PART_H
