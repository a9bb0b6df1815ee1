#pragma once
// Internal to segmentation/src: the encoding eq. 2 reads, shared by the one-pixel test and the
// whole-image mask so both see the same numbers.
#include <algorithm>
#include <array>

#include "skydome/segmentation/colour_tests.hpp"
#include "srgb_float_encoder.hpp"

namespace skydome {

/// The pixel divided by its brightest channel, then sRGB-encoded: what a display image of it
/// holds with that channel at full scale. Hue and saturation then depend on the ratios alone,
/// not on exposure. Black stays black.
inline std::array<float, 3> DisplayEncode(const std::array<float, 3>& radiance) {
  const float peak = std::max({radiance[0], radiance[1], radiance[2]});
  if (!(peak > 0.0f)) return {0.0f, 0.0f, 0.0f};
  const SrgbFloatEncoder& encode = SrgbFloatEncoder::Get();
  std::array<float, 3> out{};
  for (int c = 0; c < 3; ++c) out[c] = encode(radiance[c] / peak);
  return out;
}

inline bool InBlueSkyRange(double hue_deg, double saturation, const BlueSkyOptions& options) {
  return hue_deg > options.hue_min_deg && hue_deg < options.hue_max_deg &&
         saturation > options.saturation_min;
}

}  // namespace skydome
