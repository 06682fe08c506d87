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
/// `n` points on the flat torus T^2 of unit circles in R^4 whose density varies
/// with the first angle `a` as `1 + (ratio - 1) (1 - cos a) / 2`: `ratio` times
/// denser at `a = pi` than at `a = 0`, to test rules against a density gradient.
/// \pre `ratio >= 1`.
inline Point_cloud_d sample_flat_torus_with_density_gradient(std::size_t n, double ratio, std::uint64_t seed)
{
  CGAL_precondition(ratio >= 1);
  internal::Random_source random(seed);
  Point_cloud_d cloud(4);
  cloud.reserve(n);
  const double two_pi = 6.283185307179586476925;
  while(cloud.size() < n) {
    const double a = random.uniform(0., two_pi), b = random.uniform(0., two_pi);
    if(random.uniform() * ratio > 1 + (ratio - 1) * (1 - std::cos(a)) / 2) continue;
    const double p[4] = {std::cos(a), std::sin(a), std::cos(b), std::sin(b)};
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

namespace internal {

// The double torus as the zero set of a smooth minimum (width 0.15) of two
// tori of revolution, major radius 1 and minor 0.4, centered at x = -1.15 and
// x = 1.15 (their tubes cross at an angle: tangent rings would leave a thin
// gap, a reach far below the tubes'); `gradient` receives its gradient.
inline double double_torus_function(const double* p, double* gradient)
{
  double value[2], grad[2][3];
  for(int t = 0; t < 2; ++t) {
    const double x = p[0] - (t == 0 ? -1.15 : 1.15), q = std::sqrt(x * x + p[1] * p[1]) + 1e-300;
    value[t] = (q - 1) * (q - 1) + p[2] * p[2] - 0.4 * 0.4;
    grad[t][0] = 2 * (q - 1) * x / q;
    grad[t][1] = 2 * (q - 1) * p[1] / q;
    grad[t][2] = 2 * p[2];
  }
  const double width = 0.15, m = (std::min)(value[0], value[1]);
  const double e0 = std::exp(-(value[0] - m) / width), e1 = std::exp(-(value[1] - m) / width);
  for(int c = 0; c < 3; ++c) gradient[c] = (e0 * grad[0][c] + e1 * grad[1][c]) / (e0 + e1);
  return m - width * std::log(e0 + e1);
}

} // namespace internal

/// \ingroup PkgSimplicialComplexDSamples
/// `n` points on a double torus (a closed orientable surface of genus 2) in
/// R^3: two tori of revolution (major radius 1, minor radius 0.4, centers
/// 2.3 apart) side by side, blended where they meet. The points are uniform in a shell of
/// half-width 0.01 about the surface, then moved onto it along the gradient,
/// so that their density is nearly uniform for the area.
inline Point_cloud_d sample_double_torus(std::size_t n, std::uint64_t seed)
{
  internal::Random_source random(seed);
  Point_cloud_d cloud(3);
  cloud.reserve(n);
  double g[3];
  while(cloud.size() < n) {
    double p[3] = {random.uniform(-2.8, 2.8), random.uniform(-1.6, 1.6), random.uniform(-0.6, 0.6)};
    double f = internal::double_torus_function(p, g);
    double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
    if(!(std::abs(f) < 0.01 * std::sqrt(g2))) continue;
    for(int step = 0; step < 20 && std::abs(f) > 1e-14; ++step) {
      for(int c = 0; c < 3; ++c) p[c] -= f / g2 * g[c];
      f = internal::double_torus_function(p, g);
      g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
    }
    if(std::abs(f) < 1e-12) cloud.push_back(p);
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
