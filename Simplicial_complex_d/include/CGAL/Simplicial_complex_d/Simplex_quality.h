// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_SIMPLEX_QUALITY_H
#define CGAL_SIMPLICIAL_COMPLEX_D_SIMPLEX_QUALITY_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef
Shape measures of a `j`-simplex of points of R^D.
*/
struct Simplex_shape
{
  /// Thickness: the `j`-volume divided by that of the regular simplex whose
  /// edges are as long as the longest edge; 1 for a regular simplex, 0 for a
  /// degenerate one. A sliver has small thickness.
  double thickness = 0;
  /// Circumradius (of the smallest sphere through the vertices, in their
  /// affine hull) over the shortest edge; infinite for a degenerate simplex.
  double radius_edge_ratio = 0;
  /// Circumradius alone; infinite for a degenerate simplex.
  double circumradius = 0;
};

namespace internal {

// j! vol = sqrt(det G) for the Gram matrix G of the j edge vectors from one
// vertex; the regular simplex of edge L has j! vol = L^j sqrt(j + 1) / 2^(j/2).
inline double thickness_of_gram(const Eigen::MatrixXd& G, double longest)
{
  const double j = double(G.rows());
  if(!(longest > 0)) return 0;
  const double det = (std::max)(0., G.determinant());
  return (std::min)(1., std::sqrt(det) * std::pow(2., j / 2) / (std::pow(longest, j) * std::sqrt(j + 1)));
}

} // namespace internal

/*!
\ingroup PkgSimplicialComplexDRef
The thickness (as in `Simplex_shape`) of a `j`-simplex known only by its
edge lengths, `distance(a, b)` for vertices `a` and `b` in `[0, j]`: the
Gram matrix of the edges from vertex 0 follows from the lengths, so no
coordinates are needed. In a metric space that is not Euclidean the
lengths may fit no Euclidean simplex; the value is then clamped to `[0, 1]`.
\pre `j >= 1`.
*/
template <class Distance>
double thickness_from_distances(std::size_t j, const Distance& distance)
{
  CGAL_precondition(j >= 1);
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j));
  double longest = 0;
  for(std::size_t a = 0; a <= j; ++a)
    for(std::size_t b = a + 1; b <= j; ++b) longest = (std::max)(longest, double(distance(a, b)));
  for(std::size_t a = 1; a <= j; ++a)
    for(std::size_t b = a; b <= j; ++b) {
      const double d0a = distance(0, a), d0b = distance(0, b), dab = a == b ? 0. : double(distance(a, b));
      G(Eigen::Index(a - 1), Eigen::Index(b - 1)) = G(Eigen::Index(b - 1), Eigen::Index(a - 1)) =
          0.5 * (d0a * d0a + d0b * d0b - dab * dab);
    }
  return internal::thickness_of_gram(G, longest);
}

/*!
\ingroup PkgSimplicialComplexDRef
The shape of the simplex whose vertices are the points `ids[0..j]` of `points`.
\pre `j >= 1`.
*/
template <class IdIterator>
Simplex_shape simplex_shape(const Point_cloud_d& points, IdIterator first, IdIterator last)
{
  const Eigen::Index D = Eigen::Index(points.dimension());
  const Eigen::Index j = Eigen::Index(std::distance(first, last)) - 1;
  CGAL_precondition(j >= 1);
  Eigen::Map<const Eigen::VectorXd> v0(points.point(*first), D);
  Eigen::MatrixXd E(D, j);
  IdIterator it = first;
  ++it;
  for(Eigen::Index c = 0; c < j; ++c, ++it) E.col(c) = Eigen::Map<const Eigen::VectorXd>(points.point(*it), D) - v0;
  double longest = 0, shortest = std::numeric_limits<double>::infinity();
  for(IdIterator a = first; a != last; ++a)
    for(IdIterator b = std::next(a); b != last; ++b) {
      double d = (Eigen::Map<const Eigen::VectorXd>(points.point(*a), D) -
                  Eigen::Map<const Eigen::VectorXd>(points.point(*b), D)).norm();
      longest = (std::max)(longest, d);
      shortest = (std::min)(shortest, d);
    }
  Simplex_shape shape;
  const Eigen::MatrixXd G = E.transpose() * E;
  // j! vol = sqrt(det G); the regular simplex of edge L: j! vol = L^j sqrt(j + 1) / 2^(j/2).
  shape.thickness = internal::thickness_of_gram(G, longest);
  // Circumcenter v0 + E a with 2 G a = diag(G).
  Eigen::FullPivLU<Eigen::MatrixXd> lu(G);
  lu.setThreshold(1e-12);
  if(shortest > 0 && lu.isInvertible()) {
    Eigen::VectorXd a = lu.solve(0.5 * G.diagonal());
    shape.circumradius = (E * a).norm();
    shape.radius_edge_ratio = shape.circumradius / shortest;
  } else {
    shape.radius_edge_ratio = shape.circumradius = std::numeric_limits<double>::infinity();
  }
  return shape;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_SIMPLEX_QUALITY_H
