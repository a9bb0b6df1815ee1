#include "skydome/fusion/geometry_fusion.hpp"

#include <string>

#include "skydome/core/error.hpp"

namespace skydome {

SkyMask FuseSkyMask(const SkyMask& colour, const GeometryLabels& geometry, FusionCounts* counts) {
  if (colour.width_px != geometry.width_px || colour.height_px != geometry.height_px ||
      colour.labels.size() != geometry.labels.size() || colour.reasons.size() != colour.labels.size()) {
    throw InputError("FuseSkyMask: colour mask " + std::to_string(colour.width_px) + "x" +
                     std::to_string(colour.height_px) + " and geometry labels " + std::to_string(geometry.width_px) +
                     "x" + std::to_string(geometry.height_px) + " differ in size");
  }
  SkyMask fused = colour;
  FusionCounts local;
  for (std::size_t i = 0; i < fused.labels.size(); ++i) {
    const auto g = static_cast<GeometryLabel>(geometry.labels[i]);
    const bool colour_sky = IsSky(static_cast<MaskLabel>(colour.labels[i]));
    const auto reason = static_cast<MaskReason>(colour.reasons[i]);
    if (IsSolid(g)) {
      if (colour_sky) ++local.made_not_sky;
      fused.labels[i] = static_cast<std::uint8_t>(MaskLabel::kNotSky);
      // Keep the colour's own reason where it already said not sky for a radiometric or
      // horizon reason; otherwise the geometry is why.
      if (colour_sky || reason == MaskReason::kDark || reason == MaskReason::kColour ||
          reason == MaskReason::kMorphology) {
        fused.reasons[i] = static_cast<std::uint8_t>(MaskReason::kGeometry);
      }
    } else if (g == GeometryLabel::kOpenSky && !colour_sky) {
      if (reason == MaskReason::kDark || reason == MaskReason::kColour || reason == MaskReason::kMorphology) {
        fused.labels[i] = static_cast<std::uint8_t>(MaskLabel::kCloud);
        fused.reasons[i] = static_cast<std::uint8_t>(MaskReason::kNone);
        ++local.made_sky;
      }
    }
  }
  fused.label_counts = {};
  fused.reason_counts = {};
  for (std::size_t i = 0; i < fused.labels.size(); ++i) {
    ++fused.label_counts.at(fused.labels[i]);
    ++fused.reason_counts.at(fused.reasons[i]);
  }
  if (counts != nullptr) *counts = local;
  return fused;
}

}  // namespace skydome
