// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The settings of the multi-scale reconstruction, as its named parameters give them.

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_MULTISCALE_SETTINGS_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_MULTISCALE_SETTINGS_H

#include <CGAL/Witness_complex/Betti_plateau.h>
#include <CGAL/Witness_complex/Multiscale_result.h>
#include <CGAL/Witness_complex/Named_parameters.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/Progress.h>
#include <CGAL/Simplicial_complex_d/internal/Cgal_callback_check.h>

#include <cstddef>
#include <functional>
#include <limits>

namespace CGAL {
namespace Witness_complex {
namespace internal {

// The settings of the multi-scale reconstruction, read from its named
// parameters (Named_parameters.h, which documents each).
struct Multiscale_settings
{
  // The complex followed.
  Multiscale_complex complex = Multiscale_complex::weak;
  // `rho`: at a step of insertion radius `r`, the relaxation (on distances)
  // is `rho * r`. Negative (the default): `default_relaxation()`.
  double relaxation = -1;
  // 0 records the Betti numbers after every insertion; `g > 0` each time
  // the number of landmarks has grown by the factor `1 + g`.
  double growth = 0;
  // `nu` of the lazy witness complex (0, 1 or 2).
  int lazy_nu = 2;
  // The manifold is closed (compact, without boundary): the plateau is the
  // chosen among the runs whose Betti numbers can be those of a closed
  // `(max_dimension - 1)`-manifold (see `finest_plateau()`).
  bool closed_manifold = false;
  // Steps whose complex is at least this much a cone
  // (`Scale_step::cone_fraction`) are coarse: the landmarks do not sample
  // the manifold yet, and no plateau holds them (see `Plateau_rule`).
  double coarse_cone_fraction = 0.5;
  // The plateau is the finest run at least this share of the longest's
  // length (see `finest_plateau()`).
  double finest_plateau_fraction = 0.4;
  // Up to this many landmarks (at most 20), each recorded step's weak or
  // strong complex is found from scratch, in one pass over the witnesses
  // that marks each set of landmarks given in a byte array indexed by the
  // set. While there are few landmarks, most witnesses' lists change at
  // every insertion, and this costs less than updating the counts witness
  // by witness. The results do not depend on it; 0 updates the counts from
  // the first landmark. The lazy complex always updates them.
  std::size_t few_landmarks = 16;
  // Only the first this many points (in the metric's numbering) may be
  // landmarks; the others only witness.
  std::size_t landmark_candidates = std::numeric_limits<std::size_t>::max();
  // Called with the progress of the phase `"landmarks"` (landmarks
  // inserted, out of the maximum) about a hundred times; returning `false`
  // stops the reconstruction, the steps so far kept.
  Simplicial_complex_d::Progress_callback callback;
  // Called at each recorded step with the step and its complex.
  std::function<void(const Scale_step&, const Simplicial_complex_d::Abstract_simplicial_complex&)> on_step;
};


template <class NamedParameters>
Multiscale_settings multiscale_settings(const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  static_assert(!Simplicial_complex_d::internal::has_cgal_callback<NamedParameters>(),
                "CGAL::parameters::callback takes a bool(double): use Witness_complex::parameters::callback");
  Multiscale_settings s;
  s.complex = choose_parameter(get_parameter(np, internal_np::witness_complex_kind), s.complex);
  s.relaxation = choose_parameter(get_parameter(np, internal_np::relaxation), s.relaxation);
  s.growth = choose_parameter(get_parameter(np, internal_np::growth), s.growth);
  s.lazy_nu = choose_parameter(get_parameter(np, internal_np::lazy_nu), s.lazy_nu);
  const Plateau_rule rule = plateau_rule(np);
  s.closed_manifold = rule.closed_manifold;
  s.coarse_cone_fraction = rule.coarse_cone_fraction;
  s.finest_plateau_fraction = rule.finest_fraction;
  s.few_landmarks = choose_parameter(get_parameter(np, internal_np::few_landmarks), s.few_landmarks);
  s.landmark_candidates = choose_parameter(get_parameter(np, internal_np::landmark_candidates), s.landmark_candidates);
  s.callback = choose_parameter(get_parameter(np, internal_np::progress_callback), Simplicial_complex_d::Progress_callback());
  s.on_step = choose_parameter(get_parameter(np, internal_np::step_callback), decltype(s.on_step)());
  return s;
}

// The rule of finest_plateau() that `s` sets.
inline Plateau_rule plateau_rule_of(const Multiscale_settings& s)
{
  Plateau_rule rule;
  rule.closed_manifold = s.closed_manifold;
  rule.coarse_cone_fraction = s.coarse_cone_fraction;
  rule.finest_fraction = s.finest_plateau_fraction;
  return rule;
}

} // namespace internal
} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_MULTISCALE_SETTINGS_H
