// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Umbrella header of the Simplicial_complex_d package.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_H
#define CGAL_SIMPLICIAL_COMPLEX_D_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/Boundary_evidence.h>
#include <CGAL/Simplicial_complex_d/Coface_index.h>
#include <CGAL/Simplicial_complex_d/Connected_components.h>
#include <CGAL/Simplicial_complex_d/Coordinate_checks.h>
#include <CGAL/Simplicial_complex_d/Filtration.h>
#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Simplicial_complex_d/Intrinsic_dimension.h>
#include <CGAL/Simplicial_complex_d/Local_pca_smoothing.h>
#include <CGAL/Simplicial_complex_d/Manifold_checks.h>
#include <CGAL/Simplicial_complex_d/Manifold_report.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>
#include <CGAL/Simplicial_complex_d/Mesh_sampling.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples_with_boundary.h>
#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Noise_estimate.h>
#include <CGAL/Simplicial_complex_d/Orientability.h>
#include <CGAL/Simplicial_complex_d/Persistence.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/Progress.h>
#include <CGAL/Simplicial_complex_d/Simplex_handle.h>
#include <CGAL/Simplicial_complex_d/Simplex_quality.h>
#include <CGAL/Simplicial_complex_d/Skeleton.h>
#include <CGAL/Simplicial_complex_d/Sparse_sample.h>
#include <CGAL/Simplicial_complex_d/Triangulation_generators.h>
#include <CGAL/Simplicial_complex_d/IO/Complex_text_format.h>
#include <CGAL/Simplicial_complex_d/IO/Point_file_content.h>
#include <CGAL/Simplicial_complex_d/IO/Read_error.h>
#include <CGAL/Simplicial_complex_d/IO/read_OFF.h>
#include <CGAL/Simplicial_complex_d/IO/read_PLY.h>
#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>
#include <CGAL/Simplicial_complex_d/IO/read_XYZ.h>
#include <CGAL/Simplicial_complex_d/IO/read_text_points.h>
#include <CGAL/Simplicial_complex_d/IO/write_surface.h>
#include <CGAL/Simplicial_complex_d/IO/write_text_points.h>

#endif // CGAL_SIMPLICIAL_COMPLEX_D_H
