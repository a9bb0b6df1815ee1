#pragma once
// Overexposure: a pixel with any clipped channel (CONTRACT.md). The flags come from the stored
// values (LinearImage::saturated, set before flat-field division: the paper's rosy artifact, a
// clipped blue lifted above an unclipped red by the flat-field, cannot hide there). Around a
// clipped area the sensor blooms: its neighbours are lifted too, so the set is grown by a radius.
#include <cstdint>
#include <vector>

#include "skydome/core/linear_image.hpp"

namespace skydome {

/// 1 where any channel of `image` is flagged saturated, else 0 (one byte per pixel, row-major).
std::vector<std::uint8_t> OverexposedPixels(const LinearImage& image);

/// The pixels within `radius_px` (Euclidean, centre to centre: dx^2 + dy^2 <= r^2) of a non-zero
/// pixel of `mask` (width x height bytes), as 1, others 0. Radius 0 returns the set itself.
/// Throws InputError if the sizes disagree or the radius is negative.
std::vector<std::uint8_t> GrowOverexposure(const std::vector<std::uint8_t>& mask, int width_px,
                                           int height_px, int radius_px);

}  // namespace skydome
