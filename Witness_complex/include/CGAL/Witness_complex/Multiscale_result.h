// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_MULTISCALE_RESULT_H
#define CGAL_WITNESS_COMPLEX_MULTISCALE_RESULT_H

#include <CGAL/Witness_complex/Betti_plateau.h>
#include <CGAL/Witness_complex/Named_parameters.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <cstddef>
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
The relaxation `rho` used when the named parameter `relaxation` is negative (the default):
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

/*!
\ingroup PkgWitnessComplexRef
The rule of `finest_plateau()` that the named parameters `closed_manifold`,
`coarse_cone_fraction` and `finest_plateau_fraction` set (the others are ignored), as the multi-scale
reconstruction given `np` applies it.
*/
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Plateau_rule plateau_rule(const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Plateau_rule rule;
  rule.closed_manifold = choose_parameter(get_parameter(np, internal_np::closed_manifold), false);
  rule.coarse_cone_fraction = choose_parameter(get_parameter(np, internal_np::coarse_cone_fraction), 0.5);
  rule.finest_fraction = choose_parameter(get_parameter(np, internal_np::finest_plateau_fraction), 0.4);
  return rule;
}

/*!
\ingroup PkgWitnessComplexRef
Where the time of a multi-scale reconstruction went: wall-clock seconds per
phase. With `CGAL::Parallel_tag` the Betti numbers of a step are found
beside the next insertions, and their time is their own.
*/
struct Multiscale_timings
{
  /// Finding each next landmark, the point farthest from those inserted.
  double landmark_selection = 0;
  /// Updating the witnesses' lists of nearest landmarks.
  double nearest_landmark_lists = 0;
  /// Updating the witness complex at the recorded steps, with their cone fractions.
  double complex_updates = 0;
  /// The recorded steps' Betti numbers.
  double betti_numbers = 0;
  /// Choosing the plateau after each step, and building the result's complex.
  double plateau = 0;
};

/*!
\ingroup PkgWitnessComplexRef
What `multiscale_witness_reconstruction()` and `Multiscale_witness_reconstruction::result()` return.
*/
struct Multiscale_result
{
  /// The recorded steps, by increasing number of landmarks.
  std::vector<Scale_step> steps;
  /// The plateau (`finest_plateau()`): the finest steady Betti numbers.
  Betti_plateau plateau;
  /// The longest run with other Betti numbers (`runner_up_plateau()`):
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
  /// Where the time went.
  Multiscale_timings timings;
};

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_MULTISCALE_RESULT_H
