// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The settings of the weighted witness complex, as its named parameters give them.

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_WEIGHTED_WITNESS_SETTINGS_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_WEIGHTED_WITNESS_SETTINGS_H

#include <CGAL/Witness_complex/Named_parameters.h>

#include <CGAL/Simplicial_complex_d/Progress.h>
#include <CGAL/Simplicial_complex_d/internal/Cgal_callback_check.h>

namespace CGAL {
namespace Witness_complex {
namespace internal {

// Named_parameters.h documents each.
struct Weighted_witness_settings
{
  double max_relative_weight = 0.4;  // rho
  double sliver_bound = 0.1;         // sigma_0
  double relaxation = 0;             // nu, on power distances
  int passes = 3;
  Simplicial_complex_d::Progress_callback callback;
};

template <class NamedParameters>
Weighted_witness_settings weighted_witness_settings(const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  static_assert(!Simplicial_complex_d::internal::has_cgal_callback<NamedParameters>(),
                "CGAL::parameters::callback takes a bool(double): use Witness_complex::parameters::callback");
  Weighted_witness_settings s;
  s.max_relative_weight = choose_parameter(get_parameter(np, internal_np::max_relative_weight), s.max_relative_weight);
  s.sliver_bound = choose_parameter(get_parameter(np, internal_np::sliver_bound), s.sliver_bound);
  s.relaxation = choose_parameter(get_parameter(np, internal_np::relaxation), s.relaxation);
  s.passes = choose_parameter(get_parameter(np, internal_np::number_of_passes), s.passes);
  s.callback = choose_parameter(get_parameter(np, internal_np::progress_callback), Simplicial_complex_d::Progress_callback());
  return s;
}

} // namespace internal
} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_WEIGHTED_WITNESS_SETTINGS_H
