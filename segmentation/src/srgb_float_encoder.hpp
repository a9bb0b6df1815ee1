#pragma once
// Internal to segmentation/src: SrgbEncode of a float, rounded to float, bit for bit, without
// std::pow for all but about one value in 10^4. The colour tests encode three channels of every
// pixel; pow was their largest cost. x^(1/2.4) is taken from a table at the start of x's
// 1/1024-binade bin and a fourth-order series in the offset into it (truncation ~1e-19,
// rounding ~1e-15); where that value lies within 1e-13 of a midpoint between two floats, and
// so might round the other way from pow's, pow decides.
#include <bit>
#include <cstdint>
#include <vector>

#include "skydome/segmentation/colour_tests.hpp"

namespace skydome {

class SrgbFloatEncoder {
 public:
  SrgbFloatEncoder();
  /// static_cast<float>(SrgbEncode(x)) for every float x (NaN, infinities and negatives too).
  /// Inline: it runs three times per pixel.
  float operator()(float x) const {
    if (!(x > kLinearTop && x <= 1.0f)) return static_cast<float>(SrgbEncode(x));
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
    const std::uint32_t bin_mask = (1u << (23 - kBinBits)) - 1;
    const Bin& bin = bins_[((bits >> 23) - kLowestBiasedExponent) << kBinBits | ((bits >> (23 - kBinBits)) & ((1u << kBinBits) - 1))];
    const double start = std::bit_cast<float>(bits & ~bin_mask);
    const double offset = (static_cast<double>(x) - start) * bin.inverse_start;  // x - start is exact
    const double y = 1.055 * (bin.start_pow + bin.start_pow * SeriesMinusOne(offset)) - 0.055;
    const float f = static_cast<float>(y);
    // The midpoints to the floats either side of f (y lies between them); f > 0 here.
    const std::uint32_t fb = std::bit_cast<std::uint32_t>(f);
    const double below = 0.5 * (static_cast<double>(f) + std::bit_cast<float>(fb - 1));
    const double above = 0.5 * (static_cast<double>(f) + std::bit_cast<float>(fb + 1));
    if (y - below > kTolerance && above - y > kTolerance) return f;
    return static_cast<float>(SrgbEncode(x));
  }

  /// The one instance (built on first use, thread-safe).
  static const SrgbFloatEncoder& Get();

 private:
  static constexpr double kExponent = 1.0 / 2.4;  // as SrgbEncode's
  static constexpr double kLinearTop = 0.0031308;  // at and below it SrgbEncode is linear: no pow
  // The table covers the binades [2^-9, 2^0]: 2^-9 < kLinearTop, and 1 is the largest input.
  static constexpr int kLowestBiasedExponent = 127 - 9;
  static constexpr int kBinades = 10;
  static constexpr int kBinBits = 10;
  static constexpr double kTolerance = 1e-13;  // far above the table's and pow's errors (~1e-15)

  /// (1 + d)^kExponent - 1 to the fourth order, for 0 <= d < 2^-10: the fifth term is below
  /// 1e-16 of it.
  static double SeriesMinusOne(double d) {
    constexpr double c1 = kExponent, c2 = c1 * (kExponent - 1) / 2, c3 = c2 * (kExponent - 2) / 3,
                     c4 = c3 * (kExponent - 3) / 4;
    return d * (c1 + d * (c2 + d * (c3 + d * c4)));
  }

  struct Bin {
    double start_pow = 0;  ///< pow(start, 1/2.4)
    double inverse_start = 0;
  };
  std::vector<Bin> bins_;
};

}  // namespace skydome
