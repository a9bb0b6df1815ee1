#pragma once
// Internal to geometry_fusion.cpp: the band just inside a building's silhouette as the geometry
// draws it (docs/geometry_masks.md, "The silhouette's overhang, session 18"). The geometry's
// solid is wider than the building it stands for: a lidar disc reaches up to its radius (0.6 m
// at most, about one point spacing) past the last scanned point, the wall hulls reach 0.5 m
// past a cell's points, and the city model's LoD2 roofs are placed within +-0.5 m. Seen from
// the street that is a band of a few pixels of sky along every roofline, labelled building,
// inside the safety margin (which lies outside the silhouette).
#include <array>
#include <cstdint>
#include <vector>

#include "skydome/core/linear_image.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome::fusion_internal {

/// Per pixel, for building pixels, the 4-connected distance in pixels through building pixels
/// to the nearest pixel outside the silhouette (open sky, unknown, foliage, margin): 1 on a
/// building pixel beside one, up to `max_depth_px`; 0 on
/// every other pixel and on building pixels deeper than that. Deterministic (a breadth-first
/// search by layers). Throws InputError if `max_depth_px` is outside 0..255.
std::vector<std::uint8_t> SolidEdgeDepthPx(const GeometryLabels& geometry, int max_depth_px);

/// 1 on the sky pixels of `fused` (every sky label) whose 4-connected sky component holds at least
/// `min_pixels` pixels, 0 elsewhere: the sky itself, not a pane that mirrors it taken as sky
/// between its frames. Deterministic (OpenCV's connected components).
std::vector<std::uint8_t> LargeSkyComponents(const SkyMask& fused, std::size_t min_pixels);

/// The sky beside each pixel: the means over the sky pixels of `fused` (every sky label) within
/// the (2 radius_px + 1)^2 square around it (clipped at the border) of the brightest
/// white-balanced channel and of the blue share B / (R + G + B); NaN where fewer than
/// `min_pixels` are sky. Against it a pane that mirrors the sky (at 0.35-0.6 of its brightness)
/// and a grey roof in the glare stand out.
struct LocalSky {
  std::vector<float> brightness;
  std::vector<float> blue_share;
};

/// LocalSky of `fused` over `radiance`. Exact sums (integral images in double): deterministic.
/// Throws InputError if the sizes differ or radius_px is outside 0..255.
LocalSky LocalSkyAround(const SkyMask& fused, const LinearImage& radiance, const std::array<double, 3>& white_balance,
                        int radius_px, std::size_t min_pixels);

}  // namespace skydome::fusion_internal
