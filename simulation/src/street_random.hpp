#pragma once
// Portable, seeded random numbers for the synthetic world. std::*_distribution is not the same
// across standard libraries, so the uniform and normal draws are written out here: a seed gives
// the same world on every platform and build.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace skydome::street_random {

/// SplitMix64's finaliser: a good 64-bit mix, also usable as a counter-based generator.
inline std::uint64_t Mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Uniform in (0, 1) from 64 random bits (never 0, so log() is safe).
inline double UnitFromBits(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

/// A sequential generator (SplitMix64).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(Mix(seed ^ 0x5DEECE66Dull)) {}
  std::uint64_t Next() {
    state_ += 0x9E3779B97F4A7C15ull;
    return Mix(state_);
  }
  double Uniform() { return UnitFromBits(Next()); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Integer in [lo, hi].
  int UniformInt(int lo, int hi) { return lo + static_cast<int>(Uniform() * (hi - lo + 1) - 1e-12); }
  bool Bernoulli(double p) { return Uniform() < p; }
  /// Standard normal (Box-Muller, one value per call).
  double Normal() {
    const double u1 = Uniform(), u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  /// A child generator for a sub-stream, so adding draws in one part leaves the others as they were.
  Rng Fork(std::uint64_t stream) const { return Rng(Mix(state_ ^ Mix(stream + 0x1234567ull))); }

 private:
  std::uint64_t state_;
};

/// Counter-based draws: the value depends on (seed, index, stream) alone, whatever the order.
inline double UniformAt(std::uint64_t seed, std::uint64_t index, std::uint64_t stream) {
  return UnitFromBits(Mix(Mix(seed ^ (stream * 0xD1B54A32D192ED03ull)) ^ index));
}
inline double NormalAt(std::uint64_t seed, std::uint64_t index, std::uint64_t stream) {
  const double u1 = UniformAt(seed, index, 2 * stream + 1000), u2 = UniformAt(seed, index, 2 * stream + 1001);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace skydome::street_random
