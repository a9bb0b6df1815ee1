#pragma once
// Internal to geometry_fusion.cpp: the speckles the fusion left inside its sky (docs/geometry_masks.md,
// "Speckles inside the fused sky, session 17"). Under the unknown and the margin eq. 1 refuses
// single noisy pixels of a sunlit cloud (dark, by its ratio, or by the morphology's opening), and
// each fails the plausibility on its own noise: cloudy 105's up-left camera, thousands of such
// pixels in a cloud the growth took around them. A thing small enough to sit wholly inside the
// sky is a pixel or two of noise, not a wall; a thin structure the geometry knows is solid.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "skydome/segmentation/sky_mask.hpp"

namespace skydome::fusion_internal {

/// 1 on the candidates (1 in `candidates`: pixels the fusion left that may be taken) that lie in
/// an 8-connected component of candidates of at most `max_pixels` pixels whose every 8-neighbour
/// outside it is sky in `fused` (every sky label; the image's border counts as not sky); 0
/// elsewhere. Deterministic. Throws InputError if the sizes differ.
std::vector<std::uint8_t> SkySpeckles(const SkyMask& fused, const std::vector<std::uint8_t>& candidates,
                                      std::size_t max_pixels);

}  // namespace skydome::fusion_internal
