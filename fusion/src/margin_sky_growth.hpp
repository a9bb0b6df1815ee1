#pragma once
// Internal to geometry_fusion.cpp: the safety margin's colour failures grown from the fused sky
// (docs/geometry_masks.md, "The margin's sky grown from the fused sky, session 17"). Over a
// roofline beyond the scanner's reach the margin is mostly sky (cloudy 105: 24 279 of its 25 773
// evaluated pixels), and there eq. 1 refuses sunlit cloud by its ratio and the dark sky beside it
// as dark, as everywhere; the margin's colour sky is already sky not measured. A wall's edge stands
// out of the sky by the step across it, which the growth does not cross.
#include <cstdint>
#include <vector>

#include "skydome/core/linear_image.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome::fusion_internal {

/// 1 on the candidates (1 in `candidates`: margin pixels the fusion left that pass the
/// plausibility) that are 4-connected to the sky of `fused` (every sky label) through candidates,
/// each step at most `max_step` of the larger brightest channel (GrowFromSeeds); 0 elsewhere.
/// With `measured_seeds_only` only measured sky (kBlueSky, kCloud) seeds the growth.
/// Throws InputError if the sizes differ.
std::vector<std::uint8_t> GrowSkyIntoMargin(const SkyMask& fused, const std::vector<std::uint8_t>& candidates,
                                            const LinearImage* radiance, double max_step,
                                            bool measured_seeds_only);

}  // namespace skydome::fusion_internal
