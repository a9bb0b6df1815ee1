#include "skydome/segmentation/mask_labels.hpp"

namespace skydome {

std::string ToString(MaskLabel label) {
  switch (label) {
    case MaskLabel::kNotSky: return "not_sky";
    case MaskLabel::kCloud: return "cloud";
    case MaskLabel::kBlueSky: return "blue_sky";
    case MaskLabel::kSkyNotMeasured: return "sky_not_measured";
  }
  return "unknown";
}

std::string ToString(MaskReason reason) {
  switch (reason) {
    case MaskReason::kNone: return "none";
    case MaskReason::kNoRay: return "no_ray";
    case MaskReason::kBelowHorizon: return "below_horizon";
    case MaskReason::kOverexposed: return "overexposed";
    case MaskReason::kBloom: return "bloom";
    case MaskReason::kDark: return "dark";
    case MaskReason::kColour: return "colour";
    case MaskReason::kMorphology: return "morphology";
    case MaskReason::kGeometry: return "geometry";
  }
  return "unknown";
}

}  // namespace skydome
