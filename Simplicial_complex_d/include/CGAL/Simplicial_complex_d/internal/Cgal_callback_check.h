// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The packages' callbacks take a `Progress` (Progress.h) and have their own
// named-parameter tags; CGAL's `callback` takes a `bool(double)`. A pack
// that carries CGAL's is refused at compile time rather than ignored.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_CGAL_CALLBACK_CHECK_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_CGAL_CALLBACK_CHECK_H

#include <CGAL/Named_function_parameters.h>

#include <type_traits>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

template <class NamedParameters>
constexpr bool has_cgal_callback()
{
  return !std::is_same<typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::callback_t, NamedParameters,
                                                                        CGAL::internal_np::Param_not_found>::type,
                       CGAL::internal_np::Param_not_found>::value;
}

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_CGAL_CALLBACK_CHECK_H
