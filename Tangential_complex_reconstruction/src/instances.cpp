// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The heaviest templates of the tangential complex, compiled once for the
// tools, tests and demo of this project, which then include the headers with
// CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED defined: the star
// pass (four regular triangulations, k = 1, 2, 3 and dynamic), the removal
// of inconsistencies with its repair, and the repair's local Delaunay
// triangulation, sequential and with TBB.

#include <CGAL/Tangential_complex_reconstruction/internal/Inconsistency_removal.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Local_delaunay_faces.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Local_star_dispatch.h>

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
template class Inconsistency_remover<CGAL::Sequential_tag>;
#ifdef CGAL_LINKED_WITH_TBB
template class Inconsistency_remover<CGAL::Parallel_tag>;
#endif
template std::vector<Simplex_key> local_delaunay_faces_in<CGAL::Epick_d<CGAL::Dynamic_dimension_tag>>(
    const Simplicial_complex_d::Point_cloud_d&, const std::vector<std::uint32_t>&, int, const std::vector<std::uint32_t>&);

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL
