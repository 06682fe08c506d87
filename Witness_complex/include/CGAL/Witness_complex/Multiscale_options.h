// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_MULTISCALE_OPTIONS_H
#define CGAL_WITNESS_COMPLEX_MULTISCALE_OPTIONS_H

#include <CGAL/Witness_complex/Betti_plateau.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/Progress.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef
The complex the multi-scale reconstruction follows.
*/
enum class Multiscale_complex
{
  /// The weak witness complex, relaxed as Guibas and Oudot do (`Witness_condition::guibas_oudot`).
  weak,
  /// The strong witness complex (`Witness_condition::strong`); it needs a relaxation.
  strong,
  /// The lazy witness complex (`lazy_witness_filtration()`).
  lazy
};

/// The name used in reports and on command lines: `weak`, `strong` or `lazy`.
inline const char* complex_name(Multiscale_complex c)
{
  return c == Multiscale_complex::weak ? "weak" : c == Multiscale_complex::strong ? "strong" : "lazy";
}

/*!
\ingroup PkgWitnessComplexRef
The settings of `multiscale_witness_reconstruction()` and `Multiscale_witness_reconstruction`.
*/
struct Multiscale_options
{
  /// The complex followed.
  Multiscale_complex complex = Multiscale_complex::weak;
  /// `rho`: at a step of insertion radius `r`, the relaxation (on distances)
  /// is `rho * r`. Negative (the default): `default_relaxation()`.
  double relaxation = -1;
  /// 0 records the Betti numbers after every insertion; `g > 0` each time
  /// the number of landmarks has grown by the factor `1 + g`.
  double growth = 0;
  /// `nu` of the lazy witness complex (0, 1 or 2).
  int lazy_nu = 2;
  /// The manifold is closed (compact, without boundary): the plateau is the
  /// longest run whose Betti numbers can be those of a closed
  /// `(max_dimension - 1)`-manifold (see `longest_plateau()`).
  bool closed_manifold = false;
  /// Steps whose complex is at least this much a cone
  /// (`Scale_step::cone_fraction`) are coarse: the landmarks do not sample
  /// the manifold yet, and no plateau holds them (see `Plateau_rule`).
  double coarse_cone_fraction = 0.5;
  /// Up to this many landmarks (at most 20), each recorded step's weak or
  /// strong complex is found from scratch, in one pass over the witnesses
  /// that marks each set of landmarks given in a byte array indexed by the
  /// set. While there are few landmarks, most witnesses' lists change at
  /// every insertion, and this costs less than updating the counts witness
  /// by witness. The results do not depend on it; 0 updates the counts from
  /// the first landmark. The lazy complex always updates them.
  std::size_t few_landmarks = 16;
  /// Called with the progress of the phase `"landmarks"` (landmarks
  /// inserted, out of the maximum) about a hundred times; returning `false`
  /// stops the reconstruction, the steps so far kept.
  Simplicial_complex_d::Progress_callback callback;
  /// Called at each recorded step with the step and its complex.
  std::function<void(const Scale_step&, const Simplicial_complex_d::Abstract_simplicial_complex&)> on_step;
};

/*!
\ingroup PkgWitnessComplexRef
The relaxation `rho` used when `Multiscale_options::relaxation` is negative:
0.1 for the weak and strong complexes of dimension `max_dimension` at least
3 (on surfaces and above, the weak witness complex keeps holes that a
relaxation of a tenth of the scale fills; the strong one needs a relaxation),
0 for curves' weak complex and for the lazy complex.
*/
inline double default_relaxation(Multiscale_complex complex, int max_dimension)
{
  if(complex == Multiscale_complex::strong) return 0.1;
  return complex == Multiscale_complex::weak && max_dimension >= 3 ? 0.1 : 0.;
}

/// The rule of `longest_plateau()` that `options` set.
inline Plateau_rule plateau_rule(const Multiscale_options& options)
{
  Plateau_rule rule;
  rule.closed_manifold = options.closed_manifold;
  rule.coarse_cone_fraction = options.coarse_cone_fraction;
  return rule;
}

/*!
\ingroup PkgWitnessComplexRef
What `multiscale_witness_reconstruction()` and `Multiscale_witness_reconstruction::result()` return.
*/
struct Multiscale_result
{
  /// The recorded steps, by increasing number of landmarks.
  std::vector<Scale_step> steps;
  /// The longest plateau (`longest_plateau()`).
  Betti_plateau plateau;
  /// The longest plateau with other Betti numbers (`runner_up_plateau()`):
  /// the answer the scales hold second.
  Betti_plateau runner_up;
  /// What a user should read before trusting the plateau, in plain sentences
  /// with numbers (`plateau_warnings()`); empty when nothing is doubtful.
  std::vector<std::string> warnings;
  /// The witness complex at the last step of the plateau: the reconstruction.
  Simplicial_complex_d::Abstract_simplicial_complex complex;
  /// The landmarks inserted, as point indices, in order (the complex at a
  /// step of `m` landmarks has the first `m` as vertices).
  std::vector<std::size_t> landmarks;
  /// Whether the callback stopped the insertions before `max_landmarks`.
  bool stopped = false;
};

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_MULTISCALE_OPTIONS_H
