// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One pass over the points: for each, its nearest neighbors, its tangent
// space (unless given) and its certified star, with the local
// triangulation's kernel chosen by the intrinsic dimension k (Epick_d with a
// static dimension for k <= 4, much faster, a dynamic one above).

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_PASS_IMPL_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_PASS_IMPL_H

#include <CGAL/Tangential_complex_reconstruction/internal/Local_star.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Star_pass.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Tangent_space_estimation.h>

#include <CGAL/Simplicial_complex_d/Progress.h>
#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>

#include <CGAL/Epick_d.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/enumerable_thread_specific.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <type_traits>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// Grows the star of point i from `nn` (its nearest neighbors, by
// increasing distance) until it is certified: every point that could change
// it (closer to p than its certified radius) has been inserted.
template <class LocalKernel>
void certified_star(Local_star<LocalKernel>& local, std::size_t i, const Star_pass_input& in,
                    const Eigen::Ref<const Eigen::MatrixXd>& basis, std::vector<Simplicial_complex_d::Neighbor>& nn,
                    Star_pass_output& out)
{
  using Clock = std::chrono::steady_clock;
  const std::size_t n = in.points.size();
  auto weight = [&in](std::uint32_t j) { return in.squared_weight(j); };
  local.reset(in.points, std::uint32_t(i), basis, weight);
  std::size_t used = (std::min)(in.initial_neighbors, nn.size());
  local.add(nn, 0, used, weight);
  const double reach2 = out.squared_reach;
  // Every cell within reach is exact once the points this close are in.
  const double bound = std::sqrt(reach2) + std::sqrt(reach2 + in.max_squared_weight);
  const double truncation2 = bound * bound * (1 + 1e-9);
  for(;;) {
    Local_star_result r = local.star(in.max_squared_weight, reach2);
    // Every point not inserted is at least this far from p (squared).
    const double available = used < nn.size() ? nn[used].squared_distance
                             : used + 1 == n  ? std::numeric_limits<double>::infinity()
                                              : nn.back().squared_distance;
    // The margin covers rounding in the power radius, and a point exactly at
    // the bound, which CGAL's symbolic perturbation may still let in.
    const double needed = r.certified_radius * r.certified_radius * (1 + 1e-9);
    if(used + 1 == n || (r.complete && !r.truncated && needed < available) || truncation2 < available) {
      out.star = std::move(r);
      out.neighbors_used = std::uint32_t(used);
      return;
    }
    ++out.enlargements;
    std::size_t next;
    auto t = Clock::now();
    // Insert the points closer than the certified radius, but at most twice
    // as many as now: a thin cell with a huge orthoball, which the next
    // points usually destroy, must not pull in the whole cloud.
    const auto closer_than = [&nn](double d2) {
      return std::size_t(std::upper_bound(nn.begin(), nn.end(), d2, [](double d, const Simplicial_complex_d::Neighbor& q) {
                           return d < q.squared_distance;
                         }) - nn.begin());
    };
    if(r.truncated && truncation2 < nn.back().squared_distance) {
      next = (std::max)(closer_than(truncation2), used + 1);  // a truncated star needs no more
    } else if(r.complete && !r.truncated && needed <= nn.back().squared_distance) {
      next = (std::min)((std::max)(closer_than(needed), used + 1), 2 * used);
    } else {
      next = (std::min)(n - 1, 2 * used);
    }
    if(next > nn.size()) nn = in.search.nearest_neighbors(i, next);
    out.neighbor_seconds += std::chrono::duration<double>(Clock::now() - t).count();
    local.add(nn, used, next, weight);
    used = next;
  }
}

