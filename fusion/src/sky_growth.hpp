#pragma once
// Internal to geometry_fusion.cpp: sky grown from the geometry's open sky into the unknown
// (docs/geometry_masks.md, "Sky grown into the unknown"). Where the data cannot tell (beyond
// the scanner's reach, over a wall top the top beam cut, over ground no beam saw) the colour
// decides, and eq. 1 throws away the dark and bloomed sky there as everywhere. The sky is one
// smooth region: unknown pixels that are plausibly sky and joined to sky the geometry vouches
// for through steps without an edge are that sky; a roof line or a wall neither source saw
// stands out of it by its colour or by the step at its edge.
#include <cstdint>
#include <vector>

#include "skydome/core/linear_image.hpp"

namespace skydome::fusion_internal {

/// Per pixel: 2 a seed (sky the geometry vouches for), 1 a pixel the growth may take (unknown,
/// plausibly sky), 0 neither.
enum class GrowthRole : std::uint8_t { kNone = 0, kCandidate = 1, kSeed = 2 };

/// 1 where a candidate is 4-connected to a seed through candidates, each step between two
/// pixels whose brightest channels differ by at most `max_step` of the larger (`radiance` given
/// and `max_step` > 0; else every step is taken). Seeds are not marked. The reachable set does
/// not depend on the order of the search: the result is deterministic.
std::vector<std::uint8_t> GrowFromSeeds(const std::vector<GrowthRole>& roles, int width_px, int height_px,
                                        const LinearImage* radiance, double max_step);

/// Per pixel, (max - min) / max of the brightest channel over its 3x3 neighbourhood (clipped at
/// the image's border; 1 where all are dark): the sky's is its noise, a few per cent; a textured
/// wall's, tens of per cent.
std::vector<float> LocalSpread(const LinearImage& radiance);

}  // namespace skydome::fusion_internal
