// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_RECONSTRUCT_WITH_TANGENTIAL_COMPLEX_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_RECONSTRUCT_WITH_TANGENTIAL_COMPLEX_H

#include <CGAL/Tangential_complex_reconstruction/Tangential_complex.h>

namespace CGAL {
namespace Tangential_complex_reconstruction {

/*!
\ingroup PkgTangentialComplexReconstructionRef

Builds the tangential complex of `points` for the intrinsic dimension `k` and
returns it as a complex over the point indices; one call for
`Tangential_complex`, with the same named parameters and also
`concurrency_tag` (`CGAL::Sequential_tag()` by default, or `CGAL::Parallel_tag()`).

\tparam Traits a model of `TangentialComplexTraits` whose `Point_d` is the value type of `PointRange`.
*/
template <class Traits = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Simplicial_complex_d::Abstract_simplicial_complex
reconstruct_with_tangential_complex(const PointRange& points, int k,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using Concurrency = typename CGAL::internal_np::Lookup_named_param_def<internal_np::concurrency_tag_t,
                                                                          NamedParameters, CGAL::Sequential_tag>::type;
  Tangential_complex<Traits, Concurrency> tc(points, k, np);
  tc.compute_tangential_complex();
  return tc.complex();
}

} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_RECONSTRUCT_WITH_TANGENTIAL_COMPLEX_H
