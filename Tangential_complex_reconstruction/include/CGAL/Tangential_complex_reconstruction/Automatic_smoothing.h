// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_AUTOMATIC_SMOOTHING_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_AUTOMATIC_SMOOTHING_H

#include <CGAL/Tangential_complex_reconstruction/Statistics.h>
#include <CGAL/Tangential_complex_reconstruction/Tangential_complex.h>

#include <CGAL/Simplicial_complex_d/Local_pca_smoothing.h>
#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Noise_estimate.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {

/*!
\ingroup PkgTangentialComplexReconstructionRef
What `smooth_if_noisy()` measured and chose.
*/
struct Smoothing_choice
{
  /// The points to reconstruct: the input, or the input after `passes` passes.
  Simplicial_complex_d::Point_cloud_d points;
  /// Passes of `Simplicial_complex_d::smooth_by_local_pca()` kept.
  int passes = 0;
  /// The normal spread (`Simplicial_complex_d::estimate_normal_spread()`) of the input, then after each pass tried.
  std::vector<double> normal_spreads;
  /// Inconsistent simplices of the tangential complex before removal, of the input, then after each pass
  /// tried (empty when the input did not look noisy, so that no pass was tried).
  std::vector<std::size_t> inconsistent_simplices;
  /// Whether a pass was tried.
  bool tried() const { return normal_spreads.size() > 1; }
};

/*!
\ingroup PkgTangentialComplexReconstructionRef

Denoises `points`, a sample of a `k`-manifold, when it looks noisy, and only
as far as it helps: when its normal spread is above
`Statistics::noisy_spread`, one pass of local PCA projection (30 neighbors)
is tried, and kept when it leaves at most a third of the inconsistent
simplices of the tangential complex (before removal); passes go on, at most
`max_passes`, while the spread is still above the threshold and each pass
keeps that promise.

Noise makes inconsistencies at nearly every point, and one pass removes
nearly all of them (measured on 2026-12-17: by 9 to 150 times on spheres,
tori, a flat torus in R^4, circles, a 3-sphere and a
hemisphere with Gaussian noise of 0.3% to 2% of their size). Where the
spread comes from features finer than the sample, smoothing does not help
and is refused: on `bunny_5000.off` (spread 0.055) a pass removes a fifth of
the inconsistencies and spoils the ears; on a flat ellipsoid it merges the
two sheets and multiplies them by 2.8.

The named parameter `star_reach` is passed to the tangential complexes that
count the inconsistencies.

\throws std::invalid_argument as the constructor of `Tangential_complex`, on bad input.
*/
template <class Traits = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>, class ConcurrencyTag = CGAL::Sequential_tag,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Smoothing_choice smooth_if_noisy(const Simplicial_complex_d::Point_cloud_d& points, int k, int max_passes = 3,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double reach = choose_parameter(get_parameter(np, internal_np::star_reach),
                                        Tangential_complex<Traits, ConcurrencyTag>::default_reach_factor);
  auto spread_of = [k](const Simplicial_complex_d::Point_cloud_d& p) {
    const Simplicial_complex_d::Neighbor_search_d search(p);
    return Simplicial_complex_d::estimate_normal_spread(p, search, k);
  };
  auto inconsistent_of = [](Tangential_complex<Traits, ConcurrencyTag>&& tc) {
    tc.compute_tangential_complex();
    return tc.number_of_inconsistent_simplices();
  };
  // Constructed first: it throws on bad input as the reconstruction would.
  Tangential_complex<Traits, ConcurrencyTag> input(points, k, parameters::star_reach(reach));
  Smoothing_choice choice;
  choice.points = points;
  choice.normal_spreads.push_back(spread_of(points));
  if(!(choice.normal_spreads.back() > Statistics::noisy_spread)) return choice;
  choice.inconsistent_simplices.push_back(inconsistent_of(std::move(input)));
  if(choice.inconsistent_simplices.back() == 0) return choice;  // nothing for smoothing to remove
  while(choice.passes < max_passes && choice.normal_spreads.back() > Statistics::noisy_spread) {
    Simplicial_complex_d::Point_cloud_d next = Simplicial_complex_d::smooth_by_local_pca(choice.points, k, 30, 1);
    choice.normal_spreads.push_back(spread_of(next));
    choice.inconsistent_simplices.push_back(
      inconsistent_of(Tangential_complex<Traits, ConcurrencyTag>(next, k, parameters::star_reach(reach))));
    const std::size_t before = choice.inconsistent_simplices[choice.inconsistent_simplices.size() - 2];
    if(3 * choice.inconsistent_simplices.back() > before) break;  // what it removes is not noise
    choice.points.swap(next);
    ++choice.passes;
  }
  return choice;
}

/*!
\ingroup PkgTangentialComplexReconstructionRef

Says in `warnings` (a reconstruction's `Statistics::warnings`) what
`smooth_if_noisy()` did, when it tried a pass: a kept pass (the complex's
vertices are then the denoised points), a refused one; and takes out the
advice to denoise, which holds only when nothing was tried. `keep_hint` and
`force_hint`, when not empty, end the two sentences in parentheses (how the
caller's user keeps the input, or forces smoothing).
*/
inline void add_smoothing_warnings(const Smoothing_choice& c, std::vector<std::string>& warnings,
                                   const std::string& keep_hint = std::string(),
                                   const std::string& force_hint = std::string())
{
  if(!c.tried()) return;
  const std::string noisy = "the sample looks noisy";
  warnings.erase(std::remove_if(warnings.begin(), warnings.end(),
                                [&](const std::string& w) { return w.rfind(noisy, 0) == 0; }),
                 warnings.end());
  auto fixed = [](double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", x);
    return std::string(text);
  };
  auto hint = [](const std::string& h) { return h.empty() ? h : " (" + h + ")"; };
  const std::vector<std::size_t>& n = c.inconsistent_simplices;
  const std::vector<double>& s = c.normal_spreads;
  const std::size_t kept = std::size_t(c.passes);
  std::vector<std::string> said;
  if(c.passes > 0)
    said.push_back("the sample looked noisy (its points spread across the manifold by " + fixed(s.front()) +
                   " times the local spacing): it was denoised by " + std::to_string(c.passes) +
                   (c.passes == 1 ? " pass" : " passes") +
                   " of projection onto local PCA planes, which took the inconsistent simplices from " +
                   std::to_string(n.front()) + " to " + std::to_string(n[kept]) + " (spread " + fixed(s[kept]) +
                   "); the complex's vertices are the denoised points" + hint(keep_hint));
  if(kept + 1 < n.size())
    said.push_back(std::string(c.passes > 0 ? "a further smoothing pass"
                                            : "the sample looks noisy (spread " + fixed(s.front()) + "), but smoothing") +
                   " was not kept: it took the inconsistent simplices from " + std::to_string(n[kept]) + " to " +
                   std::to_string(n[kept + 1]) +
                   " (a pass is kept when it leaves at most a third), so the spread more likely comes from features "
                   "finer than the sample than from noise" + hint(force_hint));
  warnings.insert(warnings.begin(), said.begin(), said.end());
}

} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_AUTOMATIC_SMOOTHING_H
