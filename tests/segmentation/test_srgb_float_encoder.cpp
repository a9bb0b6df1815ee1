// The table-and-series sRGB encoder against std::pow's SrgbEncode, the reference, bit for bit:
// every float of the binades at both ends of its table (the linear part's end lies in the
// lowest), a million more drawn over all floats in [0, 1], and the values outside it.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "../../segmentation/src/srgb_float_encoder.hpp"
#include "skydome/segmentation/colour_tests.hpp"

namespace skydome {
namespace {

float Reference(float x) { return static_cast<float>(SrgbEncode(x)); }

// Compares bits, so that a NaN would have to match a NaN.
void ExpectSameFrom(std::uint32_t first_bits, std::uint32_t end_bits) {
  const SrgbFloatEncoder& encode = SrgbFloatEncoder::Get();
  std::size_t differing = 0;
  for (std::uint32_t b = first_bits; b != end_bits; ++b) {
    const float x = std::bit_cast<float>(b);
    differing += std::bit_cast<std::uint32_t>(encode(x)) != std::bit_cast<std::uint32_t>(Reference(x));
  }
  EXPECT_EQ(differing, 0u) << "in [" << std::bit_cast<float>(first_bits) << ", " << std::bit_cast<float>(end_bits) << ")";
}

TEST(SrgbFloatEncoder, EveryFloatOfTheLowestAndHighestBinadesIsPows) {
  ExpectSameFrom(std::bit_cast<std::uint32_t>(0x1p-9f), std::bit_cast<std::uint32_t>(0x1p-8f));  // holds 0.0031308
  ExpectSameFrom(std::bit_cast<std::uint32_t>(0.5f), std::bit_cast<std::uint32_t>(1.0f) + 1);   // up to 1 itself
}

TEST(SrgbFloatEncoder, AMillionFloatsDrawnOverZeroToOneArePows) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::uint32_t> bits(0, std::bit_cast<std::uint32_t>(1.0f));
  const SrgbFloatEncoder& encode = SrgbFloatEncoder::Get();
  std::size_t differing = 0;
  for (int k = 0; k < 1000000; ++k) {
    const float x = std::bit_cast<float>(bits(rng));
    differing += encode(x) != Reference(x);
  }
  EXPECT_EQ(differing, 0u);
}

TEST(SrgbFloatEncoder, ValuesOutsideZeroToOneAreClampedAsPowsAre) {
  const SrgbFloatEncoder& encode = SrgbFloatEncoder::Get();
  const float inf = std::numeric_limits<float>::infinity();
  for (const float x : {0.0f, -0.0f, -1.0f, -inf, 1.0000001f, 2.0f, 1e30f, inf, std::numeric_limits<float>::denorm_min(),
                        0.0031308f, std::nextafter(0.0031308f, 1.0f), std::nextafter(0.0031308f, 0.0f)}) {
    EXPECT_EQ(encode(x), Reference(x)) << x;
  }
  EXPECT_EQ(encode(1.0f), 1.0f);
  EXPECT_EQ(encode(0.0f), 0.0f);
  // NaN: the clamp passes it on; no value is made up for it.
  EXPECT_EQ(std::isnan(encode(std::nanf(""))), std::isnan(Reference(std::nanf(""))));
}

}  // namespace
}  // namespace skydome
