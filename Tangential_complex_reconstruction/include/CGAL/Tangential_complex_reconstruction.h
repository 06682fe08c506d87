// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Umbrella header of the Tangential_complex_reconstruction package.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_H

#include <CGAL/Tangential_complex_reconstruction/Automatic_smoothing.h>
#include <CGAL/Tangential_complex_reconstruction/Consistent_part.h>
#include <CGAL/Tangential_complex_reconstruction/Inconsistency_removal_strategy.h>
#include <CGAL/Tangential_complex_reconstruction/Named_parameters.h>
#include <CGAL/Tangential_complex_reconstruction/Reconstruction_quality.h>
#include <CGAL/Tangential_complex_reconstruction/Statistics.h>
#include <CGAL/Tangential_complex_reconstruction/Tangent_spaces_from_normals.h>
#include <CGAL/Tangential_complex_reconstruction/Tangential_complex.h>
#include <CGAL/Tangential_complex_reconstruction/reconstruct_with_tangential_complex.h>
#include <CGAL/Tangential_complex_reconstruction/version.h>

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_H
