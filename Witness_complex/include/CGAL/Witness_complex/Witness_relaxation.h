// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_WITNESS_RELAXATION_H
#define CGAL_WITNESS_COMPLEX_WITNESS_RELAXATION_H

#include <CGAL/Witness_complex/Nearest_landmarks.h>



#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef

How a witness `w` witnesses a simplex `s` of landmarks with relaxation `r`:
every vertex `l` of `s` satisfies `f(d(w, l)) <= f(d_ref) + r`, where `f` is
the identity or the square (`Relaxation_measure`) and the reference distance
`d_ref` depends on the condition. The smallest such `r` is the value of `s`
at `w`; the value of `s` in a witness filtration is the smallest value over
the witnesses, raised to the values of its faces.
*/
enum class Witness_condition
{
  /// de Silva and Carlsson's weak witness, relaxed as in GUDHI's relaxed
  /// witness complex: `d_ref` is the distance to the nearest landmark not in
  /// `s`. With `r = 0` it is the weak witness complex.
  weak,
  /// Guibas and Oudot's nu-witness: `d_ref` is the distance to the `|s|`-th
  /// nearest landmark. It witnesses more than `weak` for the same `r`, and is
  /// the weak witness complex at `r = 0` as well.
  guibas_oudot,
  /// Strong witness: `d_ref` is the distance to the nearest landmark. At
  /// `r = 0` it gives the vertices only.
  strong
};

/*!
\ingroup PkgWitnessComplexRef
What a relaxation adds to: distances (nu, additive) or squared distances
(alpha^2, as GUDHI's filtration values).
*/
enum class Relaxation_measure
{
  /// `d(w, l) <= d_ref + r`.
  distance,
  /// `d(w, l)^2 <= d_ref^2 + r`.
  squared_distance
};

/// The name used in reports and on command lines: `weak`, `guibas-oudot` or `strong`.
inline const char* condition_name(Witness_condition c)
{
  switch(c) {
  case Witness_condition::weak: return "weak";
  case Witness_condition::guibas_oudot: return "guibas-oudot";
  default: return "strong";
  }
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_WITNESS_RELAXATION_H
