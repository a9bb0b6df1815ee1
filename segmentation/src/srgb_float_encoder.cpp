// SrgbEncode to float without pow (srgb_float_encoder.hpp).
#include "srgb_float_encoder.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include "skydome/segmentation/colour_tests.hpp"

namespace skydome {
SrgbFloatEncoder::SrgbFloatEncoder() : bins_(static_cast<std::size_t>(kBinades) << kBinBits) {
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    const auto bits = static_cast<std::uint32_t>(((kLowestBiasedExponent + (i >> kBinBits)) << 23) |
                                                 ((i & ((1u << kBinBits) - 1)) << (23 - kBinBits)));
    const double start = std::bit_cast<float>(bits);
    bins_[i] = {std::pow(start, kExponent), 1.0 / start};
  }
}

const SrgbFloatEncoder& SrgbFloatEncoder::Get() {
  static const SrgbFloatEncoder encoder;
  return encoder;
}

}  // namespace skydome
