#pragma once
// Internal to geometry_fusion.cpp: the checks that open sky vouched for by a city model alone
// must pass (docs/geometry_masks.md, "City model alone"). A city model is incomplete by nature
// (LoD1/LoD2, buildings missing, no trees or cranes), so its open sky is weaker evidence than
// the lidar's, and the colour must agree more.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "skydome/core/linear_image.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome::fusion_internal {

/// The median brightest white-balanced channel of the pixels the geometry labels `label`,
/// bloom left out (its values carry a clipped neighbour's spill). The overexposed ones are left
/// out too unless `censored`; then they count at their stored values: a clipped value is a lower
/// bound of the true one, so the median is never above the true median. NaN when fewer than
/// `min_pixels` (or none).
double MedianBrightness(const SkyMask& colour, const GeometryLabels& geometry, GeometryLabel label,
                        const LinearImage& radiance, const std::array<double, 3>& white_balance,
                        std::size_t min_pixels, bool censored);

/// Per pixel, what the colour says of an open-sky pixel: -1 not counted (not open sky, or
/// overexposed), 0 implausible as sky, 1 sky by the colour or plausibly sky.
using SkyVotes = std::vector<std::int8_t>;

/// 1 where at least `min_share` of the counted pixels (vote >= 0) within the (2 radius + 1)^2
/// window around the pixel say sky (vote 1), 0 elsewhere and where none is counted. The sky is
/// smooth at the pixel scale: a wall the model does not know passes the per-pixel tests only
/// here and there, by its texture and noise, and a sky region passes as a whole.
std::vector<std::uint8_t> NeighbourhoodHolds(const SkyVotes& votes, int width_px, int height_px, int radius_px,
                                             double min_share);

}  // namespace skydome::fusion_internal
