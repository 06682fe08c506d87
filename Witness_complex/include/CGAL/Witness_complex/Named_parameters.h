// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_NAMED_PARAMETERS_H
#define CGAL_WITNESS_COMPLEX_NAMED_PARAMETERS_H

#include <CGAL/Simplicial_complex_d/internal/Named_parameter_macros.h>

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Witness_complex {

/// \cond SKIP_IN_MANUAL
namespace internal_np {
enum witness_complex_kind_t { witness_complex_kind };
enum relaxation_t { relaxation };
enum growth_t { growth };
enum lazy_nu_t { lazy_nu };
enum closed_manifold_t { closed_manifold };
enum coarse_cone_fraction_t { coarse_cone_fraction };
enum finest_plateau_fraction_t { finest_plateau_fraction };
enum few_landmarks_t { few_landmarks };
enum landmark_candidates_t { landmark_candidates };
enum step_callback_t { step_callback };
enum max_relative_weight_t { max_relative_weight };
enum sliver_bound_t { sliver_bound };
enum number_of_passes_t { number_of_passes };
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

  CGAL_SCD_CHAINED_PARAMETER(internal_np::witness_complex_kind_t, witness_complex_kind)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::relaxation_t, relaxation)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::growth_t, growth)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::lazy_nu_t, lazy_nu)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::closed_manifold_t, closed_manifold)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::coarse_cone_fraction_t, coarse_cone_fraction)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::finest_plateau_fraction_t, finest_plateau_fraction)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::few_landmarks_t, few_landmarks)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::landmark_candidates_t, landmark_candidates)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::step_callback_t, step_callback)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::max_relative_weight_t, max_relative_weight)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::sliver_bound_t, sliver_bound)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::number_of_passes_t, number_of_passes)
  CGAL_SCD_CHAINED_PARAMETER(internal_np::progress_callback_t, callback)
};
/// \endcond

/*!
\ingroup PkgWitnessComplexRef
Named parameters of the package, chainable as in %CGAL:
`parameters::witness_complex_kind(Multiscale_complex::lazy).growth(0.02)`. Concurrency is a template
parameter, as in %CGAL.
*/
namespace parameters {

using CGAL::parameters::default_values;

/// The complex the multi-scale reconstruction follows: a `Multiscale_complex`.
CGAL_SCD_NAMED_PARAMETER(internal_np::witness_complex_kind_t, witness_complex_kind)
/// A `double`. Of the multi-scale reconstruction: `rho`, at a step of insertion radius `r` the relaxation
/// on distances is `rho r` (negative: `default_relaxation()`). Of `weighted_witness_complex()`: `nu`, the
/// Guibas-Oudot relaxation on power distances (squared units; 0 is the weak condition).
CGAL_SCD_NAMED_PARAMETER(internal_np::relaxation_t, relaxation)
/// A `double`: 0 records the Betti numbers after every insertion, `g > 0` each time the number of
/// landmarks has grown by the factor `1 + g`.
CGAL_SCD_NAMED_PARAMETER(internal_np::growth_t, growth)
/// An `int`: `nu` of the lazy witness complex (0, 1 or 2).
CGAL_SCD_NAMED_PARAMETER(internal_np::lazy_nu_t, lazy_nu)
/// A `bool`: the manifold is closed (compact, without boundary), and the plateau is chosen among the runs whose
/// Betti numbers can be those of a closed `(max_dimension - 1)`-manifold (see `finest_plateau()`).
CGAL_SCD_NAMED_PARAMETER(internal_np::closed_manifold_t, closed_manifold)
/// A `double`: steps whose complex is at least this much a cone (`Scale_step::cone_fraction`) are coarse,
/// on no plateau (see `Plateau_rule`).
CGAL_SCD_NAMED_PARAMETER(internal_np::coarse_cone_fraction_t, coarse_cone_fraction)
/// A `double` in `(0, 1]`: the plateau is the finest run at least this share of the longest's length
/// (`finest_plateau()`, `Plateau_rule::finest_fraction`); 1 takes the longest.
CGAL_SCD_NAMED_PARAMETER(internal_np::finest_plateau_fraction_t, finest_plateau_fraction)
/// A `std::size_t` up to 20: up to this many landmarks, each recorded step's weak or strong complex is found
/// from scratch, in one pass over the witnesses; the results do not depend on it.
CGAL_SCD_NAMED_PARAMETER(internal_np::few_landmarks_t, few_landmarks)
/// A `std::size_t` `n`, at least 1: only the first `n` points may be landmarks. When a later point `i` is the
/// farthest from the landmarks, its source `i mod n` is inserted (the layout of `tangent_plane_witnesses()`),
/// or the farthest of the first `n` when that one is a landmark already; the step's scale is the farthest
/// point's distance. Default: all the points.
CGAL_SCD_NAMED_PARAMETER(internal_np::landmark_candidates_t, landmark_candidates)
/// Called at each recorded step with the step and its complex: a
/// `std::function<void(const Scale_step&, const Simplicial_complex_d::Abstract_simplicial_complex&)>`.
CGAL_SCD_NAMED_PARAMETER(internal_np::step_callback_t, step_callback)
/// A `double` in `[0, 1/2)`: `rho` of `weighted_witness_complex()`, the weight of a landmark is at most
/// `rho` times its distance to the nearest other landmark.
CGAL_SCD_NAMED_PARAMETER(internal_np::max_relative_weight_t, max_relative_weight)
/// A `double` in `[0, 1]`: `sigma_0` of `weighted_witness_complex()`, a simplex of dimension 2 to `k`
/// whose thickness is below it is a sliver.
CGAL_SCD_NAMED_PARAMETER(internal_np::sliver_bound_t, sliver_bound)
/// An `int`: the rounds of `weighted_witness_complex()` over all landmarks.
CGAL_SCD_NAMED_PARAMETER(internal_np::number_of_passes_t, number_of_passes)
/// A `Simplicial_complex_d::Progress_callback`, for progress and cancellation.
CGAL_SCD_NAMED_PARAMETER(internal_np::progress_callback_t, callback)

} // namespace parameters
} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_NAMED_PARAMETERS_H
