// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Seeded random numbers that are the same on every platform: std::mt19937_64
// is specified bit for bit, while the standard distributions are not.

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_RANDOM_SOURCE_H
#define CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_RANDOM_SOURCE_H

#include <cmath>
#include <cstdint>
#include <random>

namespace CGAL {
namespace Simplicial_complex_d {
namespace internal {

// A seed for stream (a, b) of a run seeded with `seed` (SplitMix64
// finalizer): per-item streams make results independent of the order in
// which items are processed, hence of the thread schedule.
inline std::uint64_t mixed_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0)
{
  std::uint64_t z = seed;
  for(std::uint64_t x : {a, b}) {
    z += 0x9e3779b97f4a7c15ULL + x;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
  }
  return z;
}

class Random_source
{
public:
  explicit Random_source(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1), 53 random bits.
  double uniform() { return double(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }

  // Standard normal, by the Box-Muller transform.
  double normal()
  {
    if(has_spare_) { has_spare_ = false; return spare_; }
    double u = 1. - uniform(), v = uniform();  // u in (0, 1]
    double r = std::sqrt(-2. * std::log(u)), a = 6.283185307179586476925 * v;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

private:
  std::mt19937_64 engine_;
  double spare_ = 0.;
  bool has_spare_ = false;
};

} // namespace internal
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_INTERNAL_RANDOM_SOURCE_H
