#pragma once
// The fusion of an image's colour mask with its geometry labels (issue 5, docs/geometry_masks.md):
// - geometry solid (building, dense vegetation, ground, other, margin): not sky, whatever the
//   colour says (bright walls and windows pass eq. 1);
// - geometry open sky: sky even where eq. 1 fails (dark clouds, bloom-reddened sky): the colour's
//   label where it says sky, else cloud; but never where the pixel is overexposed or in its bloom
//   radius (its values are not the sky's);
// - unknown, foliage (sky through leaves) and not cast: the colour mask as it is.
#include <cstddef>

#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome {

struct FusionCounts {
  std::size_t made_not_sky = 0;  ///< colour said sky, geometry solid
  std::size_t made_sky = 0;      ///< colour said not sky, geometry open sky
};

/// The fused mask: labels and reasons as in SkyMask (MaskReason::kGeometry where the geometry
/// removed a pixel), counts recomputed. Throws InputError if the sizes differ.
SkyMask FuseSkyMask(const SkyMask& colour, const GeometryLabels& geometry, FusionCounts* counts = nullptr);

}  // namespace skydome
