// The surface the witness tool and the demo hand out for k = 2: the first of
// the surfaces extracted at the plateau's landmarks, from the witness
// filtration and then from the weighted one (sliver-removing weights), that
// is a manifold with the plateau's Betti numbers.

#ifndef MANIFOLD_TOOLS_PLATEAU_SURFACE_H
#define MANIFOLD_TOOLS_PLATEAU_SURFACE_H

#include <CGAL/Witness_complex/Betti_plateau.h>
#include <CGAL/Witness_complex/Multiscale_reconstruction.h>
#include <CGAL/Witness_complex/Weighted_witness_complex.h>
#include <CGAL/Witness_complex/Witness_surface.h>

#include <CGAL/Simplicial_complex_d/Manifold_report.h>

#include "boundary_evidence.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace manifold_tools {

struct Tried_surface
{
  bool weighted = false;
  std::size_t landmarks = 0;  // the plateau's step it was extracted at
  CGAL::Witness_complex::Witness_surface_result surface;
  CGAL::Simplicial_complex_d::Manifold_report checks;
};

struct Plateau_surface
{
  std::vector<Tried_surface> tried;  // in the order tried; the last is the one handed out when `found`
  bool found = false;
};

// The settings of the sliver-removing weights at a plateau's landmarks, all
// given explicitly so that the report can say them: the relaxation on power
// distances matching a relaxation `rho` on distances at the scale `r`
// (d <= d_j + rho r, for d_j about r, is d^2 <= d_j^2 + ((1 + rho)^2 - 1) r^2),
// and the package's defaults for the rest.
struct Plateau_weighting
{
  double relaxation = 0, max_relative_weight = 0.4, sliver_bound = 0.1;
  int passes = 3;
  CGAL::Simplicial_complex_d::Progress_callback callback;

  auto parameters() const
  {
    return CGAL::Witness_complex::parameters::relaxation(relaxation)
      .max_relative_weight(max_relative_weight)
      .sliver_bound(sliver_bound)
      .number_of_passes(passes)
      .callback(callback);
  }
};

inline Plateau_weighting plateau_weighting(double rho, double r, const CGAL::Simplicial_complex_d::Progress_callback& callback)
{
  Plateau_weighting w;
  w.relaxation = ((1 + rho) * (1 + rho) - 1) * r * r;
  w.callback = callback;
  return w;
}

// How far Betti numbers are from the plateau's: the sum of the differences.
inline std::size_t betti_distance(std::vector<std::size_t> a, std::vector<std::size_t> b)
{
  a.resize((std::max)(a.size(), b.size()), 0);
  b.resize(a.size(), 0);
  std::size_t d = 0;
  for(std::size_t i = 0; i < a.size(); ++i) d += a[i] > b[i] ? a[i] - b[i] : b[i] - a[i];
  return d;
}

// The weights move triangles locally: they may close a few holes, not many,
// and cost much at a large relaxation; farther than this from the plateau,
// the weighted surface is not tried.
constexpr std::size_t weights_may_repair = 4;

// A scale to extract a surface at: the first landmarks of a step, and the
// largest filtration value (squared units).
struct Surface_scale
{
  std::size_t landmarks = 0;
  double max_value = 0;
};

// The scales of a plateau's steps tried, in order: its last step, its first,
// its middle one. Every step of a plateau has its Betti numbers, but its
// surface need not: on a chain of five rings (tubes 3 spacings thick, 10^4
// points and 9 tangent-plane witnesses each) the last step's surface has
// one handle too many and the first step's is right.
inline std::vector<Surface_scale> plateau_scales(const CGAL::Witness_complex::Multiscale_result& r,
                                                 const CGAL::Witness_complex::Betti_plateau& p)
{
  std::vector<Surface_scale> scales;
  for(std::size_t step : {p.last_step, p.first_step, (p.first_step + p.last_step) / 2}) {
    if(step >= r.steps.size() || !std::isfinite(r.steps[step].radius) || r.steps[step].landmarks < 3) continue;
    const Surface_scale s{r.steps[step].landmarks, 4 * r.steps[step].radius * r.steps[step].radius};
    if(std::none_of(scales.begin(), scales.end(), [&](const Surface_scale& t) { return t.landmarks == s.landmarks; }))
      scales.push_back(s);
  }
  return scales;
}

