#pragma once
// The fusion of an image's colour mask with its geometry labels (issue 5, docs/geometry_masks.md):
// - geometry solid (building, dense vegetation, ground, other, margin): not sky, whatever the
//   colour says (bright walls and windows pass eq. 1);
// - geometry open sky: sky even where eq. 1 fails (dark clouds, bloom-reddened sky): the colour's
//   label where it says sky, else cloud; but never where the pixel is overexposed or in its bloom
//   radius (its values are not the sky's);
// - unknown, foliage (sky through leaves) and not cast: the colour mask as it is.
#include <cstddef>

#include "skydome/core/linear_image.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome {

struct FusionOptions {
  /// Open sky overturns an eq. 1 failure on the colour ratio only where the pixel's chroma
  /// (max - min) / max of its radiance is at most this: bloom and haze warm the sky a little,
  /// but a strongly coloured pixel (a yellow crane the data does not know) is not sky. Failures
  /// on darkness (c_min: dark clouds) are always overturned. Default 0.4.
  double open_sky_max_chroma = 0.4;
};

struct FusionCounts {
  std::size_t made_not_sky = 0;  ///< colour said sky, geometry solid
  std::size_t made_sky = 0;      ///< colour said not sky, geometry open sky
};

/// The fused mask: labels and reasons as in SkyMask (MaskReason::kGeometry where the geometry
/// removed a pixel), counts recomputed. Throws InputError if the sizes differ.
/// `radiance` (the image's relative radiance) is needed for the chroma rule; nullptr: no chroma
/// rule (every ratio failure under open sky is overturned).
SkyMask FuseSkyMask(const SkyMask& colour, const GeometryLabels& geometry, FusionCounts* counts = nullptr,
                    const LinearImage* radiance = nullptr, const FusionOptions& options = {});

}  // namespace skydome
