// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The star of one point p in the k-dimensional regular triangulation of its
// neighbors projected onto the tangent space T_p. A neighbor q lands at
// q' (coordinates in an orthonormal basis of T_p, p at the origin) with the
// weight w(q) - |q - p - q'|^2, where w is the point's own squared weight:
// the power distance from a point x of T_p to it is |x - q|^2 - w(q), so the
// regular triangulation is the weighted Voronoi diagram of R^D restricted to T_p.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LOCAL_STAR_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LOCAL_STAR_H

#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Local_star_result.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Power_cell_2.h>

#include <CGAL/Epick_d.h>
#include <CGAL/Regular_triangulation.h>
#include <CGAL/Regular_triangulation_traits_adapter.h>
#include <CGAL/Triangulation_data_structure.h>
#include <CGAL/Triangulation_full_cell.h>
#include <CGAL/Triangulation_vertex.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// The size of the power-sphere solve at compile time when the local kernel's
// dimension is static (fixed-size Eigen matrices: no allocation, unrolled LU).
template <class LocalKernel> struct Local_solve_size { static constexpr int value = Eigen::Dynamic; };
template <int N> struct Local_solve_size<CGAL::Epick_d<CGAL::Dimension_tag<N>>> { static constexpr int value = N; };

template <class LocalKernel>
class Local_star
{
  using Adapter = CGAL::Regular_triangulation_traits_adapter<LocalKernel>;
  static constexpr std::uint32_t none = std::uint32_t(-1);
  // Vertex data: the row of the point in local_, weights_ and ids_.
  struct Row
  {
    static constexpr std::uint32_t none = Local_star::none;
    std::uint32_t row = none;
  };
  // Cell data: the cell's number among the cells of p's star seen since the
  // triangulation was made, given when first seen. A cell keeps its vertices
  // while it lives (CGAL makes new cells when it inserts a point in full
  // dimension), so its power sphere is solved once.
  struct Cell_number
  {
    std::uint32_t number = none;
  };
  using Vertex = CGAL::Triangulation_vertex<Adapter, Row>;
  using Cell = CGAL::Triangulation_full_cell<Adapter, Cell_number>;
  using TDS = CGAL::Triangulation_data_structure<typename Adapter::Dimension, Vertex, Cell>;
  using RT = CGAL::Regular_triangulation<LocalKernel, TDS>;
  using Point = typename LocalKernel::Point_d;
  using Weighted_point = typename LocalKernel::Weighted_point_d;
  using Neighbor = Simplicial_complex_d::Neighbor;
  static constexpr int solve_size = Local_solve_size<LocalKernel>::value;
  using Matrix = Eigen::Matrix<double, solve_size, solve_size>;
  using Vector = Eigen::Matrix<double, solve_size, 1>;

public:
  // `filtered` (the same stars, faster): for k = 2, the star from p's power
  // cell in doubles when no decision is close, the triangulation otherwise;
  // in the triangulation, a point that conflicts with no cell of p's star is
  // set aside for good. Unfiltered: every point is inserted (for tests).
  explicit Local_star(int k, bool filtered = true) : k_(k), filtered_(filtered), y_(k) {}

  // Stars the triangulation had to compute (k = 2: those the cell could not).
  std::size_t triangulated_stars() const { return triangulated_; }
  // Conflict tests with a cell of p's star that doubles decided (k >= 4), and that the exact predicate decided.
  std::size_t conflicts_decided_in_doubles() const { return in_doubles_; }
  std::size_t conflicts_decided_exactly() const { return exactly_; }
  // Points the triangulations set aside for good (the present star's included).
  std::size_t points_set_aside() const { return set_aside_; }

