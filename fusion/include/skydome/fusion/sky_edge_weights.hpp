#pragma once
// The weight of each sky pixel in the dome by its distance to the edge of the image's sky: the
// pixels next to a wall, a tree or glass mix the sky with what borders it (a mixed pixel, a
// reflection, the flare of a bright edge), and where the images overlap the inner sky of another
// image measures that direction better.
#include <cstdint>
#include <span>
#include <vector>

namespace skydome {

/// The chessboard distance, in pixels, from each pixel to the nearest pixel whose label is not
/// measured sky (IsMeasuredSky: cloud, blue sky): 0 on such a pixel, 1 on the ring touching it (8
/// neighbours), ... . The image's border is not an edge: an image all of measured sky gets
/// `width + height` everywhere. Row-major labels of width_px x height_px; throws InputError when
/// the sizes disagree.
std::vector<int> SkyEdgeDistancesPx(std::span<const std::uint8_t> labels, int width_px, int height_px);

/// The factor on each pixel's dome weight from its distance d (SkyEdgeDistancesPx) for a ramp of
/// `ramp_px` pixels: d / (ramp_px + 1) for d <= ramp_px, 1 beyond; 0 where d = 0 (not measured sky,
/// no sample anyway). ramp_px 0 gives 1 on every sky pixel. `ramp_px` >= 0 (InputError else).
std::vector<float> SkyEdgeWeights(std::span<const std::uint8_t> labels, int width_px, int height_px,
                                  int ramp_px);

}  // namespace skydome
