// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INCONSISTENCY_REMOVAL_STRATEGY_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INCONSISTENCY_REMOVAL_STRATEGY_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Tangential_complex_reconstruction {

/*!
\ingroup PkgTangentialComplexReconstructionRef
How `Tangential_complex::remove_inconsistencies()` makes the stars agree.
All keep the points' positions except `perturb_positions`. With each of
them, what is left inconsistent is then repaired, unless the named parameter
`repair_inconsistencies` is `false` (see the user manual).
*/
enum class Inconsistency_removal_strategy
{
  /// The default: `skyline_weights` while it makes progress, then
  /// `perturb_positions` for the inconsistencies left (exact degeneracies of
  /// grid-like samples, which small weights do not break). Only the points
  /// moved in the second phase leave their input position.
  automatic,
  /// Boissonnat and Ghosh's weight assignment: each vertex of an
  /// inconsistent simplex in turn gets the squared weight, in
  /// `[0, omega_0^2 l_p^2]`, at the highest point of the skyline of its
  /// candidate configurations, then random weights for what is left.
  skyline_weights,
  /// New random squared weights in `[0, omega_0^2 l_p^2]` for the vertices of
  /// inconsistent simplices, round after round.
  perturb_weights,
  /// Random moves of the vertices of inconsistent simplices in their tangent
  /// spaces, by at most `omega_0 l_p` (GUDHI's method); the output's vertices
  /// are the moved points.
  perturb_positions
};

/// The strategy's name, as the command-line tool spells it.
inline const char* strategy_name(Inconsistency_removal_strategy s)
{
  switch(s) {
  case Inconsistency_removal_strategy::automatic: return "automatic";
  case Inconsistency_removal_strategy::skyline_weights: return "skyline-weights";
  case Inconsistency_removal_strategy::perturb_weights: return "perturb-weights";
  case Inconsistency_removal_strategy::perturb_positions: return "perturb-positions";
  }
  return "?";
}

/// The strategy named `name`. \throws std::invalid_argument for an unknown name.
inline Inconsistency_removal_strategy strategy_from_name(const std::string& name)
{
  for(auto s : {Inconsistency_removal_strategy::automatic, Inconsistency_removal_strategy::skyline_weights, Inconsistency_removal_strategy::perturb_weights,
                Inconsistency_removal_strategy::perturb_positions})
    if(name == strategy_name(s)) return s;
  throw std::invalid_argument("unknown inconsistency removal strategy '" + name +
                              "' (expected automatic, skyline-weights, perturb-weights or perturb-positions)");
}

} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INCONSISTENCY_REMOVAL_STRATEGY_H