  // Starts the star of p: `basis` (D x k orthonormal columns) spans T_p;
  // `squared_weight(i)` is point i's own weight w(i), 0 without weights.
  template <class Squared_weight>
  void reset(const Simplicial_complex_d::Point_cloud_d& points, std::uint32_t p,
             const Eigen::Ref<const Eigen::MatrixXd>& basis, const Squared_weight& squared_weight)
  {
    points_ = &points;
    basis_ = basis;
    p_ = p;
    const Eigen::Index D = Eigen::Index(points.dimension());
    origin_ = Eigen::Map<const Eigen::VectorXd>(points.point(p), D);
    // The triangulation is made when a star first needs it.
    rt_.reset();
    local_.clear();
    weights_.clear();
    squared_distances_.clear();
    ids_.clear();
    append_projected(p, squared_weight(p), 0.);
  }

  // Adds neighbors[from, to) (increasing distance from p).
  template <class Squared_weight>
  void add(const std::vector<Neighbor>& neighbors, std::size_t from, std::size_t to, const Squared_weight& squared_weight)
  {
    for(std::size_t r = from; r < to; ++r)
      append_projected(neighbors[r].index, squared_weight(neighbors[r].index), neighbors[r].squared_distance);
  }

  // The star of p among the points added so far; `max_squared_weight`
  // bounds the weights of all points, added or not. Only the cells whose
  // power center is within `squared_reach` (squared) of p are kept: the star
  // is exact once every point within reach + sqrt(reach^2 + max weight) of p
  // has been added, whatever lies farther.
  Local_star_result star(double max_squared_weight,
                         double squared_reach = std::numeric_limits<double>::infinity())
  {
    if(filtered_ && k_ == 2 && cell_.compute(local_.data(), weights_.data(), ids_.size()))
      return star_from_cell(max_squared_weight, squared_reach);
    ++triangulated_;
    if(max_squared_weight != max_weight_) {
      max_weight_ = max_squared_weight;
      star_known_ = false;  // its reach depends on the bound
    }
    triangulate();
    Local_star_result result;
    if(rt_->current_dimension() < k_) return result;  // the neighbors do not span T_p
    result.complete = true;
    std::vector<std::uint32_t> simplex(std::size_t(k_) + 1);
    double radius = 0, max_r2 = 0;
    const auto& cells = star_cells();
    for(std::size_t ci = 0; ci < cells.size(); ++ci) {
      auto c = cells[ci];
      if(rt_->is_infinite(c)) { result.complete = false; result.truncated = true; continue; }
      for(int i = 0; i <= k_; ++i) simplex[std::size_t(i)] = c->vertex(i)->data().row;
      const double* sphere = cell_sphere(c);
      const Eigen::Map<const Eigen::VectorXd> center(sphere, k_);
      const double r2 = sphere[k_];
      if(std::isfinite(r2) && center.squaredNorm() > squared_reach) {  // p is at the origin
        result.truncated = true;
        continue;
      }
      // A cell too flat for the solve gives no finite bound: the star is not certified.
      radius = (std::max)(radius, std::isfinite(r2) ? certified_bound(r2, max_squared_weight)
                                                    : std::numeric_limits<double>::infinity());
      max_r2 = std::isfinite(r2) ? (std::max)(max_r2, r2) : std::numeric_limits<double>::infinity();
      for(auto& v : simplex) v = ids_[v];
      std::sort(simplex.begin(), simplex.end());
      result.simplices.insert(result.simplices.end(), simplex.begin(), simplex.end());
    }
    result.certified_radius = radius;
    if(result.complete) result.max_squared_radius = max_r2;
    sort_flat_simplices(result.simplices, std::size_t(k_) + 1);
    return result;
  }

private:
  // Brings the triangulation up to the points added.
  void triangulate()
  {
    if(!rt_) {
      // A fresh triangulation: clear() would keep the hidden points of earlier
      // stars, and a new one starts its point-location walk from the same
      // random seed (0), so a star does not depend on the stars the thread
      // computed before: parallel runs give the sequential result.
      rt_.emplace(k_);
      star_known_ = false;
      spheres_.clear();
      sphere_known_.clear();
      vp_ = rt_->insert(weighted(0));
      vp_->data().row = 0;
      inserted_ = 1;
    }
    // The regular triangulation is unique (CGAL perturbs ties by an order of
    // the points, not of insertion), and a point q in conflict with no cell
    // of p's star leaves that star as it is: p's power cell lies on p's side
    // of the bisector of p and q. Inserting points only shrinks that cell,
    // so q never enters p's star: it is set aside for good.
    for(; inserted_ < ids_.size(); ++inserted_) {
      const std::uint32_t r = std::uint32_t(inserted_);
      const Conflict conflict = filtered_ && rt_->current_dimension() == k_ ? conflict_with_star(r) : Conflict{true, {}};
      if(conflict.found) insert_row(r, conflict.cell);
      else ++set_aside_;
    }
  }

