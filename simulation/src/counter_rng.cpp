#include "skydome/simulation/counter_rng.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skydome {

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

CounterRng::CounterRng(std::uint64_t seed, std::uint64_t image_index, std::uint64_t pixel_index,
                       std::uint32_t channel) {
  // Chained mixing: each field goes through the bijection before the next joins, so two keys that
  // differ in any field differ in the whole word.
  std::uint64_t k = SplitMix64(seed);
  k = SplitMix64(k ^ image_index);
  k = SplitMix64(k ^ pixel_index);
  key_ = SplitMix64(k ^ channel);
}

std::uint64_t CounterRng::NextBits() { return SplitMix64(key_ ^ SplitMix64(draw_++)); }

double CounterRng::NextUniform() { return (static_cast<double>(NextBits() >> 11) + 0.5) * 0x1.0p-53; }

double CounterRng::NextNormal() {
  const double u1 = NextUniform();
  const double u2 = NextUniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double SamplePoisson(double mean, CounterRng& rng) {
  if (mean <= 0.0) return 0.0;
  if (mean >= 64.0) return std::max(0.0, std::round(mean + std::sqrt(mean) * rng.NextNormal()));
  // Inversion by sequential search; exp(-64) is far above the double's underflow.
  const double u = rng.NextUniform();
  double p = std::exp(-mean);
  double cdf = p;
  double k = 0.0;
  while (u > cdf && k < 1000.0) {
    k += 1.0;
    p *= mean / k;
    cdf += p;
  }
  return k;
}

}  // namespace skydome
