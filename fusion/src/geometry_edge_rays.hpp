#pragma once
// Internal to geometry_labels.cpp: the edge rays (GeometryLabelOptions::edge_rays). With one ray
// per pixel the centre alone decides whether a pixel is solid, so a pixel an edge runs through is
// sky or wall by where its centre falls; four sub-rays call it solid if any of them hits. The
// edge rays cast those four only where the centre rays put a solidity boundary, and label the
// pixels there as rays_per_pixel 4 would (docs/performance.md, "Edge rays").
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace skydome::fusion_internal {

/// Indices k (ascending) into `pixels` of the pixels at a solidity boundary: pixel k lies at
/// row-major index pixels[k] (ascending) of a width_px x height_px image, solid[k] says whether
/// its rays met a solid; it is at the boundary when one of its 4-neighbours is a cast pixel of
/// the other kind. Neighbours not cast (outside the lens, below the horizon) count as neither.
std::vector<std::size_t> SolidityBoundaryPixels(std::span<const std::size_t> pixels,
                                                std::span<const std::uint8_t> solid, int width_px, int height_px);

}  // namespace skydome::fusion_internal
