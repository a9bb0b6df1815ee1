#include "skydome/fusion/geometry_fusion.hpp"

#include <algorithm>
#include <string>

#include "skydome/core/error.hpp"

namespace skydome {

namespace {

double Chroma(const LinearImage& image, std::size_t i) {
  const float* p = &image.rgb[3 * i];
  const double hi = std::max({p[0], p[1], p[2], 0.0f}), lo = std::max(0.0f, std::min({p[0], p[1], p[2]}));
  return hi > 0 ? (hi - lo) / hi : 0.0;
}

}  // namespace

SkyMask FuseSkyMask(const SkyMask& colour, const GeometryLabels& geometry, FusionCounts* counts,
                    const LinearImage* radiance, const FusionOptions& options) {
  if (radiance != nullptr && radiance->rgb.size() != 3 * colour.labels.size()) {
    throw InputError("FuseSkyMask: the radiance has another size than the mask");
  }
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
      const bool ratio_failure = reason == MaskReason::kColour;
      const bool overturn = reason == MaskReason::kDark || reason == MaskReason::kMorphology ||
                            (ratio_failure && (radiance == nullptr || Chroma(*radiance, i) <= options.open_sky_max_chroma));
      if (overturn) {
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
