// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_EXPLICIT_INSTANTIATIONS_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_EXPLICIT_INSTANTIATIONS_H

// The heaviest templates of the tangential complex, instantiated: include
// this header in exactly one translation unit of a program, and define
// `CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED` for all its
// units, this one included (for the whole target is simplest): the others
// then declare these instantiations `extern` and compile less than half as
// long (see the manual's build-time section). They are the star pass (four
// regular triangulations, `k` = 1, 2, 3 and dynamic), the removal of
// inconsistencies with its repair, and the repair's local Delaunay
// triangulation, sequential and, with TBB, parallel; and the definitions of
// the non-template functions with Eigen decompositions in their bodies
// (internal/Compiled_functions.h).

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED
#error "define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED for this unit too (for the whole target)"
#endif

#include <CGAL/Tangential_complex_reconstruction/internal/Inconsistency_removal.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Local_delaunay_faces.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_pass_impl.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Power_center_impl.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Projection_onto_simplex_impl.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Tangent_space_estimation_impl.h>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

template void star_pass<CGAL::Sequential_tag>(const Star_pass_input&, const std::vector<std::uint32_t>*,
                                              std::vector<double>&, std::vector<Star_pass_output>&,
                                              Simplicial_complex_d::internal::Progress_reporter&);
#ifdef CGAL_LINKED_WITH_TBB
template void star_pass<CGAL::Parallel_tag>(const Star_pass_input&, const std::vector<std::uint32_t>*,
                                            std::vector<double>&, std::vector<Star_pass_output>&,
                                            Simplicial_complex_d::internal::Progress_reporter&);
#endif
template Removal_outcome remove_inconsistencies_of<CGAL::Sequential_tag>(
  Star_set&, const Removal_settings&, Simplicial_complex_d::internal::Progress_reporter&);
#ifdef CGAL_LINKED_WITH_TBB
template Removal_outcome remove_inconsistencies_of<CGAL::Parallel_tag>(
  Star_set&, const Removal_settings&, Simplicial_complex_d::internal::Progress_reporter&);
#endif
template std::vector<Simplex_key> delaunay_cells_of_rows_in<CGAL::Epick_d<CGAL::Dynamic_dimension_tag>>(
    const Eigen::MatrixXd&, const std::vector<std::uint32_t>&);

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_EXPLICIT_INSTANTIATIONS_H
