// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Witness_complex package, all of it.

#ifndef CGAL_WITNESS_COMPLEX_H
#define CGAL_WITNESS_COMPLEX_H

#include <CGAL/Witness_complex/Betti_plateau.h>
#include <CGAL/Witness_complex/Landmarks.h>
#include <CGAL/Witness_complex/Lazy_witness_complex.h>
#include <CGAL/Witness_complex/Metric_spaces.h>
#include <CGAL/Witness_complex/Multiscale_result.h>
#include <CGAL/Witness_complex/Named_parameters.h>
#include <CGAL/Witness_complex/Multiscale_reconstruction.h>
#include <CGAL/Witness_complex/Multiscale_witness_reconstruction.h>
#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/Relaxed_witness_complex.h>
#include <CGAL/Witness_complex/Tangent_plane_witnesses.h>
#include <CGAL/Witness_complex/Weak_witness_complex.h>
#include <CGAL/Witness_complex/Weighted_witness_complex.h>
#include <CGAL/Witness_complex/Weighted_witness_filtration.h>
#include <CGAL/Witness_complex/Witness_filtration.h>
#include <CGAL/Witness_complex/Witness_relaxation.h>
#include <CGAL/Witness_complex/Witness_surface.h>
#include <CGAL/Witness_complex/version.h>

#endif // CGAL_WITNESS_COMPLEX_H