// The first surface that is a manifold with the plateau's Betti numbers
// `betti`: extracted at each of `scales` in turn, then with weights at the
// first; `weights(landmarks)` gives those landmarks' weights, computed only
// when needed; `weighted_only`: the user asked for the weighted surface (at
// the first scale). `landmarks`: all of them, in order.
template <class Metric, class Weights>
Plateau_surface plateau_surface(const Metric& metric, const std::vector<std::size_t>& landmarks,
                                const std::vector<Surface_scale>& scales, const std::vector<std::size_t>& betti,
                                bool weighted_only, const Weights& weights)
{
  namespace WC = CGAL::Witness_complex;
  Plateau_surface p;
  if(scales.empty()) return p;
  auto first = [&](std::size_t m) { return std::vector<std::size_t>(landmarks.begin(), landmarks.begin() + std::ptrdiff_t(m)); };
  auto tried = [&](Tried_surface t) {
    t.checks = CGAL::Simplicial_complex_d::manifold_report(t.surface.complex, 2);
    p.found = t.checks.is_manifold() && t.checks.betti_numbers == betti;
    p.tried.push_back(std::move(t));
    return p.found;
  };
  if(!weighted_only)
    for(const Surface_scale& s : scales) {
      Tried_surface t;
      t.landmarks = s.landmarks;
      t.surface = WC::witness_surface(metric, first(s.landmarks), s.max_value);
      if(tried(std::move(t))) return p;
    }
  // The weights move triangles locally: from the first scale's surface, tried only when near.
  if(!weighted_only && betti_distance(p.tried.front().checks.betti_numbers, betti) > weights_may_repair) return p;
  Tried_surface t;
  t.weighted = true;
  t.landmarks = scales.front().landmarks;
  t.surface = WC::weighted_witness_surface(metric, first(t.landmarks), weights(first(t.landmarks)), scales.front().max_value);
  tried(std::move(t));
  return p;
}

// Whether a plateau's landmarks and scale can give a surface.
inline bool surface_possible(const CGAL::Witness_complex::Betti_plateau& p)
{
  return p.landmarks_to >= 3 && std::isfinite(p.radius_to);
}

struct Surface_choice
{
  Plateau_surface surface;       // at the landmarks of the plateau taken
  bool runner_up_taken = false;  // the plateau taken is the multi-scale run's runner-up
};

// The surface at the plateau's landmarks. When none agrees with the
// plateau, the plateau's Betti numbers are no closed surface's (they fail
// Z/2 Poincare duality), and one is a closed 2-manifold with the runner-up's
// Betti numbers, which are a closed surface's, and a surface at the
// runner-up's landmarks agrees with the runner-up and is closed too: that
// one. Two closed surfaces at two scales then contradict a plateau that no
// closed surface can have (GUDHI's tore3D_1307.off, whose longest plateau
// is the solid torus's 1 1 0). Where the plateau could be a closed
// surface's, surfaces do not overrule it: on Kl.off at relaxation 0.5 the
// surfaces at both plateaus' landmarks are 1 4 1, and the runner-up 1 4 1
// is wrong.
// `weights_at(landmarks, radius)` gives the weights of those landmarks.
template <class Metric, class WeightsAt>
Surface_choice choose_surface(const Metric& metric, const CGAL::Witness_complex::Multiscale_result& r, bool weighted_only,
                              const WeightsAt& weights_at)
{
  const auto at = [&](const CGAL::Witness_complex::Betti_plateau& p) {
    return plateau_surface(metric, r.landmarks, plateau_scales(r, p), p.betti_numbers, weighted_only,
                           [&](const std::vector<std::size_t>& landmarks) -> const std::vector<double>& {
                             return weights_at(landmarks, p.radius_to);
                           });
  };
  Surface_choice c;
  c.surface = at(r.plateau);
  if(c.surface.found || r.plateau.closed_manifold_betti || !r.runner_up.found || !r.runner_up.closed_manifold_betti ||
     !surface_possible(r.runner_up))
    return c;
  for(const Tried_surface& t : c.surface.tried)
    if(t.checks.is_manifold() && !t.checks.has_boundary() && t.checks.betti_numbers == r.runner_up.betti_numbers) {
      Plateau_surface other = at(r.runner_up);
      if(!other.found || other.tried.back().checks.has_boundary()) return c;
      c.surface = std::move(other);
      c.runner_up_taken = true;
      return c;
    }
  return c;
}

