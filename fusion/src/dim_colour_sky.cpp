#include "dim_colour_sky.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "skydome/segmentation/mask_labels.hpp"

namespace skydome::fusion_internal {

namespace {

// The labels under which the colour's sky stands as the colour said it (geometry_labels.hpp).
bool ColourDecides(GeometryLabel g) {
  return g == GeometryLabel::kUnknown || g == GeometryLabel::kFoliage || g == GeometryLabel::kMargin;
}

float Brightest(const LinearImage& radiance, std::size_t i) {
  const float* v = &radiance.rgb[3 * i];
  return std::max({v[0], v[1], v[2]});
}

// (max - min) / max of the brightest channel over pixel (x, y) and its 8 neighbours that the
// colour calls sky: a sky pixel beside a wall the colour refused is judged by its sky alone; one
// beside a wall the colour took for cloud, dim or not, by both (a pixel's ring of the deck is lost
// along such walls, and the windows and shadows of a pale wall count to its texture).
double SkySpread(const SkyMask& colour, const LinearImage& radiance, int x, int y) {
  float lo = std::numeric_limits<float>::max(), hi = 0.0f;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int u = x + dx, v = y + dy;
      if (u < 0 || v < 0 || u >= colour.width_px || v >= colour.height_px) continue;
      const std::size_t j = static_cast<std::size_t>(v) * colour.width_px + u;
      if (!IsSky(static_cast<MaskLabel>(colour.labels[j]))) continue;
      lo = std::min(lo, Brightest(radiance, j));
      hi = std::max(hi, Brightest(radiance, j));
    }
  }
  return hi > 0.0f ? (hi - lo) / hi : 0.0;
}

}  // namespace

SkyMask RefuseDimColourSky(const SkyMask& colour, const GeometryLabels& geometry, const LinearImage& radiance,
                           const FusionOptions& options, std::size_t* refused, std::size_t* textured) {
  SkyMask out = colour;
  std::size_t n = 0, n_textured = 0;
  if (!std::isnan(options.segment_sky_brightness)) {
    const double floor = options.open_sky_min_segment_share * options.segment_sky_brightness;
    for (std::size_t i = 0; i < out.labels.size(); ++i) {
      if (!IsSky(static_cast<MaskLabel>(colour.labels[i])) || !ColourDecides(static_cast<GeometryLabel>(geometry.labels[i]))) {
        continue;
      }
      const int x = static_cast<int>(i % colour.width_px), y = static_cast<int>(i / colour.width_px);
      const bool dim = Brightest(radiance, i) < floor;
      const bool rough = !dim && options.colour_sky_max_spread > 0.0 &&
                         SkySpread(colour, radiance, x, y) > options.colour_sky_max_spread;
      if (!dim && !rough) continue;
      out.labels[i] = static_cast<std::uint8_t>(MaskLabel::kNotSky);
      out.reasons[i] = static_cast<std::uint8_t>(MaskReason::kDark);
      ++n;
      n_textured += rough;
    }
  }
  if (refused != nullptr) *refused = n;
  if (textured != nullptr) *textured = n_textured;
  return out;
}

}  // namespace skydome::fusion_internal
