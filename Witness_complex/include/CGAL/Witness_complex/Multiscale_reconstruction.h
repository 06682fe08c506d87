// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_WITNESS_COMPLEX_MULTISCALE_RECONSTRUCTION_H
#define CGAL_WITNESS_COMPLEX_MULTISCALE_RECONSTRUCTION_H

#include <CGAL/Witness_complex/Multiscale_result.h>
#include <CGAL/Witness_complex/Named_parameters.h>
#include <CGAL/Witness_complex/Multiscale_witness_reconstruction.h>

#include <CGAL/tags.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace CGAL {
namespace Witness_complex {

/*!
\ingroup PkgWitnessComplexRef

The multi-scale reconstruction of Guibas and Oudot, run to `max_landmarks`
landmarks (`Multiscale_witness_reconstruction` runs it step by step): landmarks are inserted
one at a time by furthest-point sampling (from point 0), the witness complex
(`witness_complex_kind`) of dimension `max_dimension` is kept up to date, and its
Z/2 Betti numbers in dimensions 0 to `max_dimension - 1` are recorded (see
`growth`). At a step of insertion radius `r` the
relaxation is `relaxation * r`: on surfaces and above, the weak
witness complex keeps holes that a relaxation of a tenth of the scale fills.

The update is local: each simplex keeps the count of its witnesses; only
the witnesses whose nearest landmarks changed are looked at again, and of
what they give only the new simplices are looked up; as the relaxation
shrinks, each witness drops what it gave with a larger value (a scan of the
largest value each witness gives). Up to `few_landmarks` landmarks,
where most witnesses' lists change at every insertion, a step's complex is
found from scratch instead, from one pass over the witnesses; the counts
start after these steps. Euclidean witnesses are renumbered inside
along a Hilbert curve for memory locality; results keep the input's
numbering. Each step after the first `few_landmarks` finds its
complex and Betti numbers from the simplices counted now, through stored
facet indices. The
plateau is the finest of the long runs of equal Betti numbers in scale
(`finest_plateau()`), the steps whose complex is nearly a cone
(`Scale_step::cone_fraction`, the coarse scales where the landmarks do not
sample the manifold yet) left out; its complex, kept from its last step, is
the reconstruction. The result also holds the runner-up plateau and the
warnings a user should read (`plateau_warnings()`).
With `CGAL::Parallel_tag` (TBB), the witnesses redone at a step find what
they give in parallel, in chunks of 256, and so do the witnesses the
shrinking relaxation scans; the counts then take the changes in witness
order, so the result is the sequential one. A counted step's Betti numbers
are found beside the next insertions (which do not touch the counts). The
steps found from scratch share their pass over the witnesses by chunks of
1024.
\tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or `CGAL::Parallel_tag`.
\tparam Metric a model of `WitnessComplexTraits` (its distances are evaluated in one thread).

\cgalNamedParamsBegin
  \cgalParamNBegin{witness_complex_kind}
    \cgalParamDescription{the complex followed}
    \cgalParamType{`Multiscale_complex`}
    \cgalParamDefault{`Multiscale_complex::weak`}
  \cgalParamNEnd
  \cgalParamNBegin{relaxation}
    \cgalParamDescription{`rho`: at a step of insertion radius `r`, the relaxation on distances is `rho r`;
      negative: `default_relaxation()`}
    \cgalParamType{`double`}
    \cgalParamDefault{-1}
  \cgalParamNEnd
  \cgalParamNBegin{growth}
    \cgalParamDescription{0 records the Betti numbers after every insertion, `g > 0` each time the number of
      landmarks has grown by the factor `1 + g` (and at the last insertion)}
    \cgalParamType{`double`}
    \cgalParamDefault{0}
  \cgalParamNEnd
  \cgalParamNBegin{lazy_nu}
    \cgalParamDescription{`nu` of the lazy witness complex}
    \cgalParamType{`int`: 0, 1 or 2}
    \cgalParamDefault{2}
  \cgalParamNEnd
  \cgalParamNBegin{closed_manifold}
    \cgalParamDescription{the manifold is closed: the plateau is chosen among the runs whose Betti numbers can be
      those of a closed `(max_dimension - 1)`-manifold (`finest_plateau()`)}
    \cgalParamType{`bool`}
    \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{coarse_cone_fraction}
    \cgalParamDescription{steps whose complex is at least this much a cone (`Scale_step::cone_fraction`) are
      coarse: the landmarks do not sample the manifold yet, and no plateau holds them (`Plateau_rule`)}
    \cgalParamType{`double`}
    \cgalParamDefault{0.5}
  \cgalParamNEnd
  \cgalParamNBegin{finest_plateau_fraction}
    \cgalParamDescription{the plateau is the finest run at least this share of the longest run's length
      (`finest_plateau()`): the coarser runs hold the homology of the manifold's offsets; 1 takes the longest}
    \cgalParamType{`double` in `(0, 1]`}
    \cgalParamDefault{0.4}
  \cgalParamNEnd
  \cgalParamNBegin{few_landmarks}
    \cgalParamDescription{up to this many landmarks, each recorded step's weak or strong complex is found from
      scratch in one pass over the witnesses, which costs less while most witnesses' lists change at every
      insertion; the results do not depend on it; 0 updates the counts from the first landmark; the lazy
      complex always updates them}
    \cgalParamType{`std::size_t`, at most 20}
    \cgalParamDefault{16}
  \cgalParamNEnd
  \cgalParamNBegin{landmark_candidates}
    \cgalParamDescription{only the first `n` points may be landmarks: when a later point `i` is the farthest from
      the landmarks, its source `i mod n` is inserted (the points `tangent_plane_witnesses()` adds after a
      sample's), or the farthest of the first `n` when that one is a landmark already; a step's scale stays the
      farthest point's distance}
    \cgalParamType{`std::size_t`, at least 1}
    \cgalParamDefault{all the points}
  \cgalParamNEnd
  \cgalParamNBegin{callback}
    \cgalParamDescription{called with the progress of the phase `"landmarks"` (landmarks inserted, out of
      `max_landmarks`) about a hundred times; returning `false` stops the reconstruction, the steps so far kept
      (`Multiscale_result::stopped`)}
    \cgalParamType{`Simplicial_complex_d::Progress_callback`}
    \cgalParamDefault{none}
  \cgalParamNEnd
  \cgalParamNBegin{step_callback}
    \cgalParamDescription{called at each recorded step with the step and its complex}
    \cgalParamType{`std::function<void(const Scale_step&, const Simplicial_complex_d::Abstract_simplicial_complex&)>`}
    \cgalParamDefault{none}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws std::invalid_argument when `max_dimension` is not in [1, 28], a setting is out of range (`few_landmarks` goes up to 20), there
are no points, or all points are at distance 0 from each other.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class Metric,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Multiscale_result multiscale_witness_reconstruction(const Metric& metric, std::size_t max_landmarks, int max_dimension,
                                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  Multiscale_witness_reconstruction<Metric, ConcurrencyTag> reconstruction(metric, max_dimension, np);
  reconstruction.insert_landmarks(max_landmarks);
  return std::move(reconstruction).result();
}

/*!
\ingroup PkgWitnessComplexRef
The multi-scale reconstruction of a `k`-manifold with the tool's defaults:
`multiscale_witness_reconstruction(metric, max_landmarks, k + 1, np)`
(complexes up to dimension `k + 1`, whose simplices of that dimension fill
the `k`-cycles; Betti numbers of dimensions 0 to `k`). Its
`Simplicial_complex_d::skeleton(result.complex, k)` is `k`-dimensional.
\throws std::invalid_argument when `k` is not in [1, 27], and as `multiscale_witness_reconstruction()`.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class Metric,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Multiscale_result multiscale_reconstruction_of_manifold(const Metric& metric, int k, std::size_t max_landmarks = 1000,
                                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  if(k < 1 || k > 27) throw std::invalid_argument("the intrinsic dimension k must be in [1, 27], got " + std::to_string(k));
  return multiscale_witness_reconstruction<ConcurrencyTag>(metric, max_landmarks, k + 1, np);
}

} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_MULTISCALE_RECONSTRUCTION_H
