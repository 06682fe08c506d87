// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The package's heaviest functions, compiled once for this project's tools,
// tests and demo (built with CGAL_SIMPLICIAL_COMPLEX_D_FUNCTIONS_COMPILED).
#include <CGAL/Simplicial_complex_d/Function_definitions.h>
