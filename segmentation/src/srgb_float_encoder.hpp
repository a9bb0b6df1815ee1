#pragma once
// Internal to segmentation/src: SrgbEncode of a float, rounded to float, bit for bit, without
// std::pow for all but about one value in 10^4. The colour tests encode three channels of every
// pixel; pow was their largest cost. x^(1/2.4) is taken from a table at the start of x's
// 1/1024-binade bin and a fourth-order series in the offset into it (truncation ~1e-19,
// rounding ~1e-15); where that value lies within 1e-13 of a midpoint between two floats, and
// so might round the other way from pow's, pow decides.
#include <array>
#include <vector>

namespace skydome {

class SrgbFloatEncoder {
 public:
  SrgbFloatEncoder();
  /// static_cast<float>(SrgbEncode(x)) for every float x (NaN, infinities and negatives too).
  float operator()(float x) const;

  /// The one instance (built on first use, thread-safe).
  static const SrgbFloatEncoder& Get();

 private:
  struct Bin {
    double start_pow = 0;  ///< pow(start, 1/2.4)
    double inverse_start = 0;
  };
  std::vector<Bin> bins_;
};

}  // namespace skydome
