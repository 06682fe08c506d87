// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_FUNCTION_DEFINITIONS_H
#define CGAL_SIMPLICIAL_COMPLEX_D_FUNCTION_DEFINITIONS_H

// The definitions of the package's heaviest functions (principal component
// analysis, the neighbor search, the noise and dimension estimates, the
// smoothing, the affine dimension), to compile once: include this header in
// exactly one translation unit of a program and define
// `CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED` for all of its units. The
// others then neither instantiate Eigen's solvers and CGAL's kd-tree nor
// compile these functions (see internal/Compiled_functions.h and the
// manual's build-time section). Without the macro the package is
// header-only and this header is not needed.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED
#error "define CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED for this unit too (for the whole target)"
#endif

#include <CGAL/Simplicial_complex_d/internal/Affine_dimension_impl.h>
#include <CGAL/Simplicial_complex_d/internal/Boundary_evidence_impl.h>
#include <CGAL/Simplicial_complex_d/internal/Intrinsic_dimension_impl.h>
#include <CGAL/Simplicial_complex_d/internal/Local_pca_smoothing_impl.h>
#include <CGAL/Simplicial_complex_d/internal/Neighbor_search_d_impl.h>
#include <CGAL/Simplicial_complex_d/internal/Noise_estimate_impl.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes_impl.h>
#include <CGAL/Simplicial_complex_d/internal/Principal_axes_projection_impl.h>

#endif // CGAL_SIMPLICIAL_COMPLEX_D_FUNCTION_DEFINITIONS_H