  // Inserts row r; `in_conflict`, when known, is a cell in conflict with it.
  void insert_row(std::uint32_t r, typename RT::Full_cell_handle in_conflict)
  {
    star_known_ = false;
    // With a cell in conflict, CGAL need not locate the point. Otherwise the
    // walk starts from p, which is never hidden (every other point q has
    // w(q) < l_q^2 <= |q - p|^2, so p's power cell holds p); a later point
    // may hide any other vertex, which then cannot serve as a hint.
    auto v = in_conflict != typename RT::Full_cell_handle() ? rt_->insert_in_conflicting_cell(weighted(r), in_conflict)
                                                            : rt_->insert(weighted(r), vp_);
    if(v == typename RT::Vertex_handle()) return;  // hidden: its power cell is empty
    // The same weighted point as another neighbor (mirror images across
    // T_p): CGAL returns the existing vertex, which keeps the first neighbor.
    if(v->data().row == Row::none || r < v->data().row) v->data().row = r;
  }

  // The full cells of the triangulation incident to p, gathered once per
  // change (in full dimension only: a rise of dimension changes cells in place).
  const std::vector<typename RT::Full_cell_handle>& star_cells()
  {
    if(!star_known_) {
      CGAL_assertion(rt_->current_dimension() == k_);
      cells_.clear();
      rt_->incident_full_cells(vp_, std::back_inserter(cells_));
      for(auto c : cells_)
        if(c->data().number == none) {
          c->data().number = std::uint32_t(sphere_known_.size());
          sphere_known_.push_back(false);
        }
      spheres_.resize(sphere_known_.size() * sphere_width());
      star_known_ = true;
      star_reach_ = filtered_ ? reach_of_star() : std::numeric_limits<double>::infinity();
    }
    return cells_;
  }

  // A squared distance from p beyond which no point added so far conflicts
  // with p's star: a point q at distance d from p has a power at least
  // (d - |c|)^2 - w(q) - r2 from a cell of power center c and squared power
  // radius r2. Infinite when the star is unbounded or a cell too flat for doubles.
  double reach_of_star()
  {
    double reach = 0;
    for(auto c : cells_) {
      if(rt_->is_infinite(c)) return std::numeric_limits<double>::infinity();
      const double* sphere = cell_sphere(c);
      if(!(sphere[k_ + 1] >= 0)) return std::numeric_limits<double>::infinity();
      reach = (std::max)(reach, std::sqrt(squared_norm(sphere)) + std::sqrt((std::max)(0., sphere[k_] + max_weight_)));
    }
    reach *= 1 + 1e-6;  // far above the spheres' rounding errors when they are well conditioned
    return reach * reach;
  }

  // The power sphere of finite cell c of star_cells(), sphere_width() numbers, computed once.
  const double* cell_sphere(typename RT::Full_cell_handle c)
  {
    const std::uint32_t n = c->data().number;
    double* out = spheres_.data() + std::size_t(n) * sphere_width();
    if(!sphere_known_[n]) {
      power_sphere(c, out);
      sphere_known_[n] = true;
    }
    return out;
  }

  // Per cell: the power center (k coordinates), the squared power radius,
  // and the error below which the power test in doubles decides nothing
  // (negative: the cell is too flat for doubles, the exact test decides).
  std::size_t sphere_width() const { return std::size_t(k_) + 2; }

