// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_BETTI_PLATEAU_H
#define CGAL_WITNESS_COMPLEX_BETTI_PLATEAU_H

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef
One recorded step of the multi-scale reconstruction.
*/
struct Scale_step
{
  /// Landmarks so far.
  std::size_t landmarks = 0;
  /// Insertion radius of the last landmark: every point is within it of the
  /// landmarks before it (the scale of the step).
  double radius = 0;
  /// Simplices of the witness complex.
  std::size_t simplices = 0;
  /// Its Z/2 Betti numbers in dimensions 0 to `max_dimension - 1` (the
  /// simplices of the top dimension are there to fill the cycles below).
  std::vector<std::size_t> betti_numbers;
  /// How much of the complex is a cone over its most connected vertex `a`:
  /// the share of its simplices of dimension below `max_dimension`, `a`
  /// not among their vertices, whose join with `a` is in the complex. Near 1
  /// while the landmarks are too few to sample the manifold (the complex is
  /// then contractible whatever the data); it falls like 1 / `landmarks`
  /// once they sample a manifold.
  double cone_fraction = 0;
};

/*!
\ingroup PkgWitnessComplexRef
How `longest_plateau()` and `finest_plateau()` choose.
*/
struct Plateau_rule
{
  /// Only the runs whose Betti numbers can be those of a closed manifold
  /// (`closed_manifold_betti_numbers()`) are taken, unless there is none.
  bool closed_manifold = false;
  /// The steps whose `Scale_step::cone_fraction` is at least this are
  /// coarse: on no plateau (unless `coarse_steps_needed()`). 1 or more keeps
  /// every step but the cones themselves.
  double coarse_cone_fraction = 0.5;
  /// The plateau is the finest of the runs at least this share of the
  /// longest run's length (and at least `min_finest_length` long), not the
  /// longest: the coarser plateaus hold the homology of the manifold's
  /// offsets (a thin tube's solid torus, a sphere whose holes are closed),
  /// the finest steady one that of the manifold. 1 takes the longest.
  double finest_fraction = 0.4;
  /// A run shorter than this (a scale change under 22%) is never taken for
  /// being finer (see `finest_fraction`).
  double min_finest_length = 0.2;
};

/*!
\ingroup PkgWitnessComplexRef
A run of recorded steps with the same Betti numbers, measured in scale:
`log(radius_from / radius_to)`.
*/
struct Betti_plateau
{
  /// Betti numbers on the plateau.
  std::vector<std::size_t> betti_numbers;
  /// First recorded step of the plateau (an index into `Multiscale_result::steps`).
  std::size_t first_step = 0;
  /// Last recorded step of the plateau.
  std::size_t last_step = 0;
  /// Landmarks at its first step.
  std::size_t landmarks_from = 0;
  /// Landmarks at its last step.
  std::size_t landmarks_to = 0;
  /// Insertion radius at its first step.
  double radius_from = 0;
  /// Insertion radius at its last step.
  double radius_to = 0;
  /// `log(radius_from / radius_to)`; 0 for an empty plateau (no run found).
  double length = 0;
  /// Whether its Betti numbers can be those of a closed manifold (see `closed_manifold_betti_numbers()`).
  bool closed_manifold_betti = false;
  /// Whether it is a run of the steps (false: no run was found).
  bool found = false;
};

/*!
\ingroup PkgWitnessComplexRef
Whether `b` (the Z/2 Betti numbers in dimensions 0 to `k`) can be those of a
closed `k`-manifold: at least one component, and Z/2 Poincare duality,
`b_i = b_(k-i)` (every closed manifold, orientable or not, satisfies it over
Z/2; so a closed `k`-manifold has `b_k = b_0`).
*/
inline bool closed_manifold_betti_numbers(const std::vector<std::size_t>& b)
{
  if(b.empty() || b[0] == 0) return false;
  for(std::size_t i = 0; i < b.size(); ++i)
    if(b[i] != b[b.size() - 1 - i]) return false;
  return true;
}

/*!
\ingroup PkgWitnessComplexRef
Whether `step` is coarse for `rule`: a complex that is nearly a cone.
*/
inline bool coarse_step(const Scale_step& step, const Plateau_rule& rule)
{
  return step.cone_fraction >= rule.coarse_cone_fraction;
}

namespace internal {

// The first step a plateau may hold: the first of finite radius (the first
// of all when there is none: one landmark, a plateau of length 0).
inline std::size_t first_plateau_step(const std::vector<Scale_step>& steps)
{
  std::size_t first = 0;
  while(first < steps.size() && !std::isfinite(steps[first].radius)) ++first;
  return first == steps.size() ? 0 : first;
}

} // namespace internal

