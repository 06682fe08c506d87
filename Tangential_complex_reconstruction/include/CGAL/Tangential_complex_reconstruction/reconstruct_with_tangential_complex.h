// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_RECONSTRUCT_WITH_TANGENTIAL_COMPLEX_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_RECONSTRUCT_WITH_TANGENTIAL_COMPLEX_H

#include <CGAL/Tangential_complex_reconstruction/Tangential_complex.h>

namespace CGAL {
namespace Tangential_complex_reconstruction {

/*!
\ingroup PkgTangentialComplexReconstructionRef

Builds the tangential complex of `points` for the intrinsic dimension `k`,
removes its inconsistencies, and returns it as a complex over the point
indices; one call for `Tangential_complex::compute_tangential_complex()` and
`Tangential_complex::remove_inconsistencies()`, with their named parameters.

\throws std::invalid_argument as `Tangential_complex`.
\tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (with TBB), first as in %CGAL's
point-set functions: `reconstruct_with_tangential_complex<CGAL::Parallel_tag>(points, k)`.
\tparam Traits a model of `TangentialComplexInputTraits` whose `Point_d` is the value type of `PointRange`.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class Traits = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>,
          class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Simplicial_complex_d::Abstract_simplicial_complex
reconstruct_with_tangential_complex(const PointRange& points, int k,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  Tangential_complex<Traits, ConcurrencyTag> tc(points, k, np);
  tc.compute_tangential_complex();
  tc.remove_inconsistencies(np);
  return tc.complex();
}

} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_RECONSTRUCT_WITH_TANGENTIAL_COMPLEX_H
