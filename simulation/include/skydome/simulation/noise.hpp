#pragma once
// Seeded, deterministic 2D value noise and its fractal sum (fBm), our own: an integer hash of the
// lattice point and the seed, quintic interpolation between lattice values.
#include <cstdint>

namespace skydome {

/// Value noise in [0, 1]: a hashed value at each integer lattice point, blended by the quintic
/// 6t^5 - 15t^4 + 10t^3 (C2 across cells). The same seed and point give the same bits on every
/// machine (integer hash, IEEE double arithmetic).
double ValueNoise2d(double x, double y, std::uint64_t seed);

/// Fractal Brownian motion: sum_k gain^k noise(R_k (x, y) lacunarity^k) / sum_k gain^k, in [0, 1],
/// each octave rotated (by ~37 deg more than the last) and seeded apart so that the lattice does
/// not line up from one octave to the next.
struct Fbm2d {
  int octaves = 6;
  double lacunarity = 2.0;
  double gain = 0.5;
  std::uint64_t seed = 1;

  double operator()(double x, double y) const;
};

}  // namespace skydome
