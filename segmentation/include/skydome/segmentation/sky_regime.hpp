#pragma once
// Which threshold set eq. 1 uses for a segment (docs/colour_masks.md, "Sky regimes"). The clear
// set (SkyColourOptions' defaults) is strict because direct sun makes walls bright and warm; it
// rejects every warm cloud (white-balanced (1, 0.95, 0.86) has ratio +1). A segment in which
// (almost) no pixel is blue light by eq. 2 (neither blue sky nor a surface lit by it) is under
// an overcast regime: no direct sun, no sunlit walls, the sky the brightest and most neutral
// thing in view. There eq. 1 takes a second, cloud-accepting set: pale (the neutral rule) and
// bright enough (c_min). The switch and both sets were chosen on development seeds and frozen.
#include <cstddef>
#include <string>

#include "skydome/segmentation/colour_tests.hpp"

namespace skydome {

enum class SkyRegime { kClear, kOvercast };

/// "clear", "overcast".
std::string ToString(SkyRegime regime);

/// Eq. 1 under an overcast regime (the frozen defaults, docs/colour_masks.md).
SkyColourOptions OvercastColourOptions();

struct SkyRegimeOptions {
  /// Overcast when the blue-light pixels are fewer than this share of the segment's lit pixels
  /// (SkyMask::blue_light_pixels, lit_pixels).
  double overcast_below_blue_share = 0.03;
  SkyColourOptions clear;
  SkyColourOptions overcast = OvercastColourOptions();
  /// Throws InputError naming the field on a share outside [0, 1] or a bad set.
  void Check() const;
};

/// Blue-light pixels and lit pixels (above the horizon, not overexposed) summed over the
/// segment's images (SkyMask::blue_light_pixels, lit_pixels).
struct BlueSkyCount {
  long long blue_light_pixels = 0;
  long long lit_pixels = 0;
  /// blue / lit; 0 when no pixel is lit.
  double Share() const;
};

/// kOvercast when the share is below the switch (and when no pixel is lit: nothing speaks for
/// sunlit walls). Throws InputError on negative counts or blue > lit.
SkyRegime ChooseSkyRegime(const BlueSkyCount& count, const SkyRegimeOptions& options = {});

/// The set of `regime`.
const SkyColourOptions& ColourOptionsFor(SkyRegime regime, const SkyRegimeOptions& options);

}  // namespace skydome
