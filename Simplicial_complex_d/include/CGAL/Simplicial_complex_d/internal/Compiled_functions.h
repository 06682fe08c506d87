// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_COMPILED_FUNCTIONS_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_COMPILED_FUNCTIONS_H

// The few functions whose bodies instantiate heavy templates (Eigen's
// eigensolvers and decompositions, CGAL's kd-tree) are declared in their
// headers and defined in an `*_impl.h` beside them. A compiler instantiates
// what an inline body uses even when the body is never called: about 3 s per
// solver per translation unit. By default (header-only) every header
// includes its definitions, inline. A program that defines
// CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED for all its units and includes
// <CGAL/Simplicial_complex_d/Function_definitions.h> in exactly one of them
// compiles them once (as CGAL's CGAL_HEADER_ONLY / CGAL_INLINE_FUNCTION do).
#ifdef CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED
#  define CGAL_SIMPLICIAL_COMPLEX_D_INLINE
#else
#  define CGAL_SIMPLICIAL_COMPLEX_D_INLINE inline
#endif

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_COMPILED_FUNCTIONS_H
