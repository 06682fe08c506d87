// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_SAMPLES_H
#define CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_SAMPLES_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Random_source.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdint>
#include <vector>

/// \file Manifold_samples.h
/// Seeded random samples of standard manifolds: the same seed gives the same
/// random variates on every platform; the coordinates, computed through
/// `std::log`, `std::sin` and `std::cos`, may differ in the last bits between
/// math libraries.

namespace CGAL {
namespace Simplicial_complex_d {

/// \ingroup PkgSimplicialComplexDSamples
/// `n` points uniformly distributed on the `k`-sphere of radius `radius` in R^(k+1).
inline Point_cloud_d sample_sphere(std::size_t n, std::size_t k, double radius, std::uint64_t seed)
{
  internal::Random_source random(seed);
  Point_cloud_d cloud(k + 1);
  cloud.reserve(n);
  std::vector<double> p(k + 1);
  for(std::size_t i = 0; i < n; ++i) {
    double norm2 = 0;
    do {
      norm2 = 0;
      for(double& x : p) { x = random.normal(); norm2 += x * x; }
    } while(norm2 < 1e-12);
    double s = radius / std::sqrt(norm2);
    for(double& x : p) x *= s;
    cloud.push_back(p);
  }
  return cloud;
}

/// \ingroup PkgSimplicialComplexDSamples
/// `n` points uniformly distributed on the circle of radius `radius` in R^2.
inline Point_cloud_d sample_circle(std::size_t n, double radius, std::uint64_t seed)
{
  return sample_sphere(n, 1, radius, seed);
}

/// \ingroup PkgSimplicialComplexDSamples
/// `n` points uniformly distributed on the flat torus T^k, the product of `k`
/// circles of radius `radius`, in R^(2k).
inline Point_cloud_d sample_flat_torus(std::size_t n, std::size_t k, double radius, std::uint64_t seed)
{
  internal::Random_source random(seed);
  Point_cloud_d cloud(2 * k);
  cloud.reserve(n);
  std::vector<double> p(2 * k);
  for(std::size_t i = 0; i < n; ++i) {
    for(std::size_t c = 0; c < k; ++c) {
      double a = random.uniform(0., 6.283185307179586476925);
      p[2 * c] = radius * std::cos(a);
      p[2 * c + 1] = radius * std::sin(a);
    }
    cloud.push_back(p);
  }
  return cloud;
}

/// \ingroup PkgSimplicialComplexDSamples
/// `n` points uniformly distributed (for the area) on the torus of revolution
/// of R^3 with major radius `R` and minor radius `r`. \pre `R > r > 0`.
inline Point_cloud_d sample_torus_of_revolution(std::size_t n, double R, double r, std::uint64_t seed)
{
  CGAL_precondition(R > r && r > 0);
  internal::Random_source random(seed);
  Point_cloud_d cloud(3);
  cloud.reserve(n);
  const double two_pi = 6.283185307179586476925;
  while(cloud.size() < n) {
    double u = random.uniform(0., two_pi), v = random.uniform(0., two_pi);
    // The area element is proportional to R + r cos v: rejection makes it uniform.
    if(random.uniform() * (R + r) > R + r * std::cos(v)) continue;
    double p[3] = {(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)};
    cloud.push_back(p);
  }
  return cloud;
}

/// \ingroup PkgSimplicialComplexDSamples
/// `n` points uniformly distributed (for the area) on the Klein bottle embedded in R^4 by
/// ((R + r cos v) cos u, (R + r cos v) sin u, r sin v cos(u/2), r sin v sin(u/2)).
/// \pre `R > r > 0`.
inline Point_cloud_d sample_klein_bottle(std::size_t n, double R, double r, std::uint64_t seed)
{
  CGAL_precondition(R > r && r > 0);
  internal::Random_source random(seed);
  Point_cloud_d cloud(4);
  cloud.reserve(n);
  const double two_pi = 6.283185307179586476925;
  while(cloud.size() < n) {
    double u = random.uniform(0., two_pi), v = random.uniform(0., two_pi);
    // Area element r sqrt((R + r cos v)^2 + (r sin v / 2)^2), largest at v = 0.
    double a = R + r * std::cos(v), b = 0.5 * r * std::sin(v);
    if(random.uniform() * (R + r) > std::sqrt(a * a + b * b)) continue;
    double p[4] = {a * std::cos(u), a * std::sin(u), r * std::sin(v) * std::cos(u / 2), r * std::sin(v) * std::sin(u / 2)};
    cloud.push_back(p);
  }
  return cloud;
}

/// \ingroup PkgSimplicialComplexDSamples
/// `n` rotations uniformly distributed (for the Haar measure) on SO(3), each
/// written as its 3x3 matrix row by row: a 3-manifold in R^9 (homeomorphic to RP^3).
inline Point_cloud_d sample_SO3(std::size_t n, std::uint64_t seed)
{
  internal::Random_source random(seed);
  Point_cloud_d cloud(9);
  cloud.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    double w, x, y, z, norm;
    do {
      w = random.normal(); x = random.normal(); y = random.normal(); z = random.normal();
      norm = std::sqrt(w * w + x * x + y * y + z * z);
    } while(norm < 1e-12);
    w /= norm; x /= norm; y /= norm; z /= norm;
    double m[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
                   2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
                   2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
    cloud.push_back(m);
  }
  return cloud;
}

/// \ingroup PkgSimplicialComplexDSamples
/// The image of `points` (in R^d) under a random isometric embedding into
/// R^`D`: a random orthogonal transformation of R^D (Haar distributed)
/// applied to the points padded with zeros.
/// \pre `D >= points.dimension()`.
inline Point_cloud_d random_isometric_embedding(const Point_cloud_d& points, std::size_t D, std::uint64_t seed)
{
  const std::size_t d = points.dimension();
  CGAL_precondition(D >= d);
  internal::Random_source random(seed);
  Eigen::MatrixXd gaussian(static_cast<Eigen::Index>(D), static_cast<Eigen::Index>(D));
  for(Eigen::Index j = 0; j < gaussian.cols(); ++j)
    for(Eigen::Index i = 0; i < gaussian.rows(); ++i) gaussian(i, j) = random.normal();
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(gaussian);
  Eigen::MatrixXd Q = qr.householderQ();
  // Sign-fix the columns by R's diagonal so that Q is Haar-distributed.
  for(Eigen::Index j = 0; j < Q.cols(); ++j)
    if(qr.matrixQR()(j, j) < 0) Q.col(j) = -Q.col(j);
  Point_cloud_d cloud(D);
  cloud.reserve(points.size());
  Eigen::VectorXd image(static_cast<Eigen::Index>(D));
  for(std::size_t i = 0; i < points.size(); ++i) {
    Eigen::Map<const Eigen::VectorXd> p(points.point(i), static_cast<Eigen::Index>(d));
    image = Q.leftCols(static_cast<Eigen::Index>(d)) * p;
    cloud.push_back(image.data());
  }
  return cloud;
}

/// \ingroup PkgSimplicialComplexDSamples
/// `points` with independent Gaussian noise of standard deviation `sigma` added to every coordinate.
inline Point_cloud_d add_gaussian_noise(const Point_cloud_d& points, double sigma, std::uint64_t seed)
{
  internal::Random_source random(seed);
  Point_cloud_d cloud(points.dimension());
  cloud.reserve(points.size());
  std::vector<double> p(points.dimension());
  for(std::size_t i = 0; i < points.size(); ++i) {
    for(std::size_t j = 0; j < p.size(); ++j) p[j] = points.coordinate(i, j) + sigma * random.normal();
    cloud.push_back(p);
  }
  return cloud;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_SAMPLES_H