template <class LocalKernel>
void star_of_point(Local_star<LocalKernel>& local, std::size_t i, const Star_pass_input& in, std::vector<double>& bases,
               Star_pass_output& out)
{
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const std::size_t D = in.points.dimension();
  auto t = Clock::now();
  std::vector<Simplicial_complex_d::Neighbor> nn =
    in.search.nearest_neighbors(i, (std::max)(in.pca_neighbors, in.initial_neighbors));
  out.neighbor_seconds = since(t);
  out.nearest_squared_distance = nn.front().squared_distance;
  if(nn.front().squared_distance == 0) {
    out.duplicate_of = nn.front().index;
    return;
  }
  out.squared_spacing = nn[(std::min)(nn.size(), spacing_rank(in.k)) - 1].squared_distance;
  if(std::isfinite(in.reach_factor)) out.squared_reach = in.reach_factor * in.reach_factor * out.squared_spacing;
  Eigen::Map<Eigen::MatrixXd> basis(bases.data() + i * D * std::size_t(in.k), Eigen::Index(D), in.k);
  if(in.pca_neighbors > 0) {
    t = Clock::now();
    std::vector<Simplicial_complex_d::Neighbor> pca(nn.begin(), nn.begin() + std::ptrdiff_t((std::min)(nn.size(), in.pca_neighbors)));
    estimate_tangent_space(in.points, i, pca, in.k, basis);
    out.tangent_seconds = since(t);
  }
  const double queries_before = out.neighbor_seconds;
  t = Clock::now();
  certified_star(local, i, in, basis, nn, out);
  out.star_seconds = since(t) - (out.neighbor_seconds - queries_before);  // growth queries count as neighbors
}

// Runs star_of_point on points[subset[j]] into outputs[j] (subset nullptr: all points).
template <class LocalKernel, class ConcurrencyTag>
void star_pass_with_kernel(const Star_pass_input& in, const std::vector<std::uint32_t>* subset, std::vector<double>& bases,
                  std::vector<Star_pass_output>& outputs, Simplicial_complex_d::internal::Progress_reporter& progress)
{
  const std::size_t m = subset ? subset->size() : in.points.size();
  // All points: in spatial order, for the caches, each output at its point.
  const std::vector<std::uint32_t> order = subset ? std::vector<std::uint32_t>() : in.search.spatial_order();
  auto point = [&](std::size_t j) { return std::size_t(subset ? (*subset)[j] : order[j]); };
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value) {
    tbb::enumerable_thread_specific<Local_star<LocalKernel>> locals(in.k);
    Simplicial_complex_d::internal::parallel_for<ConcurrencyTag>(m, [&](std::size_t j) {
      if(progress.cancelled()) return;
      star_of_point(locals.local(), point(j), in, bases, outputs[subset ? j : point(j)]);
      progress.advance();
    }, 16);
    return;
  }
#endif
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag needs TBB: link CGAL::TBB_support (CGAL_LINKED_WITH_TBB)");
#endif
  Local_star<LocalKernel> local(in.k);
  for(std::size_t j = 0; j < m; ++j) {
    if(progress.cancelled()) return;
    star_of_point(local, point(j), in, bases, outputs[subset ? j : point(j)]);
    progress.advance();
  }
}

// Declared in internal/Star_pass.h.
template <class ConcurrencyTag>
void star_pass(const Star_pass_input& in, const std::vector<std::uint32_t>* subset, std::vector<double>& bases,
               std::vector<Star_pass_output>& outputs, Simplicial_complex_d::internal::Progress_reporter& progress)
{
  switch(in.k) {
  case 1: star_pass_with_kernel<CGAL::Epick_d<CGAL::Dimension_tag<1>>, ConcurrencyTag>(in, subset, bases, outputs, progress); break;
  case 2: star_pass_with_kernel<CGAL::Epick_d<CGAL::Dimension_tag<2>>, ConcurrencyTag>(in, subset, bases, outputs, progress); break;
  case 3: star_pass_with_kernel<CGAL::Epick_d<CGAL::Dimension_tag<3>>, ConcurrencyTag>(in, subset, bases, outputs, progress); break;
  case 4: star_pass_with_kernel<CGAL::Epick_d<CGAL::Dimension_tag<4>>, ConcurrencyTag>(in, subset, bases, outputs, progress); break;
  default: star_pass_with_kernel<CGAL::Epick_d<CGAL::Dynamic_dimension_tag>, ConcurrencyTag>(in, subset, bases, outputs, progress);
  }
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_PASS_IMPL_H