  // The power sphere of cell c into out[0, k + 2).
  void power_sphere(typename RT::Full_cell_handle c, double* out)
  {
    // Power center c of the cell: 2 (x_i - x_0) . c = |x_i|^2 - w_i - |x_0|^2 + w_0.
    const std::uint32_t r0 = c->vertex(0)->data().row;
    const double* x0 = local(r0);
    const double n0 = squared_norm(x0) - weights_[r0];
    Matrix A(k_, k_);
    Vector b(k_);
    double scale = std::abs(n0) + squared_norm(x0);
    for(int i = 1; i <= k_; ++i) {
      const std::uint32_t ri = c->vertex(i)->data().row;
      const double* xi = local(ri);
      for(int j = 0; j < k_; ++j) A(i - 1, j) = 2 * (xi[j] - x0[j]);
      b(i - 1) = squared_norm(xi) - weights_[ri] - n0;
      scale = (std::max)(scale, squared_norm(xi) + std::abs(weights_[ri]));
    }
    Vector center;
    double rcond;  // the reciprocal of A's condition number in the 1-norm
    if constexpr(solve_size != Eigen::Dynamic) {
      // Fixed sizes (k <= 4): Eigen's closed-form inverse, and the exact
      // condition number from it, cost less than an LU and its estimate.
      const Matrix inverse = A.inverse();
      center = inverse * b;
      rcond = 1 / (A.cwiseAbs().colwise().sum().maxCoeff() * inverse.cwiseAbs().colwise().sum().maxCoeff());
    } else {
      const Eigen::PartialPivLU<Matrix> lu(A);
      center = lu.solve(b);
      rcond = lu.rcond();
    }
    // Squared power radius: |c - x_0|^2 - w_0, which is |c~ - q|^2 - w(q) in R^D
    // for every vertex q, with c~ the center lifted into R^D.
    double r2 = -weights_[r0];
    for(int j = 0; j < k_; ++j) r2 += (center(j) - x0[j]) * (center(j) - x0[j]);
    std::copy_n(center.data(), center.size(), out);
    out[k_] = r2;
    // The center's error is about the unit roundoff over the reciprocal
    // condition number (2e-10 at most here) times |c| + |x|, and a power's
    // at most ten times that of the squares it adds up: 50 times less than
    // power_error of them. Flatter cells: the exact test.
    out[k_ + 1] = std::isfinite(r2) && rcond > 1e-6
                    ? power_error * (scale + center.squaredNorm() + std::abs(r2))
                    : -1;
  }

  static constexpr double power_error = 1e-7;

  // A point q can enter a cell of power center c~ and squared power radius r2
  // only if |q - c~|^2 - w(q) < r2, so |q - p| < |p - c~| + sqrt(r2 + max w),
  // with |p - c~|^2 = r2 + w(p) (p is a vertex).
  double certified_bound(double r2, double max_squared_weight) const
  {
    return std::sqrt((std::max)(0., r2 + weights_[0])) + std::sqrt((std::max)(0., r2 + max_squared_weight));
  }

  // Whether inserting row r would change p's star (an unbounded star always
  // may), and `cell`, a cell of the star certainly in conflict with r, when
  // doubles found one (a strictly negative power: r is no copy of a vertex,
  // which CGAL's own insertion would have to detect).
  struct Conflict
  {
    bool found;
    typename RT::Full_cell_handle cell;
  };

  // The power of r from each cell's sphere in doubles decides when it is far
  // from 0 (the same answer as the exact test: 11 times faster stars on the
  // 4-torus than the dynamic kernel's exact test); the exact test decides otherwise.
  Conflict conflict_with_star(std::uint32_t r)
  {
    const auto& cells = star_cells();
    if(squared_distances_[r] > star_reach_) return {false, {}};
    const double* y = local(r);
    const Weighted_point q = weighted(r);
    for(std::size_t ci = 0; ci < cells.size(); ++ci) {
      if(rt_->is_infinite(cells[ci])) return {true, {}};
      const double* sphere = cell_sphere(cells[ci]);
      const double error = sphere[k_ + 1];
      if(error >= 0) {
        double power = -weights_[r] - sphere[k_];
        for(int j = 0; j < k_; ++j) power += (y[j] - sphere[j]) * (y[j] - sphere[j]);
        const double bound = error + power_error * (squared_norm(y) + std::abs(weights_[r]));
        ++in_doubles_;
        if(power > bound) continue;
        if(power < -bound) return {true, cells[ci]};
        --in_doubles_;
      }
      ++exactly_;
      if(rt_->is_in_conflict(q, cells[ci])) return {true, {}};
    }
    return {false, {}};
  }

