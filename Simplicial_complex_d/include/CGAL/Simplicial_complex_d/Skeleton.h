// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_SKELETON_H
#define CGAL_SIMPLICIAL_COMPLEX_D_SKELETON_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <algorithm>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef
The `k`-skeleton of `complex`: its simplices of dimension at most `k`
(all of them when `k` is at least its dimension). The witness complexes of
a `k`-manifold hold `(k+1)`-simplices that fill `k`-cycles; their
`k`-skeleton is what the `k`-dimensional checks and formats take.
*/
inline Abstract_simplicial_complex skeleton(const Abstract_simplicial_complex& complex, int k)
{
  Abstract_simplicial_complex out;
  for(int d = 0; d <= (std::min)(k, complex.dimension()); ++d) {
    out.reserve(d, complex.number_of_simplices(d));
    for(Simplex_handle s : complex.simplices(d)) out.insert(complex.vertices(s));
  }
  return out;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_SKELETON_H
