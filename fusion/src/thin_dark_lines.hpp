#pragma once
// Internal to geometry_fusion.cpp: thin dark structures in the sky that the rules would take as
// sky (docs/geometry_masks.md, "Thin dark lines in the sky, session 17"). A cable, a mast or a
// pole 1-3 px wide that neither source holds (or that the discs' chain misses between sub-rays)
// is open sky or unknown to the geometry; eq. 1 refuses it as dark, or as bloom where it crosses
// clipped sky, and the overturns give it back. The sky is smooth at that scale (its gradients,
// the bloom's falloff from a clip, a cloud's edge are ramps or steps), so a pixel darker than the
// sky on both sides of it along one direction is a thing in front of the sky.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "skydome/core/linear_image.hpp"

namespace skydome::fusion_internal {

struct ThinDarkLineOptions {
  /// The pixel's brightest white-balanced channel is below (1 - min_contrast) x the darker of
  /// the two sides' brightest pixel.
  double min_contrast = 0.25;
  /// Each side is read from 1 to `max_half_width_px` pixels away: lines up to that wide are
  /// found whole, one pixel wider only in their middle (2: 2 px wholly, the middle of 3 px).
  int max_half_width_px = 2;
};

/// 1 where the pixel is a thin dark line across the image along one of the four directions
/// (horizontal, vertical, both diagonals): darker by `min_contrast` than the brightest pixel
/// within `max_half_width_px` on each side of it across the line. Pixels nearer the border than
/// that along a direction are not tested along it. `width_px` x `height_px` must match `radiance`.
std::vector<std::uint8_t> ThinDarkLines(const LinearImage& radiance, int width_px, int height_px,
                                        const std::array<double, 3>& white_balance,
                                        const ThinDarkLineOptions& options);

}  // namespace skydome::fusion_internal
