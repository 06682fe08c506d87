// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_NAMED_PARAMETERS_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_NAMED_PARAMETERS_H

#include <CGAL/Simplicial_complex_d/internal/Named_parameter_macros.h>

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Tangential_complex_reconstruction {

/// \cond SKIP_IN_MANUAL
namespace internal_np {
enum number_of_neighbors_for_pca_t { number_of_neighbors_for_pca };
enum tangent_space_map_t { tangent_space_map };
enum inconsistency_removal_strategy_t { inconsistency_removal_strategy };
enum max_relative_weight_t { max_relative_weight };
enum repair_inconsistencies_t { repair_inconsistencies };
enum star_reach_t { star_reach };
enum closed_manifold_t { closed_manifold };
// This package's own tag: its callback takes a `Progress` and returns
// whether to go on, not CGAL's `bool(double)`.
enum progress_callback_t { progress_callback };

} // namespace internal_np

// CGAL's Named_function_parameters, with chaining members for this
// package's parameters (CGAL's own list cannot be extended out of tree).
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  using CGAL::Named_function_parameters<T, Tag, Base>::Named_function_parameters;

  CGAL_SCD_CHAINED_PARAMETER(internal_np::number_of_neighbors_for_pca_t, number_of_neighbors_for_pca)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::tangent_space_map_t, tangent_space_map)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::progress_callback_t, callback)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::inconsistency_removal_strategy_t, inconsistency_removal_strategy)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::max_relative_weight_t, max_relative_weight)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::repair_inconsistencies_t, repair_inconsistencies)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::star_reach_t, star_reach)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::closed_manifold_t, closed_manifold)
  CGAL_SCD_CHAINED_PARAMETER(CGAL::internal_np::point_t, point_map)
  CGAL_SCD_CHAINED_PARAMETER(CGAL::internal_np::random_seed_t, random_seed)
  CGAL_SCD_CHAINED_PARAMETER(CGAL::internal_np::maximum_running_time_t, maximum_running_time)
  CGAL_SCD_CHAINED_PARAMETER(CGAL::internal_np::number_of_iterations_t, number_of_iterations)
};
/// \endcond

/*!
\ingroup PkgTangentialComplexReconstructionRef
Named parameters of the package, chainable as in %CGAL:
`parameters::number_of_neighbors_for_pca(30).star_reach(4.)`. Concurrency is a template parameter, as in %CGAL.
*/
namespace parameters {

using CGAL::parameters::default_values;

/// Number of nearest neighbors whose principal component analysis gives a tangent space.
CGAL_SCD_NAMED_PARAMETER(internal_np::number_of_neighbors_for_pca_t, number_of_neighbors_for_pca)
/// A property map from point index to the tangent space at the point, given by `k` spanning vectors.
CGAL_SCD_NAMED_PARAMETER(internal_np::tangent_space_map_t, tangent_space_map)
/// A `Simplicial_complex_d::Progress_callback`, for progress and cancellation.
CGAL_SCD_NAMED_PARAMETER(internal_np::progress_callback_t, callback)
/// An `Inconsistency_removal_strategy`.
CGAL_SCD_NAMED_PARAMETER(internal_np::inconsistency_removal_strategy_t, inconsistency_removal_strategy)
/// The relative amplitude omega_0 (in (0, 1/2)) of weights and moves: a squared weight at most
/// `omega_0^2 l_p^2`, a move at most `omega_0 l_p`, `l_p` the distance from `p` to its nearest neighbor.
CGAL_SCD_NAMED_PARAMETER(internal_np::max_relative_weight_t, max_relative_weight)
/// Whether the inconsistency removal repairs the regions that weights and moves leave inconsistent (a `bool`).
CGAL_SCD_NAMED_PARAMETER(internal_np::repair_inconsistencies_t, repair_inconsistencies)
/// The reach of a star (a `double`), in units of its point's local spacing (the distance to its
/// `max(2k, 6)`-th nearest neighbor): the cells of a star whose power center is farther from its point are
/// left out, so that the stars at the boundary of the sample are partial (half-balls) and stay local.
/// Infinity keeps whole stars; default 5.
CGAL_SCD_NAMED_PARAMETER(internal_np::star_reach_t, star_reach)
/// Whether the manifold is known to have no boundary (a `bool`): the repair may then close holes
/// that the sample does not cover, by retriangulating their region.
CGAL_SCD_NAMED_PARAMETER(internal_np::closed_manifold_t, closed_manifold)
/// The point of each element of the input range: a `ReadablePropertyMap` to the traits' `Point_d`.
CGAL_SCD_NAMED_PARAMETER(CGAL::internal_np::point_t, point_map)
/// Seed of the random weights and moves (an `unsigned int`).
CGAL_SCD_NAMED_PARAMETER(CGAL::internal_np::random_seed_t, random_seed)
/// Time limit in seconds of the inconsistency removal (a `double`; 0: none).
CGAL_SCD_NAMED_PARAMETER(CGAL::internal_np::maximum_running_time_t, maximum_running_time)
/// Largest number of rounds of the inconsistency removal (a `std::size_t`).
CGAL_SCD_NAMED_PARAMETER(CGAL::internal_np::number_of_iterations_t, number_of_iterations)

} // namespace parameters
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_NAMED_PARAMETERS_H
