// SrgbEncode to float without pow (srgb_float_encoder.hpp).
#include "srgb_float_encoder.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include "skydome/segmentation/colour_tests.hpp"

namespace skydome {
namespace {

constexpr double kExponent = 1.0 / 2.4;  // as SrgbEncode's
constexpr double kLinearTop = 0.0031308;  // at and below it, SrgbEncode is linear: no pow
// The table covers the binades [2^-9, 2^0]: 2^-9 < kLinearTop, and 1 is the largest input.
constexpr int kLowestBiasedExponent = 127 - 9;
constexpr int kBinades = 10;
constexpr int kBinBits = 10;
constexpr double kTolerance = 1e-13;  // far above the table's and pow's errors (~1e-15)

// (1 + d)^a - 1 to the fourth order, for |d| < 2^-10: the fifth term is below 1e-16 of it.
double SeriesMinusOne(double d) {
  constexpr double c1 = kExponent, c2 = c1 * (kExponent - 1) / 2, c3 = c2 * (kExponent - 2) / 3,
                   c4 = c3 * (kExponent - 3) / 4;
  return d * (c1 + d * (c2 + d * (c3 + d * c4)));
}

}  // namespace

SrgbFloatEncoder::SrgbFloatEncoder() : bins_(static_cast<std::size_t>(kBinades) << kBinBits) {
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    const auto bits = static_cast<std::uint32_t>(((kLowestBiasedExponent + (i >> kBinBits)) << 23) |
                                                 ((i & ((1u << kBinBits) - 1)) << (23 - kBinBits)));
    const double start = std::bit_cast<float>(bits);
    bins_[i] = {std::pow(start, kExponent), 1.0 / start};
  }
}

float SrgbFloatEncoder::operator()(float x) const {
  if (!(x > kLinearTop && x <= 1.0f)) return static_cast<float>(SrgbEncode(x));
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
  const std::size_t i = ((bits >> 23) - kLowestBiasedExponent) << kBinBits | ((bits >> (23 - kBinBits)) & ((1u << kBinBits) - 1));
  const Bin& bin = bins_[i];
  const double start = std::bit_cast<float>(bits & ~((1u << (23 - kBinBits)) - 1));
  const double offset = (static_cast<double>(x) - start) * bin.inverse_start;  // x - start is exact
  const double p = bin.start_pow + bin.start_pow * SeriesMinusOne(offset);
  const double y = 1.055 * p - 0.055;
  const float f = static_cast<float>(y);
  // The midpoints to the floats either side of f (y lies between them); f > 0 here.
  const std::uint32_t fb = std::bit_cast<std::uint32_t>(f);
  const double below = 0.5 * (static_cast<double>(f) + std::bit_cast<float>(fb - 1));
  const double above = 0.5 * (static_cast<double>(f) + std::bit_cast<float>(fb + 1));
  if (y - below > kTolerance && above - y > kTolerance) return f;
  return static_cast<float>(SrgbEncode(x));
}

const SrgbFloatEncoder& SrgbFloatEncoder::Get() {
  static const SrgbFloatEncoder encoder;
  return encoder;
}

}  // namespace skydome
