// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_TANGENTIAL_COMPLEX_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_TANGENTIAL_COMPLEX_H

#include <CGAL/Tangential_complex_reconstruction/Named_parameters.h>
#include <CGAL/Simplicial_complex_d/internal/Cgal_callback_check.h>
#include <CGAL/Tangential_complex_reconstruction/Statistics.h>
#include <CGAL/Tangential_complex_reconstruction/Inconsistency_removal_strategy.h>
#include <CGAL/Tangential_complex_reconstruction/Reconstruction_quality.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Inconsistent_configurations.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Consistent_part_extraction.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Reconstruction_warnings.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Removal_types.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_consistency.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_set.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_set_construction.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Tangential_input.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/Progress.h>

#include <CGAL/Epick_d.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {

/*!
\ingroup PkgTangentialComplexReconstructionRef

The tangential Delaunay complex of Boissonnat and Ghosh of a point cloud
sampled from a `k`-manifold of R^D.

For every point `p`, the tangent space `T_p` is estimated by local principal
component analysis (or given), the neighbors of `p` are projected onto `T_p`
with weights that make the `k`-dimensional regular triangulation of the
projections the restriction to `T_p` of the Voronoi diagram of R^D, and the
star of `p` in that triangulation is kept. No D-dimensional triangulation is
built: the cost is linear in D. Each bounded star is certified against all
points: its neighborhood grows until no point outside it can change the
star. A star that stays unbounded (a point on the boundary of the sample)
grows to all points; such stars are counted in `Statistics::incomplete_stars`.

The tangential complex is the union of the stars; a simplex is inconsistent
when it is in the star of some of its vertices but not of all.

\tparam Traits a model of `TangentialComplexInputTraits`, such as
`CGAL::Epick_d<CGAL::Dynamic_dimension_tag>`; its points are the input.
\tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (needs
TBB); both give the same result.
*/
template <class Traits = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>, class ConcurrencyTag = CGAL::Sequential_tag>
class Tangential_complex
{
public:
  /// The traits.
  using Geom_traits = Traits;
  /// Input point type.
  using Point_d = typename Traits::Point_d;
  /// A simplex as its sorted vertex ids (indices of the input points).
  using Simplex = std::vector<Simplicial_complex_d::Vertex_id>;
  /// The default reach of a star, in units of the local spacing (see the named parameter `star_reach`).
  static constexpr double default_reach_factor = 5.;

  /*!
  Takes the points of `points` and the intrinsic dimension `k`.

  \tparam PointRange a model of `ConstRange`; its value type is `Point_d` unless a `point_map` is given.

  \cgalNamedParamsBegin
    \cgalParamNBegin{point_map}
      \cgalParamDescription{the point of each element of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` from the value type of `PointRange` to `Point_d`}
      \cgalParamDefault{`CGAL::Identity_property_map<Point_d>`}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_neighbors_for_pca}
      \cgalParamDescription{neighbors whose principal components give each tangent space}
      \cgalParamType{`std::size_t`}
      \cgalParamDefault{10 for `k = 1`, 25 for `k = 2`, 100 above (at most the number of points minus 1)}
    \cgalParamNEnd
    \cgalParamNBegin{tangent_space_map}
      \cgalParamDescription{the tangent spaces, given instead of estimated: a property map from the point
        index (`std::size_t`) to a range of `k` vectors of type `Traits::Vector_d` that span the tangent space}
      \cgalParamType{a model of `ReadablePropertyMap`}
      \cgalParamDefault{estimated by PCA}
    \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{progress report and cancellation}
      \cgalParamType{`Simplicial_complex_d::Progress_callback`}
      \cgalParamDefault{none}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  The theory wants a sparse sample: to thin the points first, give the
  constructor `Simplicial_complex_d::subset_of(points,
  Simplicial_complex_d::epsilon_net(points, radius))`, whose point `i` is
  input point `epsilon_net(points, radius)[i]`, and measure the complex
  against all of them with `quality(points)`.

  \throws std::invalid_argument when `k < 1`, `k >= D`, there are fewer than
  `k + 2` points, points have different dimensions, coordinates that are not
  finite or so large that squared distances overflow
  (`Simplicial_complex_d::check_coordinates_for_squared_distances()`), the
  points lie in an affine subspace of dimension smaller than `k` (all
  identical, or collinear for `k = 2`), or the given tangent spaces do not
  span `k` dimensions.
  */
  template <class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
  Tangential_complex(const PointRange& points, int k, const NamedParameters& np = CGAL::parameters::default_values())
    : Tangential_complex(internal::to_cloud<Traits>(points, CGAL::parameters::choose_parameter(
                                                             CGAL::parameters::get_parameter(np, CGAL::internal_np::point_map),
                                                             CGAL::Identity_property_map<Point_d>())),
                         k, np)
  {}

