#pragma once
// Internal to geometry_fusion.cpp: the colour's own sky far below the segment's sky, where the
// geometry leaves the colour to decide (docs/geometry_masks.md, "Walls under an overcast deck").
// Under an overcast sky the run's second pass uses eq. 1's cloud-accepting set, which takes any
// grey pixel above 5 % of full scale: a wall the scanner saw only up to its top beam is unknown
// above it, and the set calls it cloud. No wall under an overcast deck is lit like the sky: a
// wall of albedo rho gets at most half the sky's irradiance, so it is at most rho / 2 of the sky,
// while the deck at the horizon is about half the median the cameras see.
#include <cstddef>

#include "skydome/core/linear_image.hpp"
#include "skydome/fusion/geometry_fusion.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome::fusion_internal {

/// `colour` with its sky set to not sky (reason kDark) where the geometry is unknown, foliage or
/// margin and the brightest radiance channel (not white-balanced, as the segment's sky) is below
/// `options.open_sky_min_segment_share` x `options.segment_sky_brightness`, or (with
/// `options.colour_sky_max_spread` > 0) its 3x3 spread among the colour's sky is above that;
/// unchanged where that brightness is NaN (no first pass: the clear regime). `refused`: how many
/// pixels it set; `textured`: of them, by the spread.
SkyMask RefuseDimColourSky(const SkyMask& colour, const GeometryLabels& geometry, const LinearImage& radiance,
                           const FusionOptions& options, std::size_t* refused, std::size_t* textured = nullptr);

}  // namespace skydome::fusion_internal