/*!
\ingroup PkgWitnessComplexRef
Whether the plateaus of `steps` may hold coarse steps: when no two
consecutive steps that are not coarse have the same Betti numbers at
different radii (the fine steps hold no plateau of positive length, as
when every step is coarse).
*/
inline bool coarse_steps_needed(const std::vector<Scale_step>& steps, const Plateau_rule& rule = Plateau_rule())
{
  for(std::size_t i = internal::first_plateau_step(steps); i + 1 < steps.size(); ++i)
    if(!coarse_step(steps[i], rule) && !coarse_step(steps[i + 1], rule) &&
       steps[i].betti_numbers == steps[i + 1].betti_numbers && steps[i].radius > steps[i + 1].radius)
      return false;
  return true;
}

namespace internal {

// The runs of `steps` for `rule`, by increasing number of landmarks, their
// Betti numbers other than `other_than` when given. Runs are made of
// consecutive steps, of finite radius (but for a single step), that are not
// coarse (unless `coarse_steps_needed()`); with `rule.closed_manifold`, only
// those whose Betti numbers can be a closed manifold's, when there is one.
inline std::vector<Betti_plateau> runs(const std::vector<Scale_step>& steps, const Plateau_rule& rule,
                                       const std::vector<std::size_t>* other_than)
{
  const std::size_t first = first_plateau_step(steps);
  const bool with_coarse = coarse_steps_needed(steps, rule);
  auto usable = [&](std::size_t i) {
    return (with_coarse || !coarse_step(steps[i], rule)) &&
           (other_than == nullptr || steps[i].betti_numbers != *other_than);
  };
  bool any_closed = false;
  if(rule.closed_manifold)
    for(std::size_t i = first; i < steps.size() && !any_closed; ++i)
      any_closed = usable(i) && closed_manifold_betti_numbers(steps[i].betti_numbers);
  std::vector<Betti_plateau> result;
  std::size_t i = first;
  while(i < steps.size()) {
    if(!usable(i)) { ++i; continue; }
    std::size_t j = i;
    while(j + 1 < steps.size() && usable(j + 1) && steps[j + 1].betti_numbers == steps[i].betti_numbers) ++j;
    Betti_plateau run;
    run.closed_manifold_betti = closed_manifold_betti_numbers(steps[i].betti_numbers);
    if(run.closed_manifold_betti || !any_closed) {
      run.betti_numbers = steps[i].betti_numbers;
      run.first_step = i;
      run.last_step = j;
      run.landmarks_from = steps[i].landmarks;
      run.landmarks_to = steps[j].landmarks;
      run.radius_from = steps[i].radius;
      run.radius_to = steps[j].radius;
      run.length = j == i ? 0. : std::log(steps[i].radius / steps[j].radius);
      run.found = true;
      result.push_back(std::move(run));
    }
    i = j + 1;
  }
  return result;
}

// The longest of `runs` (the first of equal ones); not found when there is none.
inline Betti_plateau longest_of(const std::vector<Betti_plateau>& runs)
{
  Betti_plateau best;
  for(const Betti_plateau& run : runs)
    if(!best.found || run.length > best.length) best = run;
  return best;
}

} // namespace internal

/*!
\ingroup PkgWitnessComplexRef
The longest plateau of `steps`: the longest run of consecutive steps with
equal Betti numbers, in scale. The first step, of radius infinite, is
skipped, unless it is the only one (one landmark: a plateau of length 0).
Coarse steps (`coarse_step()`) break runs and are on none, unless the
other steps hold no plateau of positive length (`coarse_steps_needed()`).
With `rule.closed_manifold`, only the runs whose Betti numbers can be those
of a closed manifold (`closed_manifold_betti_numbers()`) are taken, unless
there is none.
*/
inline Betti_plateau longest_plateau(const std::vector<Scale_step>& steps, const Plateau_rule& rule = Plateau_rule())
{
  return internal::longest_of(internal::runs(steps, rule, nullptr));
}

