#pragma once
// A one-row image for the fusion's rules: per pixel a geometry label, the colour's label and
// reason, and a grey radiance, fused with FuseSkyMask. Constructed rows give the answers by hand.
#include <cstdint>

#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome::test {

struct FusionRow {
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance;

  /// `n` pixels the geometry cannot tell and the colour calls dark, all of grey `value`.
  explicit FusionRow(int n, float value = 1.0f) : radiance(n, 1) {
    colour.width_px = geometry.width_px = n;
    colour.height_px = geometry.height_px = 1;
    colour.labels.assign(n, static_cast<std::uint8_t>(MaskLabel::kNotSky));
    colour.reasons.assign(n, static_cast<std::uint8_t>(MaskReason::kDark));
    geometry.labels.assign(n, static_cast<std::uint8_t>(GeometryLabel::kUnknown));
    radiance.rgb.assign(3 * n, value);
  }
  void Set(int x, GeometryLabel g, MaskLabel label, MaskReason reason) {
    geometry.labels[x] = static_cast<std::uint8_t>(g);
    colour.labels[x] = static_cast<std::uint8_t>(label);
    colour.reasons[x] = static_cast<std::uint8_t>(reason);
  }
  void Set(int x, GeometryLabel g, MaskLabel label, MaskReason reason, float value) {
    Set(x, g, label, reason);
    for (int c = 0; c < 3; ++c) radiance.rgb[3 * x + c] = value;
  }
  SkyMask Fuse(const FusionOptions& options, FusionCounts* counts = nullptr) const {
    return FuseSkyMask(colour, geometry, counts, &radiance, options);
  }
};

}  // namespace skydome::test
