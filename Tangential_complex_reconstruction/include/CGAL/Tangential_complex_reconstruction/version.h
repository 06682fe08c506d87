// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_VERSION_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_VERSION_H

/// \ingroup PkgTangentialComplexReconstructionRef
/// Version of the package, as major * 10000 + minor * 100 + patch.
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_VERSION 100

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_VERSION_H
