#pragma once
// Counter-based random numbers for the sensor's noise: every draw is a pure function of
// (seed, image, pixel, channel, draw number), so the noise of a pixel does not depend on the thread
// count or on the order in which pixels are visited.
#include <cstdint>

namespace skydome {

/// SplitMix64's finaliser (Steele, Lea and Flood 2014): a bijective 64-bit mix.
std::uint64_t SplitMix64(std::uint64_t x);

/// The random stream of one (seed, image, pixel, channel): draw k is SplitMix64 of a key mixed
/// from all four and k. Cheap to make, so one is made per pixel and channel.
class CounterRng {
 public:
  CounterRng(std::uint64_t seed, std::uint64_t image_index, std::uint64_t pixel_index, std::uint32_t channel);

  /// The next 64 random bits.
  std::uint64_t NextBits();
  /// Uniform in the open interval (0, 1), 53 bits.
  double NextUniform();
  /// Standard normal (Box-Muller, both uniforms from this stream).
  double NextNormal();

 private:
  std::uint64_t key_;
  std::uint64_t draw_ = 0;
};

/// A Poisson count of mean `mean` (>= 0): exact inversion below a mean of 64, above it the normal
/// approximation N(mean, mean) rounded to an integer and kept >= 0 (its skewness, 1/sqrt(mean),
/// is then under 0.125).
double SamplePoisson(double mean, CounterRng& rng);

}  // namespace skydome
