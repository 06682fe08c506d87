// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_SAMPLES_WITH_BOUNDARY_H
#define CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_SAMPLES_WITH_BOUNDARY_H

#include <CGAL/Simplicial_complex_d/Manifold_samples.h>

#include <cmath>
#include <cstdint>
#include <vector>

/// \file Manifold_samples_with_boundary.h
/// Seeded random samples of manifolds with boundary, uniform for their
/// volume, with the reproducibility of `Manifold_samples.h`.

namespace CGAL {
namespace Simplicial_complex_d {

/// \ingroup PkgSimplicialComplexDSamples
/// `n` points of the half `k`-sphere of radius `radius` in R^(k+1) whose last coordinate is
/// non-negative: a `k`-ball whose boundary is a `(k-1)`-sphere.
inline Point_cloud_d sample_hemisphere(std::size_t n, std::size_t k, double radius, std::uint64_t seed)
{
  Point_cloud_d cloud = sample_sphere(n, k, radius, seed);
  for(std::size_t i = 0; i < n; ++i) cloud.point_data(i)[k] = std::abs(cloud.point(i)[k]);
  return cloud;
}

/// \ingroup PkgSimplicialComplexDSamples
/// `n` points of the annulus `r_in <= |x| <= r_out` of the plane, in R^2 (`r_in = 0`: a disk).
/// \pre `0 <= r_in < r_out`.
inline Point_cloud_d sample_annulus(std::size_t n, double r_in, double r_out, std::uint64_t seed)
{
  CGAL_precondition(0 <= r_in && r_in < r_out);
  internal::Random_source random(seed);
  Point_cloud_d cloud(2);
  cloud.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    const double r = std::sqrt(random.uniform(r_in * r_in, r_out * r_out)), a = random.uniform(0., 6.283185307179586476925);
    const double p[2] = {r * std::cos(a), r * std::sin(a)};
    cloud.push_back(p);
  }
  return cloud;
}

/// \ingroup PkgSimplicialComplexDSamples
/// `n` points of the cylinder `x^2 + y^2 = radius^2`, `|z| <= half_height`, in R^3 (an annulus).
inline Point_cloud_d sample_cylinder(std::size_t n, double radius, double half_height, std::uint64_t seed)
{
  internal::Random_source random(seed);
  Point_cloud_d cloud(3);
  cloud.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    const double a = random.uniform(0., 6.283185307179586476925);
    const double p[3] = {radius * std::cos(a), radius * std::sin(a), random.uniform(-half_height, half_height)};
    cloud.push_back(p);
  }
  return cloud;
}

/// \ingroup PkgSimplicialComplexDSamples
/// `n` points of the Moebius band of R^3 ((R + t cos(u/2)) cos u, (R + t cos(u/2)) sin u, t sin(u/2)),
/// `|t| <= half_width`: non-orientable, its boundary one circle. \pre `R > half_width > 0`.
inline Point_cloud_d sample_moebius_band(std::size_t n, double R, double half_width, std::uint64_t seed)
{
  CGAL_precondition(R > half_width && half_width > 0);
  internal::Random_source random(seed);
  Point_cloud_d cloud(3);
  cloud.reserve(n);
  while(cloud.size() < n) {
    const double u = random.uniform(0., 6.283185307179586476925), t = random.uniform(-half_width, half_width);
    const double a = R + t * std::cos(u / 2);
    // The area element sqrt(a^2 + t^2/4) is at most R + half_width: rejection makes it uniform.
    if(random.uniform() * (R + half_width) > std::sqrt(a * a + t * t / 4)) continue;
    const double p[3] = {a * std::cos(u), a * std::sin(u), t * std::sin(u / 2)};
    cloud.push_back(p);
  }
  return cloud;
}

/// \ingroup PkgSimplicialComplexDSamples
/// `n` points of the half flat torus of R^4 (cos u, sin u, cos v, sin v) with `u` in [0, pi]:
/// an annulus whose boundary is two circles.
inline Point_cloud_d sample_half_flat_torus(std::size_t n, std::uint64_t seed)
{
  internal::Random_source random(seed);
  Point_cloud_d cloud(4);
  cloud.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    const double u = random.uniform(0., 3.14159265358979323846), v = random.uniform(0., 6.283185307179586476925);
    const double p[4] = {std::cos(u), std::sin(u), std::cos(v), std::sin(v)};
    cloud.push_back(p);
  }
  return cloud;
}

/// \ingroup PkgSimplicialComplexDSamples
/// `n` points of the unit sphere of R^3 without the caps of angular radius `cap_angle` around
/// the three coordinate axes' positive ends: Betti numbers 1 2 0, its boundary three circles.
/// \pre `0 < cap_angle < pi / 4`.
inline Point_cloud_d sample_sphere_with_three_holes(std::size_t n, double cap_angle, std::uint64_t seed)
{
  CGAL_precondition(cap_angle > 0 && cap_angle < 0.785398163397448);
  internal::Random_source random(seed);
  Point_cloud_d cloud(3);
  cloud.reserve(n);
  const double c = std::cos(cap_angle);
  while(cloud.size() < n) {
    double p[3] = {random.normal(), random.normal(), random.normal()};
    const double norm = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if(norm < 1e-12) continue;
    for(double& x : p) x /= norm;
    if(p[0] < c && p[1] < c && p[2] < c) cloud.push_back(p);
  }
  return cloud;
}

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_SAMPLES_WITH_BOUNDARY_H