  /// Takes the points of a `Simplicial_complex_d::Point_cloud_d`; as the constructor above.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  Tangential_complex(Simplicial_complex_d::Point_cloud_d points, int k,
                     const NamedParameters& np = CGAL::parameters::default_values())
    : k_(k)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    internal::check_tangential_input(points, k);
    set_.k = k;
    set_.points = std::move(points);
    const std::size_t n = set_.size();
    std::size_t default_pca = k == 1 ? 10 : k == 2 ? 25 : 100;
    pca_neighbors_ = choose_parameter(get_parameter(np, internal_np::number_of_neighbors_for_pca), default_pca);
    if(pca_neighbors_ < std::size_t(k))
      throw std::invalid_argument("number_of_neighbors_for_pca must be at least k = " + std::to_string(k));
    static_assert(!Simplicial_complex_d::internal::has_cgal_callback<NamedParameters>(),
                  "CGAL::parameters::callback takes a bool(double): use Tangential_complex_reconstruction::parameters::callback");
    callback_ = choose_parameter(get_parameter(np, internal_np::progress_callback), Simplicial_complex_d::Progress_callback());
    read_tangent_spaces(get_parameter(np, internal_np::tangent_space_map));
    set_.reach_factor = choose_parameter(get_parameter(np, internal_np::star_reach), default_reach_factor);
    if(!(set_.reach_factor > 0))
      throw std::invalid_argument("star_reach must be positive, got " + std::to_string(set_.reach_factor));
    pca_neighbors_ = (std::min)(pca_neighbors_, n - 1);
    // Neighbors a star starts from.
    set_.initial_neighbors = (std::min)(set_.size() - 1, std::size_t(k == 1 ? 6 : k == 2 ? 10 : k == 3 ? 36 : 12 * k));
  }

  /// Intrinsic dimension `k`.
  int intrinsic_dimension() const { return k_; }
  /// Ambient dimension D.
  std::size_t ambient_dimension() const { return set_.dimension(); }
  /// Number of points.
  std::size_t number_of_points() const { return set_.size(); }
  /// The points: the input, or its moved copy after `remove_inconsistencies()` with
  /// `Inconsistency_removal_strategy::perturb_positions`.
  const Simplicial_complex_d::Point_cloud_d& points() const { return set_.points; }

  /*!
  Computes the tangent spaces (unless given), the stars and their
  inconsistencies. On cancellation by the callback it throws
  `Simplicial_complex_d::Cancelled` and leaves the object as it was.
  \throws std::invalid_argument when two points are identical, or so close
  that their squared distance underflows to 0.
  */
  void compute_tangential_complex()
  {
    internal::Star_set set;
    set.k = k_;
    set.initial_neighbors = set_.initial_neighbors;
    set.reach_factor = set_.reach_factor;
    // The stars start again from the input positions, and from the given
    // tangent spaces: both lent to the new set, given back on cancellation.
    Simplicial_complex_d::Point_cloud_d& input = set_.original_points.empty() ? set_.points : set_.original_points;
    auto lend = [&] {
      std::swap(set.points, input);
      if(tangent_spaces_given_) std::swap(set.bases, set_.bases);
    };
    lend();
    Statistics statistics;
    try {
      if(!tangent_spaces_given_) set.bases.assign(set.size() * set.dimension() * std::size_t(k_), 0.);
      internal::compute_stars<ConcurrencyTag>(set, tangent_spaces_given_ ? 0 : pca_neighbors_, callback_, statistics);
    } catch(...) {
      lend();  // gives back
      throw;
    }
    set_ = std::move(set);
    statistics_ = statistics;
    computed_ = true;
    update_warnings();
  }

  /*!
  Removes the inconsistencies between the stars, round after round, until
  none is left or the time limit is reached; the strategies are described
  with `Inconsistency_removal_strategy`. The result is deterministic for a
  given seed and number of rounds, and the same with either concurrency tag.

  \cgalNamedParamsBegin
    \cgalParamNBegin{inconsistency_removal_strategy}
      \cgalParamDescription{how the stars are made to agree}
      \cgalParamType{`Inconsistency_removal_strategy`}
      \cgalParamDefault{`Inconsistency_removal_strategy::automatic`}
    \cgalParamNEnd
    \cgalParamNBegin{max_relative_weight}
      \cgalParamDescription{omega_0: squared weights at most `omega_0^2 l_p^2`, moves at most `omega_0 l_p`,
        with `l_p` the distance from `p` to its nearest neighbor}
      \cgalParamType{`double` in (0, 0.5)}
      \cgalParamDefault{0.45}
    \cgalParamNEnd
    \cgalParamNBegin{random_seed}
      \cgalParamDescription{seed of the random weights and moves}
      \cgalParamType{`unsigned int`}
      \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_running_time}
      \cgalParamDescription{time limit in seconds of the removal and its repair, 0 for none. The rounds
        of weights and moves stop at four fifths of it (no round starts when one as long as the last would
        end after that, and a round the deadline catches is undone: `Statistics::removal_round_undone`),
        the last repair at the limit itself; each phase polls the clock at every star or region, so the
        removal ends soon after the limit whatever the size of a round. The result then depends on the
        speed of the machine: use `number_of_iterations` for reproducible runs}
      \cgalParamType{`double`}
      \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_iterations}
      \cgalParamDescription{largest number of rounds}
      \cgalParamType{`std::size_t`}
      \cgalParamDefault{1000}
    \cgalParamNEnd
    \cgalParamNBegin{repair_inconsistencies}
      \cgalParamDescription{whether the regions that weights and moves leave inconsistent are repaired: cut
        out and filled with simplices the stars proposed, or new ones on their vertices, so that the stars
        of their points are their stars in a combinatorial manifold; the stars of all other points are kept}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{progress (inconsistent simplices removed) and cancellation}
      \cgalParamType{`Simplicial_complex_d::Progress_callback`}
      \cgalParamDefault{the one given to the constructor}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns whether no inconsistency is left.
  \pre `is_computed()`.
  \throws std::invalid_argument when `max_relative_weight` is not in (0, 0.5).
  \throws Simplicial_complex_d::Cancelled on cancellation; the object is then as before the call.
  */
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  bool remove_inconsistencies(const NamedParameters& np = CGAL::parameters::default_values())
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    CGAL_precondition(computed_);
    static_assert(!Simplicial_complex_d::internal::has_cgal_callback<NamedParameters>(),
                  "CGAL::parameters::callback takes a bool(double): use Tangential_complex_reconstruction::parameters::callback");
    internal::Removal_settings settings;
    settings.strategy = choose_parameter(get_parameter(np, internal_np::inconsistency_removal_strategy),
                                         Inconsistency_removal_strategy::automatic);
    settings.omega = choose_parameter(get_parameter(np, internal_np::max_relative_weight), 0.45);
    settings.seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
    settings.time_limit_seconds = choose_parameter(get_parameter(np, CGAL::internal_np::maximum_running_time), 0.);
    settings.max_rounds = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), std::size_t(1000));
    settings.repair = choose_parameter(get_parameter(np, internal_np::repair_inconsistencies), true);
    settings.closed_manifold = choose_parameter(get_parameter(np, internal_np::closed_manifold), false);
    if(!(settings.omega > 0 && settings.omega < 0.5))
      throw std::invalid_argument("max_relative_weight must be in (0, 0.5), got " + std::to_string(settings.omega));
    const Simplicial_complex_d::Progress_callback callback =
      choose_parameter(get_parameter(np, internal_np::progress_callback), callback_);
    // Progress: the inconsistent simplices removed (the fewest left so far).
    Simplicial_complex_d::internal::Progress_reporter progress(callback, "inconsistencies",
                                                               set_.number_of_inconsistent_simplices());
    // The last report, which may still cancel, comes before the copy replaces the set.
    const internal::Removal_outcome outcome = internal::on_copy_for_removal(set_, [&](internal::Star_set& work) {
      internal::Removal_outcome o = internal::remove_inconsistencies_of<ConcurrencyTag>(work, settings, progress);
      progress.finish();
      return o;
    });
    internal::add_to_statistics(outcome, statistics_);
    update_warnings();
    return set_.inconsistent.empty();
  }

  /// The squared weight of point `i` (0 unless set by `remove_inconsistencies()`). \pre `is_computed()`.
  double squared_weight(std::size_t i) const
  {
    CGAL_precondition(computed_ && i < set_.size());
    return set_.squared_weights[i];
  }

  /// Whether `compute_tangential_complex()` has completed.
  bool is_computed() const { return computed_; }

  /// The `k`-simplices of the star of point `i`, sorted. \pre `is_computed()`.
  std::vector<Simplex> star(std::size_t i) const
  {
    CGAL_precondition(computed_ && i < set_.size());
    return unflatten(set_.star(i));
  }

  /// Number of inconsistent `k`-simplices. \pre `is_computed()`.
  std::size_t number_of_inconsistent_simplices() const
  {
    CGAL_precondition(computed_);
    return set_.number_of_inconsistent_simplices();
  }

  /// The inconsistent `k`-simplices, sorted. \pre `is_computed()`.
  std::vector<Simplex> inconsistent_simplices() const { return unflatten(set_.inconsistent_simplices()); }

  /// The tangent space at point `i`: a D x `k` matrix with orthonormal columns. \pre `is_computed()`.
  Eigen::Map<const Eigen::MatrixXd> tangent_space(std::size_t i) const
  {
    CGAL_precondition(computed_ && i < set_.size());
    return set_.basis(i);
  }

  /*!
  Writes the tangent space of every point `i` into `map`, as `put(map, i, vectors)` with `vectors` a
  `std::vector<Traits::Vector_d>` of the `k` orthonormal vectors that span it: what the named parameter
  `tangent_space_map` reads back (to give them to another tangential complex, or to save them).
  \tparam WritablePropertyMap a model of `WritablePropertyMap` from `std::size_t` to `std::vector<Traits::Vector_d>`.
  \pre `is_computed()`.
  */
  template <class WritablePropertyMap>
  void write_tangent_spaces(WritablePropertyMap map) const
  {
    CGAL_precondition(computed_);
    const Traits traits;
    auto vector = traits.construct_vector_d_object();
    std::vector<typename Traits::Vector_d> vectors;
    for(std::size_t i = 0; i < set_.size(); ++i) {
      vectors.clear();
      const Eigen::Map<const Eigen::MatrixXd> basis = set_.basis(i);
      for(int c = 0; c < k_; ++c) vectors.push_back(vector(basis.col(c).data(), basis.col(c).data() + basis.rows()));
      put(map, i, vectors);
    }
  }

  /// The tangential complex: the union of the stars, over the point indices. \pre `is_computed()`.
  Simplicial_complex_d::Abstract_simplicial_complex complex() const
  {
    CGAL_precondition(computed_);
    Simplicial_complex_d::Abstract_simplicial_complex c;
    const std::size_t w = set_.width();
    const std::vector<std::uint32_t> flat = internal::simplices_of_stars<ConcurrencyTag>(set_.stars, w, false);
    c.reserve(k_, flat.size() / w);
    for(const std::uint32_t* s : internal::Flat_simplices(flat, w)) c.insert(Simplicial_complex_d::Vertex_range(s, s + w));
    return c;
  }

  /// The part the stars agree on: without inconsistency, the whole complex less its long simplices and, for
  /// `k = 2`, those that span a hole's rim (holes they would span stay boundary; kept with `keep_long_simplices`);
  /// otherwise, not `complete`, a manifold with boundary without the simplices at the inconsistent ones' vertices
  /// and at the pinches left, and the regions cut out.
  Consistent_part consistent_part(bool keep_long_simplices = false) const
  {
    CGAL_precondition(computed_);
    const std::size_t w = set_.width();
    std::vector<std::uint32_t> all = internal::simplices_of_stars<ConcurrencyTag>(set_.stars, w, false);
    const std::vector<char> is_long = keep_long_simplices ? std::vector<char>() : internal::cut_simplex_flags(set_, all);
    return internal::consistent_part_of<ConcurrencyTag>(all, internal::distrusted_vertices(set_, all, is_long), w,
                                                        set_.original(), is_long);
  }

  /// Number of inconsistent configurations: the (k+1)-simplices, each an
  /// inconsistent simplex and the point whose cell the other star crosses
  /// instead (Boissonnat and Ghosh). \pre `is_computed()`.
  std::size_t number_of_inconsistent_configurations() const
  {
    CGAL_precondition(computed_);
    return internal::inconsistent_configurations(set_).size() / (set_.width() + 1);
  }

  /// Shape of the `k`-simplices of the complex and its distance to the
  /// points given, at their input position (before any move). \pre `is_computed()`.
  Reconstruction_quality quality() const { return quality(set_.original()); }

  /// Shape of the `k`-simplices of the complex and its distance to the
  /// points of `samples`, of the ambient dimension: for instance all the
  /// points that sparsification left out. \pre `is_computed()`.
  Reconstruction_quality quality(const Simplicial_complex_d::Point_cloud_d& samples) const
  {
    CGAL_precondition(computed_);
    if(samples.size() > 0 && samples.dimension() != set_.dimension())
      throw std::invalid_argument("the samples have dimension " + std::to_string(samples.dimension()) +
                                  ", the complex " + std::to_string(set_.dimension()));
    const std::size_t w = set_.width();
    const std::vector<std::uint32_t> flat = internal::simplices_of_stars<ConcurrencyTag>(set_.stars, w, false);
    return internal::flat_reconstruction_quality<ConcurrencyTag>(set_.points, flat, w, samples);
  }

  /// Timings and counts of the last computation.
  const Statistics& statistics() const { return statistics_; }

