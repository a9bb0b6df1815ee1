#include "skydome/simulation/noise.hpp"

#include <cmath>

namespace skydome {
namespace {

std::uint64_t Mix(std::uint64_t z) {
  // SplitMix64's finaliser: every input bit reaches every output bit.
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double LatticeValue(std::int64_t ix, std::int64_t iy, std::uint64_t seed) {
  const std::uint64_t h = Mix(Mix(seed ^ std::uint64_t(ix) * 0x632be59bd9b4e019ULL) ^
                              std::uint64_t(iy) * 0x8cb92ba72f3d8dd7ULL);
  return double(h >> 11) * (1.0 / 9007199254740992.0);  // 53 bits -> [0, 1)
}

double Quintic(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }

}  // namespace

double ValueNoise2d(double x, double y, std::uint64_t seed) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const auto ix = std::int64_t(fx);
  const auto iy = std::int64_t(fy);
  const double u = Quintic(x - fx);
  const double v = Quintic(y - fy);
  const double a = LatticeValue(ix, iy, seed);
  const double b = LatticeValue(ix + 1, iy, seed);
  const double c = LatticeValue(ix, iy + 1, seed);
  const double d = LatticeValue(ix + 1, iy + 1, seed);
  return (a + (b - a) * u) * (1 - v) + (c + (d - c) * u) * v;
}

double Fbm2d::operator()(double x, double y) const {
  // cos and sin of 37 degrees, fixed constants so that no libm call enters the octave loop.
  constexpr double kCos = 0.79863551004729283;
  constexpr double kSin = 0.60181502315204827;
  double sum = 0, norm = 0, amplitude = 1;
  double px = x, py = y;
  for (int k = 0; k < octaves; ++k) {
    sum += amplitude * ValueNoise2d(px, py, Mix(seed + std::uint64_t(k)));
    norm += amplitude;
    amplitude *= gain;
    const double rx = kCos * px - kSin * py;
    const double ry = kSin * px + kCos * py;
    px = rx * lacunarity + 17.3;
    py = ry * lacunarity - 4.1;
  }
  return norm > 0 ? sum / norm : 0.0;
}

}  // namespace skydome
