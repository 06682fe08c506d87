// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The packages' named parameters are CGAL's Named_function_parameters with
// chaining members for their own tags (CGAL's list cannot be extended out of
// tree). Each package declares, in its namespace,
//   template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
//   struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
//   {
//     using CGAL::Named_function_parameters<T, Tag, Base>::Named_function_parameters;
//     CGAL_SCD_CHAINED_PARAMETER(tag_t, name)  // one per parameter
//   };
// and, in its namespace `parameters`, CGAL_SCD_NAMED_PARAMETER(tag_t, name)
// for each: these two macros write the members and the functions.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_NAMED_PARAMETER_MACROS_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_NAMED_PARAMETER_MACROS_H

#include <CGAL/Named_function_parameters.h>

#define CGAL_SCD_CHAINED_PARAMETER(TAG, NAME)                                    \
  template <typename K>                                                          \
  Named_parameters<K, TAG, Named_parameters> NAME(const K& k) const              \
  {                                                                              \
    return Named_parameters<K, TAG, Named_parameters>(k, *this);                 \
  }

#define CGAL_SCD_NAMED_PARAMETER(TAG, NAME)                                      \
  template <typename K>                                                          \
  Named_parameters<K, TAG> NAME(const K& k)                                      \
  {                                                                              \
    return Named_parameters<K, TAG>(k);                                          \
  }

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_NAMED_PARAMETER_MACROS_H