private:
  void read_tangent_spaces(CGAL::internal_np::Param_not_found) {}

  template <class TangentMap>
  void read_tangent_spaces(const TangentMap& map)
  {
    set_.bases = internal::read_tangent_spaces<Traits>(map, set_.size(), set_.dimension(), k_);
    tangent_spaces_given_ = true;
  }

  // Statistics::long_simplices and Statistics::warnings, from the present state.
  void update_warnings()
  {
    statistics_.long_simplices = internal::count_long_simplices(set_, Statistics::long_simplex_factor);
    internal::count_inconsistent_regions(set_.inconsistent, set_.width(), set_.size(), statistics_);
    statistics_.warnings =
      internal::reconstruction_warnings(statistics_, set_.number_of_inconsistent_simplices(), set_.size());
  }

  static std::vector<Simplex> unflatten(const internal::Flat_simplices& simplices)
  {
    std::vector<Simplex> out;
    for(const std::uint32_t* s : simplices) out.emplace_back(s, s + simplices.width());
    return out;
  }

  int k_;
  internal::Star_set set_;
  std::size_t pca_neighbors_ = 0;
  bool tangent_spaces_given_ = false;  // set_.bases are the given ones, not estimated
  Simplicial_complex_d::Progress_callback callback_;
  Statistics statistics_;
  bool computed_ = false;
};

} // namespace Tangential_complex_reconstruction
} // namespace CGAL

// The star pass and the removal of inconsistencies, unless compiled once
// (Explicit_instantiations.h): then only their declarations are seen.
#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED
#include <CGAL/Tangential_complex_reconstruction/internal/Inconsistency_removal.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_pass_impl.h>
#endif

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_TANGENTIAL_COMPLEX_H
