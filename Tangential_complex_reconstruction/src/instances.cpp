// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The heaviest templates of the tangential complex, compiled once for the
// tools, tests and demo of this project, which include the headers with
// CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED defined (the
// recipe the manual gives users).

#include <CGAL/Tangential_complex_reconstruction/Explicit_instantiations.h>
