// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_COMPILED_FUNCTIONS_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_COMPILED_FUNCTIONS_H

// The package's few non-template functions with Eigen decompositions in
// their bodies (tangent spaces, power centers, projections onto simplices)
// are declared in their headers and defined in an `*_impl.h` beside them,
// as in Simplicial_complex_d/internal/Compiled_functions.h: inline by
// default; with CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED
// they are compiled once, by Explicit_instantiations.h, with the templates.
#ifdef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED
#  define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INLINE
#else
#  define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INLINE inline
#endif

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_COMPILED_FUNCTIONS_H
