// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_VERSION_H
#define CGAL_WITNESS_COMPLEX_VERSION_H

/// \ingroup PkgWitnessComplexRef
/// Version of the package, as major * 10000 + minor * 100 + patch.
#define CGAL_WITNESS_COMPLEX_VERSION 100

#endif // CGAL_WITNESS_COMPLEX_VERSION_H
