// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_TANGENTIAL_COMPLEX_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_TANGENTIAL_COMPLEX_H

#include <CGAL/Tangential_complex_reconstruction/Named_parameters.h>
#include <CGAL/Tangential_complex_reconstruction/Statistics.h>
#include <CGAL/Tangential_complex_reconstruction/Inconsistency_removal_strategy.h>
#include <CGAL/Tangential_complex_reconstruction/Reconstruction_quality.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Inconsistent_configurations.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Removal_types.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_pass.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Tangent_space_estimation.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Reconstruction_warnings.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_consistency.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/Coordinate_checks.h>
#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Simplicial_complex_d/Noise_estimate.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/Progress.h>
#include <CGAL/Simplicial_complex_d/Sparse_sample.h>
#include <CGAL/Simplicial_complex_d/internal/Affine_dimension.h>

#include <CGAL/Epick_d.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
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

\tparam Traits a model of `TangentialComplexTraits`, such as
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
  Takes the points of `points` (a range of `Point_d`) and the intrinsic dimension `k`.

  \cgalNamedParamsBegin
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
    \cgalParamNBegin{sparsification_radius}
      \cgalParamDescription{the points are first thinned to an epsilon-net of this radius
        (`Simplicial_complex_d::epsilon_net()`): the theory wants a sparse sample; 0 keeps all points}
      \cgalParamType{`double`}
      \cgalParamDefault{0}
    \cgalParamNEnd
  \cgalNamedParamsEnd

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
    : Tangential_complex(to_cloud(points), k, np)
  {}

  /// Takes the points of a `Simplicial_complex_d::Point_cloud_d`; as the constructor above.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  Tangential_complex(Simplicial_complex_d::Point_cloud_d points, int k,
                     const NamedParameters& np = CGAL::parameters::default_values())
    : points_(std::move(points)), k_(k)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    const std::size_t n = points_.size(), D = points_.dimension();
    if(n == 0) throw std::invalid_argument("no points");
    if(k < 1) throw std::invalid_argument("the intrinsic dimension must be at least 1, got " + std::to_string(k));
    if(std::size_t(k) >= D)
      throw std::invalid_argument("the intrinsic dimension k = " + std::to_string(k) +
                                  " must be smaller than the ambient dimension D = " + std::to_string(D));
    if(n < std::size_t(k) + 2)
      throw std::invalid_argument("a tangential complex of dimension " + std::to_string(k) + " needs at least " +
                                  std::to_string(k + 2) + " points, got " + std::to_string(n));
    if(n > std::size_t((std::numeric_limits<std::uint32_t>::max)()))
      throw std::invalid_argument("too many points for 32-bit vertex ids");
    Simplicial_complex_d::check_coordinates_for_squared_distances(points_);
    // Points in a flat thinner than k would be projected onto planes they do
    // not span, and rounding noise would make the stars.
    const std::size_t flat = Simplicial_complex_d::internal::affine_dimension(points_, std::size_t(k));
    if(flat == 0) throw std::invalid_argument("all " + std::to_string(n) + " points are identical: nothing to reconstruct");
    if(flat < std::size_t(k))
      throw std::invalid_argument(std::string(flat == 1 ? "the points are collinear: " : "") +
                                  "their affine span has dimension " + std::to_string(flat) +
                                  ", smaller than the intrinsic dimension k = " + std::to_string(k));
    std::size_t default_pca = k == 1 ? 10 : k == 2 ? 25 : 100;
    pca_neighbors_ = choose_parameter(get_parameter(np, internal_np::number_of_neighbors_for_pca), default_pca);
    if(pca_neighbors_ < std::size_t(k))
      throw std::invalid_argument("number_of_neighbors_for_pca must be at least k = " + std::to_string(k));
    pca_neighbors_ = (std::min)(pca_neighbors_, n - 1);
    static_assert(!internal_np::has_cgal_callback<NamedParameters>(),
                  "CGAL::parameters::callback takes a bool(double): use Tangential_complex_reconstruction::parameters::callback");
    callback_ = choose_parameter(get_parameter(np, internal_np::progress_callback), Simplicial_complex_d::Progress_callback());
    read_tangent_spaces(get_parameter(np, internal_np::tangent_space_map));
    input_size_ = n;
    reach_factor_ = choose_parameter(get_parameter(np, internal_np::star_reach), default_reach_factor);
    if(!(reach_factor_ > 0))
      throw std::invalid_argument("star_reach must be positive, got " + std::to_string(reach_factor_));
    const double radius = choose_parameter(get_parameter(np, internal_np::sparsification_radius), 0.);
    if(radius != 0) {
      if(!given_bases_.empty())
        throw std::invalid_argument("sparsification_radius and tangent_space_map cannot be combined");
      kept_ = Simplicial_complex_d::epsilon_net(points_, radius);
      if(kept_.size() < std::size_t(k) + 2)
        throw std::invalid_argument("the sparsification radius " + std::to_string(radius) + " keeps " +
                                    std::to_string(kept_.size()) + " points, fewer than k + 2");
      input_points_ = points_;
      points_ = Simplicial_complex_d::subset_of(input_points_, kept_);
      pca_neighbors_ = (std::min)(pca_neighbors_, points_.size() - 1);
    }
  }

  /// Number of input points (before sparsification).
  std::size_t number_of_input_points() const { return input_size_; }
  /// The index among the input points of point `i` (the same without sparsification).
  std::size_t input_index(std::size_t i) const { return kept_.empty() ? i : kept_[i]; }

  /// Intrinsic dimension `k`.
  int intrinsic_dimension() const { return k_; }
  /// Ambient dimension D.
  std::size_t ambient_dimension() const { return points_.dimension(); }
  /// Number of points.
  std::size_t number_of_points() const { return points_.size(); }
  /// The points: the input, or its moved copy after `remove_inconsistencies()` with
  /// `Inconsistency_removal_strategy::perturb_positions`.
  const Simplicial_complex_d::Point_cloud_d& points() const { return points_; }

  /*!
  Computes the tangent spaces (unless given), the stars and their
  inconsistencies. On cancellation by the callback it throws
  `Simplicial_complex_d::Cancelled` and leaves the object as it was.
  \throws std::invalid_argument when two points are identical, or so close
  that their squared distance underflows to 0.
  */
  void compute_tangential_complex()
  {
    using Clock = std::chrono::steady_clock;
    auto seconds = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
    Statistics statistics;
    auto t = Clock::now();
    Simplicial_complex_d::Neighbor_search_d search(points_);
    statistics.neighbor_search_dimension = search.projection_dimension();
    statistics.normal_spread = Simplicial_complex_d::estimate_normal_spread(points_, search, k_);

    std::vector<double> bases = given_bases_;
    if(bases.empty()) bases.assign(points_.size() * points_.dimension() * std::size_t(k_), 0.);
    std::vector<std::vector<std::uint32_t>> stars(points_.size());
    std::vector<double> max_squared_radius(points_.size()), nearest_squared_distance(points_.size());
    std::vector<double> squared_spacing(points_.size());
    std::vector<char> truncated(points_.size(), 0);
    star_pass(search, bases, stars, max_squared_radius, nearest_squared_distance, squared_spacing, truncated, statistics,
              seconds(t));

    t = Clock::now();
    std::vector<std::uint32_t> inconsistent = internal::inconsistent_simplices<ConcurrencyTag>(stars, std::size_t(k_) + 1);
    statistics.inconsistencies_seconds = seconds(t);

    bases_.swap(bases);
    stars_.swap(stars);
    inconsistent_.swap(inconsistent);
    max_squared_radius_.swap(max_squared_radius);
    nearest_squared_distance_.swap(nearest_squared_distance);
    truncated_.swap(truncated);
    squared_spacing_.swap(squared_spacing);
    squared_weights_.assign(points_.size(), 0.);
    if(!original_points_.empty()) points_ = original_points_;
    original_points_ = Simplicial_complex_d::Point_cloud_d();
    statistics.initial_inconsistent_simplices = inconsistent_.size() / (std::size_t(k_) + 1);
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
    static_assert(!internal_np::has_cgal_callback<NamedParameters>(),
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
    // Work on copies: cancellation leaves the object as it was. The original
    // positions are read only: those before the first moves are points_.
    Simplicial_complex_d::Point_cloud_d points = points_;
    const Simplicial_complex_d::Point_cloud_d& original = original_points_.empty() ? points_ : original_points_;
    std::vector<std::vector<std::uint32_t>> stars = stars_;
    std::vector<double> radius = max_squared_radius_, weights = squared_weights_;
    std::vector<char> truncated = truncated_;
    std::vector<std::uint32_t> inconsistent = inconsistent_;
    internal::Star_state state{points, original, bases_, stars, radius, truncated, weights, nearest_squared_distance_,
                               inconsistent, k_, initial_neighbors(), reach_factor_};
    // Progress: the inconsistent simplices removed (the fewest left so far).
    Simplicial_complex_d::internal::Progress_reporter progress(callback, "inconsistencies", inconsistent.size() / (std::size_t(k_) + 1));
    internal::Removal_outcome outcome = internal::remove_inconsistencies_of<ConcurrencyTag>(state, settings, progress);
    progress.finish();
    if(outcome.moved_points && original_points_.empty()) original_points_ = std::move(points_);
    points_ = std::move(points);
    stars_.swap(stars);
    max_squared_radius_.swap(radius);
    truncated_.swap(truncated);
    squared_weights_.swap(weights);
    inconsistent_.swap(inconsistent);
    statistics_.removal_rounds += outcome.rounds;
    statistics_.removal_changed_points += outcome.changed_points;
    statistics_.removal_recomputed_stars += outcome.recomputed_stars;
    statistics_.removal_time_limit_reached = outcome.time_limit_reached;
    statistics_.removal_round_undone = outcome.round_undone;
    statistics_.removal_seconds += outcome.seconds;
    statistics_.inconsistent_simplices_before_repair = outcome.inconsistent_before_repair;
    statistics_.repair_regions = outcome.repair.regions;
    statistics_.repaired_regions = outcome.repair.repaired_regions;
    statistics_.repair_added_simplices = outcome.repair.added_simplices;
    statistics_.repair_removed_simplices = outcome.repair.removed_simplices;
    statistics_.repair_boundary_regions = outcome.repair.boundary_regions;
    statistics_.repair_retriangulated_regions = outcome.repair.retriangulated_regions;
    statistics_.repair_reinserted_vertices = outcome.repair.reinserted_vertices;
    statistics_.repair_left_out_vertices = outcome.repair.left_out_vertices;
    statistics_.repair_refused_fillings = outcome.repair.refused_fillings;
    statistics_.repair_untried_regions = outcome.repair.untried_regions;
    statistics_.repair_seconds += outcome.repair_seconds;
    statistics_.trimmed_rim_simplices = outcome.rim.trimmed;
    statistics_.added_rim_simplices = outcome.rim.added;
    update_warnings();
    return inconsistent_.empty();
  }

  /// The squared weight of point `i` (0 unless set by `remove_inconsistencies()`). \pre `is_computed()`.
  double squared_weight(std::size_t i) const
  {
    CGAL_precondition(computed_ && i < squared_weights_.size());
    return squared_weights_[i];
  }

  /// Whether `compute_tangential_complex()` has completed.
  bool is_computed() const { return computed_; }

  /// The `k`-simplices of the star of point `i`, sorted. \pre `is_computed()`.
  std::vector<Simplex> star(std::size_t i) const
  {
    CGAL_precondition(computed_ && i < stars_.size());
    return unflatten(stars_[i]);
  }

  /// Number of inconsistent `k`-simplices. \pre `is_computed()`.
  std::size_t number_of_inconsistent_simplices() const
  {
    CGAL_precondition(computed_);
    return inconsistent_.size() / (std::size_t(k_) + 1);
  }

  /// The inconsistent `k`-simplices, sorted. \pre `is_computed()`.
  std::vector<Simplex> inconsistent_simplices() const { return unflatten(inconsistent_); }

  /// The tangent space at point `i`: a D x `k` matrix with orthonormal columns. \pre `is_computed()`.
  Eigen::Map<const Eigen::MatrixXd> tangent_space(std::size_t i) const
  {
    CGAL_precondition(computed_ && i < points_.size());
    const Eigen::Index D = Eigen::Index(points_.dimension());
    return Eigen::Map<const Eigen::MatrixXd>(bases_.data() + i * D * k_, D, k_);
  }

  /// The tangential complex: the union of the stars, over the point indices. \pre `is_computed()`.
  Simplicial_complex_d::Abstract_simplicial_complex complex() const
  {
    CGAL_precondition(computed_);
    Simplicial_complex_d::Abstract_simplicial_complex c;
    const std::size_t w = std::size_t(k_) + 1;
    const std::vector<std::uint32_t> flat = internal::simplices_of_stars<ConcurrencyTag>(stars_, w, false);
    c.reserve(k_, flat.size() / w);
    for(std::size_t i = 0; i < flat.size(); i += w) c.insert(Simplicial_complex_d::Vertex_range(flat.data() + i, flat.data() + i + w));
    return c;
  }

  /// Number of inconsistent configurations: the (k+1)-simplices, each an
  /// inconsistent simplex and the point whose cell the other star crosses
  /// instead (Boissonnat and Ghosh). \pre `is_computed()`.
  std::size_t number_of_inconsistent_configurations() const
  {
    CGAL_precondition(computed_);
    return internal::inconsistent_configurations(points_, bases_, squared_weights_, stars_, inconsistent_, k_).size() /
           (std::size_t(k_) + 2);
  }

  /// Shape of the `k`-simplices of the complex and its distance to the
  /// input points (all of them, also those sparsification left out, at
  /// their input position). \pre `is_computed()`.
  Reconstruction_quality quality() const
  {
    CGAL_precondition(computed_);
    const std::size_t w = std::size_t(k_) + 1;
    const std::vector<std::uint32_t> flat = internal::simplices_of_stars<ConcurrencyTag>(stars_, w, false);
    const Simplicial_complex_d::Point_cloud_d& input =
      !input_points_.empty() ? input_points_ : !original_points_.empty() ? original_points_ : points_;
    return internal::flat_reconstruction_quality<ConcurrencyTag>(points_, flat, w, input);
  }

  /// Timings and counts of the last computation.
  const Statistics& statistics() const { return statistics_; }

private:
  template <class PointRange>
  static Simplicial_complex_d::Point_cloud_d to_cloud(const PointRange& points)
  {
    Traits traits;
    auto coordinates = traits.construct_cartesian_const_iterator_d_object();
    Simplicial_complex_d::Point_cloud_d cloud;
    std::vector<double> row;
    std::size_t i = 0;
    for(const Point_d& p : points) {
      row.assign(coordinates(p), coordinates(p, 0));
      if(i == 0) cloud.set_dimension(row.size());
      else if(row.size() != cloud.dimension())
        throw std::invalid_argument("point " + std::to_string(i) + " has dimension " + std::to_string(row.size()) +
                                    ", point 0 has dimension " + std::to_string(cloud.dimension()));
      cloud.push_back(row);
      ++i;
    }
    return cloud;
  }

  void read_tangent_spaces(CGAL::internal_np::Param_not_found) {}

  template <class TangentMap>
  void read_tangent_spaces(const TangentMap& map)
  {
    Traits traits;
    auto coordinates = traits.construct_cartesian_const_iterator_d_object();
    const std::size_t n = points_.size(), D = points_.dimension();
    given_bases_.assign(n * D * std::size_t(k_), 0.);
    Eigen::MatrixXd spanning(Eigen::Index(D), k_);
    for(std::size_t i = 0; i < n; ++i) {
      const auto& vectors = get(map, i);
      int c = 0;
      for(const auto& v : vectors) {
        if(c == k_) throw std::invalid_argument("the tangent space of point " + std::to_string(i) + " has more than k vectors");
        std::vector<double> x(coordinates(v), coordinates(v, 0));
        if(x.size() != D) throw std::invalid_argument("a tangent vector of point " + std::to_string(i) + " has the wrong dimension");
        spanning.col(c++) = Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(D));
      }
      Eigen::Map<Eigen::MatrixXd> basis(given_bases_.data() + i * D * k_, Eigen::Index(D), k_);
      if(c != k_ || !internal::orthonormalize(spanning, basis))
        throw std::invalid_argument("the tangent space given at point " + std::to_string(i) + " does not span " +
                                    std::to_string(k_) + " dimensions");
    }
  }

  // Neighbors, tangent spaces and certified stars, in one pass over the
  // points; the pass's wall time is split between the phases in proportion
  // to the CPU time of each step.
  void star_pass(const Simplicial_complex_d::Neighbor_search_d& search, std::vector<double>& bases,
                 std::vector<std::vector<std::uint32_t>>& stars, std::vector<double>& max_squared_radius,
                 std::vector<double>& nearest_squared_distance, std::vector<double>& squared_spacing,
                 std::vector<char>& truncated, Statistics& statistics, double tree_seconds) const
  {
    using Clock = std::chrono::steady_clock;
    const std::size_t n = points_.size();
    internal::Star_pass_input in{points_, search, k_, given_bases_.empty() ? pca_neighbors_ : 0, initial_neighbors()};
    in.reach_factor = reach_factor_;
    std::vector<internal::Star_pass_output> out(n);
    auto t = Clock::now();
    {
      Simplicial_complex_d::internal::Progress_reporter progress(callback_, "stars", n);
      internal::star_pass<ConcurrencyTag>(in, nullptr, bases, out, progress);
      progress.finish();
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t).count();
    for(std::size_t i = 0; i < n; ++i)  // the first duplicate, whatever the thread schedule
      if(out[i].duplicate_of != std::uint32_t(-1)) {
        const std::string pair = "points " + std::to_string(i) + " and " + std::to_string(out[i].duplicate_of);
        const double *a = points_.point(i), *b = points_.point(out[i].duplicate_of);
        if(std::equal(a, a + points_.dimension(), b))
          throw std::invalid_argument(pair + " are identical: remove duplicate points first");
        throw std::invalid_argument(pair + " differ, but their squared distance underflows to 0 in double precision: rescale the points");
      }
    double neighbor = 0, tangent = 0, star = 0;
    for(std::size_t i = 0; i < n; ++i) {
      max_squared_radius[i] = internal::reach_of_star(out[i]);
      truncated[i] = out[i].star.truncated;
      nearest_squared_distance[i] = out[i].nearest_squared_distance;
      squared_spacing[i] = out[i].squared_spacing;
      neighbor += out[i].neighbor_seconds;
      tangent += out[i].tangent_seconds;
      star += out[i].star_seconds;
      statistics.incomplete_stars += !out[i].star.complete && !out[i].star.truncated;
      statistics.truncated_stars += out[i].star.truncated;
      statistics.neighborhood_enlargements += out[i].enlargements;
      statistics.mean_star_neighbors += double(out[i].neighbors_used) / double(n);
      statistics.max_star_neighbors = (std::max)(statistics.max_star_neighbors, std::size_t(out[i].neighbors_used));
      statistics.empty_stars += out[i].star.simplices.empty();
      stars[i] = std::move(out[i].star.simplices);
    }
    const double scale = neighbor + tangent + star > 0 ? wall / (neighbor + tangent + star) : 0.;
    statistics.neighbors_seconds = tree_seconds + scale * neighbor;
    statistics.tangent_spaces_seconds = scale * tangent;
    statistics.stars_seconds = scale * star;
  }

  // Neighbors a star starts from.
  std::size_t initial_neighbors() const
  {
    return (std::min)(points_.size() - 1, std::size_t(k_ == 1 ? 6 : k_ == 2 ? 10 : k_ == 3 ? 36 : 12 * k_));
  }

  // Statistics::long_simplices and Statistics::warnings, from the present state.
  void update_warnings()
  {
    statistics_.long_simplices =
      internal::count_long_simplices(points_, stars_, inconsistent_, squared_spacing_, k_, Statistics::long_simplex_factor);
    internal::count_inconsistent_regions(inconsistent_, std::size_t(k_) + 1, points_.size(), statistics_);
    statistics_.warnings =
      internal::reconstruction_warnings(statistics_, number_of_inconsistent_simplices(), points_.size());
  }

  std::vector<Simplex> unflatten(const std::vector<std::uint32_t>& flat) const
  {
    const std::size_t w = std::size_t(k_) + 1;
    std::vector<Simplex> out;
    for(std::size_t i = 0; i < flat.size(); i += w) out.emplace_back(flat.begin() + i, flat.begin() + i + w);
    return out;
  }

  Simplicial_complex_d::Point_cloud_d points_;
  int k_;
  std::size_t pca_neighbors_ = 0;
  Simplicial_complex_d::Progress_callback callback_;
  std::vector<double> given_bases_, bases_;
  std::vector<std::vector<std::uint32_t>> stars_;
  std::vector<std::uint32_t> inconsistent_;
  std::vector<double> max_squared_radius_, nearest_squared_distance_, squared_weights_;
  std::vector<char> truncated_;  // stars with cells left out (beyond their reach)
  std::vector<double> squared_spacing_;  // to each point's m-th nearest neighbor (internal::spacing_rank())
  double reach_factor_ = default_reach_factor;
  Simplicial_complex_d::Point_cloud_d original_points_;  // the input, once positions are perturbed
  Simplicial_complex_d::Point_cloud_d input_points_;     // all input points, when sparsified
  std::vector<std::uint32_t> kept_;                      // their indices kept by sparsification
  std::size_t input_size_ = 0;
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
