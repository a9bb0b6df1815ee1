#pragma once
// Internal to geometry_fusion.cpp: dark blue sky under a city model's open sky
// (docs/geometry_masks.md, "City model alone: dark blue sky"). Where a bright or clipped cloud
// sets the image's exposure and its open-sky reference, the blue sky beside it is dark: eq. 1
// calls it dark and the city-only brightness share (0.7 of the reference) refuses it, as it
// refuses the shaded wall of a building the model lacks. The two differ in colour and in shape:
// blue sky is deep blue and one large region; a grey or warm wall is not blue, a wall lit by
// the blue sky alone is far darker than the sky, and a pane of glass mirroring the sky is small.
#include <array>
#include <cstdint>
#include <vector>

#include "skydome/core/linear_image.hpp"

namespace skydome::fusion_internal {

struct DarkBlueSkyOptions {
  double max_warmth = -0.3;               ///< (R - B) / max(R, G, B), white-balanced, at most this
  double min_relative_brightness = 0.2;   ///< brightest channel at least this share of the reference
  double min_component_fraction = 0.01;   ///< 8-connected component of such pixels, share of the image
};

/// 1 where a candidate (1 in `candidates`: open sky refused only for its brightness) is blue
/// (white-balanced warmth at most `max_warmth`), at least `min_relative_brightness` x `reference`
/// bright (brightest white-balanced channel), and lies in an 8-connected component of such pixels
/// of at least `min_component_fraction` of the image's pixels; 0 elsewhere. A NaN reference
/// takes none. Throws InputError if the sizes differ.
std::vector<std::uint8_t> DarkBlueSky(const std::vector<std::uint8_t>& candidates, int width_px, int height_px,
                                      const LinearImage& radiance, const std::array<double, 3>& white_balance,
                                      double reference, const DarkBlueSkyOptions& options);

}  // namespace skydome::fusion_internal