/*!
\ingroup PkgWitnessComplexRef
The plateau the multi-scale reconstruction takes: of the runs of
`longest_plateau()`, the finest (the most landmarks) among those at least
`rule.finest_fraction` as long as the longest and at least
`rule.min_finest_length` long; the longest when none is. As landmarks are
added, the witness complexes go through the homology of the manifold's
offsets from the largest to the smallest radius: a thin tube is first a
solid torus (1 1 0), then a torus (1 2 1); a sphere with small holes is
first a sphere. The finest steady answer is the manifold's own; the coarser
one, often longer, is then the runner-up (`runner_up_plateau()`).
*/
inline Betti_plateau finest_plateau(const std::vector<Scale_step>& steps, const Plateau_rule& rule = Plateau_rule())
{
  const std::vector<Betti_plateau> runs = internal::runs(steps, rule, nullptr);
  const Betti_plateau longest = internal::longest_of(runs);
  Betti_plateau finest = longest;
  for(const Betti_plateau& run : runs)
    if(run.last_step > finest.last_step && run.length >= rule.finest_fraction * longest.length &&
       run.length >= rule.min_finest_length)
      finest = run;
  return finest;
}

/*!
\ingroup PkgWitnessComplexRef
The longest plateau of `steps` for `rule` whose Betti numbers differ from
those of `plateau`: the answer the steps hold second (its `found` is false
when there is none).
*/
inline Betti_plateau runner_up_plateau(const std::vector<Scale_step>& steps, const Betti_plateau& plateau,
                                       const Plateau_rule& rule = Plateau_rule())
{
  return internal::longest_of(internal::runs(steps, rule, &plateau.betti_numbers));
}

namespace internal {

inline std::string betti_text(const std::vector<std::size_t>& b)
{
  std::string t;
  for(std::size_t x : b) t += (t.empty() ? "" : " ") + std::to_string(x);
  return t;
}

inline std::string fixed(double x, int digits)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

inline std::string plateau_text(const Betti_plateau& p)
{
  return betti_text(p.betti_numbers) + " (landmarks " + std::to_string(p.landmarks_from) + " to " +
         std::to_string(p.landmarks_to) + ", length " + fixed(p.length, 2) + ")";
}

} // namespace internal

/*!
\ingroup PkgWitnessComplexRef
What a user should read before trusting `plateau`, found from the `steps`
of a reconstruction of dimension `max_dimension`, its `runner_up` and
`rule`: plain sentences with numbers, none when nothing is doubtful. They
say when the plateau is made of coarse steps (`coarse_steps_needed()`);
when the runner-up is at least 40% as long (a second answer of some
weight); when the plateau ends with fewer than `5 * max_dimension`
landmarks or is shorter than 0.3 (its scale changes by less than 35%); and
when it runs to the last step with fewer landmarks than the `points`.
*/
inline std::vector<std::string> plateau_warnings(const std::vector<Scale_step>& steps, const Betti_plateau& plateau,
                                                 const Betti_plateau& runner_up, int max_dimension, std::size_t points,
                                                 const Plateau_rule& rule = Plateau_rule())
{
  std::vector<std::string> w;
  if(!plateau.found || steps.size() < 2) return w;
  if(coarse_step(steps[plateau.first_step], rule))
    w.push_back("the plateau's complexes are nearly cones over one landmark (cone fraction at least " +
                internal::fixed(rule.coarse_cone_fraction, 2) +
                "), and the finer steps hold no plateau: the landmarks are too few to sample the manifold (allow more, or give a denser sample)");
  if(runner_up.found && runner_up.length >= 0.4 * plateau.length && plateau.length > 0) {
    if(runner_up.length <= plateau.length)
      w.push_back("two plateaus with different Betti numbers, the second " +
                  std::to_string(int(std::lround(100 * runner_up.length / plateau.length))) +
                  "% as long as the first: " + internal::plateau_text(plateau) + " and " + internal::plateau_text(runner_up));
    else
      w.push_back("two plateaus with different Betti numbers, the finer taken, " +
                  std::to_string(int(std::lround(100 * plateau.length / runner_up.length))) +
                  "% as long as the coarser: " + internal::plateau_text(plateau) + " and " + internal::plateau_text(runner_up));
  }
  if(plateau.landmarks_to < 5 * std::size_t(max_dimension))
    w.push_back("the plateau holds " + std::to_string(plateau.landmarks_to) + " landmarks only");
  if(plateau.length < 0.3)
    w.push_back("the plateau is short: its scale changes by a factor " + internal::fixed(std::exp(plateau.length), 2) +
                " only (length " + internal::fixed(plateau.length, 2) + ")");
  if(plateau.last_step + 1 == steps.size() && plateau.first_step + 1 < steps.size() && plateau.landmarks_to < points)
    w.push_back("the plateau runs to the last recorded step (" + std::to_string(plateau.landmarks_to) +
                " landmarks): more landmarks could lengthen it or end it");
  return w;
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_BETTI_PLATEAU_H
