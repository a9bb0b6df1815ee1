#include "dim_colour_sky.hpp"

#include <algorithm>
#include <cmath>

#include "skydome/segmentation/mask_labels.hpp"

namespace skydome::fusion_internal {

namespace {

// The labels under which the colour's sky stands as the colour said it (geometry_labels.hpp).
bool ColourDecides(GeometryLabel g) {
  return g == GeometryLabel::kUnknown || g == GeometryLabel::kFoliage || g == GeometryLabel::kMargin;
}

}  // namespace

SkyMask RefuseDimColourSky(const SkyMask& colour, const GeometryLabels& geometry, const LinearImage& radiance,
                           const FusionOptions& options, std::size_t* refused) {
  SkyMask out = colour;
  std::size_t n = 0;
  if (!std::isnan(options.segment_sky_brightness)) {
    const double floor = options.open_sky_min_segment_share * options.segment_sky_brightness;
    for (std::size_t i = 0; i < out.labels.size(); ++i) {
      if (!IsSky(static_cast<MaskLabel>(out.labels[i])) || !ColourDecides(static_cast<GeometryLabel>(geometry.labels[i]))) {
        continue;
      }
      const float* v = &radiance.rgb[3 * i];
      if (std::max({v[0], v[1], v[2]}) >= floor) continue;
      out.labels[i] = static_cast<std::uint8_t>(MaskLabel::kNotSky);
      out.reasons[i] = static_cast<std::uint8_t>(MaskReason::kDark);
      ++n;
    }
  }
  if (refused != nullptr) *refused = n;
  return out;
}

}  // namespace skydome::fusion_internal