  // The star read from p's power cell (k = 2): a triangle at each corner,
  // the corner being its power center.
  Local_star_result star_from_cell(double max_squared_weight, double squared_reach) const
  {
    Local_star_result result;
    result.complete = true;
    double radius = 0, max_r2 = 0;
    for(std::size_t i = 0; i < cell_.size(); ++i) {
      const double cx = cell_.corner_x(i), cy = cell_.corner_y(i);
      if(!(cx * cx + cy * cy <= squared_reach)) {
        result.truncated = true;
        continue;
      }
      const double r2 = cx * cx + cy * cy - weights_[0];  // power of the center from p, at the origin
      radius = (std::max)(radius, certified_bound(r2, max_squared_weight));
      max_r2 = (std::max)(max_r2, r2);
      std::uint32_t simplex[3] = {ids_[0], ids_[cell_.edge_row(i)], ids_[cell_.edge_row((i + 1) % cell_.size())]};
      std::sort(simplex, simplex + 3);
      result.simplices.insert(result.simplices.end(), simplex, simplex + 3);
    }
    result.certified_radius = radius;
    result.max_squared_radius = max_r2;
    sort_flat_simplices(result.simplices, 3);
    return result;
  }

  // Appends point `id`, of weight w at squared distance d2 from p: its
  // coordinates in T_p, and the weight less its squared distance to T_p.
  void append_projected(std::uint32_t id, double w, double d2)
  {
    const Eigen::Index D = Eigen::Index(points_->dimension());
    y_.noalias() = basis_.transpose() * (Eigen::Map<const Eigen::VectorXd>(points_->point(id), D) - origin_);
    ids_.push_back(id);
    local_.insert(local_.end(), y_.data(), y_.data() + k_);
    weights_.push_back(w - (std::max)(0., d2 - y_.squaredNorm()));
    squared_distances_.push_back(d2);
  }

  const double* local(std::size_t r) const { return local_.data() + r * std::size_t(k_); }

  Weighted_point weighted(std::size_t r) const
  {
    return Weighted_point(Point(k_, local(r), local(r) + k_), weights_[r]);
  }

  double squared_norm(const double* x) const
  {
    double s = 0;
    for(int j = 0; j < k_; ++j) s += x[j] * x[j];
    return s;
  }

  int k_;
  bool filtered_;
  std::size_t triangulated_ = 0, in_doubles_ = 0, exactly_ = 0;
  Power_cell_2 cell_;
  std::optional<RT> rt_;
  std::size_t inserted_ = 0;  // points added that the triangulation has seen
  bool star_known_ = false;    // cells_ holds p's star in the triangulation as it is
  std::size_t set_aside_ = 0;
  const Simplicial_complex_d::Point_cloud_d* points_ = nullptr;
  Eigen::MatrixXd basis_;
  Eigen::VectorXd origin_, y_;
  std::uint32_t p_ = 0;
  typename RT::Vertex_handle vp_;
  std::vector<double> local_;  // k coordinates a point
  std::vector<double> weights_;
  std::vector<double> squared_distances_;  // from p, in R^D
  double max_weight_ = 0;                  // bounds the weights w of all points (star()'s argument)
  double star_reach_ = 0;                  // reach_of_star() of cells_
  std::vector<std::uint32_t> ids_;
  std::vector<typename RT::Full_cell_handle> cells_;
  std::vector<double> spheres_;     // by cell number, sphere_width() each
  std::vector<char> sphere_known_;  // by cell number: spheres_ holds its sphere
};

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_LOCAL_STAR_H