// The warning when the runner-up is taken; `longest` is the plateau left.
inline std::string runner_up_taken_warning(const CGAL::Witness_complex::Betti_plateau& longest,
                                           const CGAL::Witness_complex::Betti_plateau& taken)
{
  namespace WC = CGAL::Witness_complex;
  return "the longest plateau, " + WC::internal::betti_text(longest.betti_numbers) + " (landmarks " +
         std::to_string(longest.landmarks_from) + " to " + std::to_string(longest.landmarks_to) +
         "), is no closed surface's and has no surface with its Betti numbers: the surface at its landmarks is a closed 2-manifold with the runner-up's " +
         WC::internal::betti_text(taken.betti_numbers) + ", and so is the one at the runner-up's landmarks (" +
         std::to_string(taken.landmarks_from) + " to " + std::to_string(taken.landmarks_to) + "), taken as the plateau";
}

inline nlohmann::json plateau_surface_json(const Plateau_surface& p)
{
  const Tried_surface& s = p.tried.back();
  nlohmann::json tried = nlohmann::json::array();
  for(const Tried_surface& t : p.tried)
    tried.push_back({{"weighted", t.weighted}, {"landmarks", t.landmarks}, {"betti_numbers_z2", t.checks.betti_numbers},
                     {"is_manifold", t.checks.is_manifold()}});
  return {{"weighted", s.weighted}, {"f_vector", s.surface.complex.f_vector()}, {"betti_numbers_z2", s.checks.betti_numbers},
          {"is_manifold", s.checks.is_manifold()}, {"has_boundary", s.checks.has_boundary()},
          {"boundary_betti_numbers_z2", s.checks.boundary_betti_numbers}, {"candidates", s.surface.candidates},
          {"refused", s.surface.refused}, {"unused_landmarks", s.surface.unused_landmarks}, {"is_the_output", p.found},
          {"tried", tried}};
}

// "1 2 1 (a manifold)".
inline std::string surface_betti_text(const Tried_surface& t)
{
  return CGAL::Witness_complex::internal::betti_text(t.checks.betti_numbers) +
         (t.checks.is_manifold() ? " (a manifold)" : " (not a manifold)");
}

// The warning when no surface tried is handed out.
// `given`: what is done with the complex ("handed out", "shown").
inline std::string plateau_surface_warning(const Plateau_surface& p, const std::vector<std::size_t>& plateau_betti,
                                           const std::string& given = "handed out")
{
  const std::string tail = ", not the plateau's " + CGAL::Witness_complex::internal::betti_text(plateau_betti) +
                           ": the complex " + given + " is the plateau's";
  if(p.tried.size() == 1)
    return std::string("the surface extracted from the ") + (p.tried[0].weighted ? "weighted " : "") +
           "witness filtration at the plateau's landmarks has the Betti numbers " + surface_betti_text(p.tried[0]) + tail;
  std::string each;
  for(const Tried_surface& t : p.tried)
    each += (each.empty() ? "" : ", ") + surface_betti_text(t) + " at " + std::to_string(t.landmarks) + " landmarks" +
            (t.weighted ? " with weights" : "");
  return "the surfaces extracted from the witness filtration at the plateau's steps (and with sliver-removing weights) "
         "have the Betti numbers " + each + tail;
}

// How the witness complex closes holes (closed_over_holes_warning()).
inline const std::string witness_closed_holes =
    "holes narrower than the landmarks' spacing may have been closed (a denser sample may resolve them)";

} // namespace manifold_tools

#endif // MANIFOLD_TOOLS_PLATEAU_SURFACE_H
