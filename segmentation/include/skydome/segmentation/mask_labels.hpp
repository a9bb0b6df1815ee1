#pragma once
// The values of a mask (CONTRACT.md: OUT/masks/<image>.png, 8-bit, 0 not sky, non-zero naming the
// label) and, kept apart, why a pixel is 0: for reports and previews, never written to the mask.
#include <array>
#include <cstdint>
#include <string>

namespace skydome {

/// The value a mask PNG holds per pixel.
enum class MaskLabel : std::uint8_t {
  kNotSky = 0,   ///< not taken as sky (see MaskReason for why)
  kCloud = 1,    ///< sky by eq. 1 (sky + cloud) but not blue by eq. 2: cloud, haze, white sky
  kBlueSky = 2,  ///< sky by eq. 1 and blue sky by eq. 2: the pixels a clear-sky model is fitted on
  /// Fused masks only: sky by the geometry (open sky) whose radiance is not used, because the
  /// colour mask's radiometric reason (kept in MaskReason: the bloom) says its values are not the
  /// sky's. Sky in the mask (scored as sky), left out of the fit, the veil and the dome.
  kSkyNotMeasured = 3,
};
inline constexpr int kMaskLabelCount = 4;

/// Why a pixel is kNotSky (or, for kSkyNotMeasured, why its radiance is not used); kNone for the
/// other sky pixels. Tested in this order, the first that applies wins.
enum class MaskReason : std::uint8_t {
  kNone = 0,             ///< the pixel is sky
  kNoRay = 1,            ///< outside the lens's image circle (elevation NaN)
  kBelowHorizon = 2,     ///< its ray points below the horizon elevation
  kOverexposed = 3,      ///< a channel clipped (flagged on stored values, before flat-field)
  kBloom = 4,            ///< within the bloom radius of an overexposed pixel
  kDark = 5,             ///< max(R, G, B) at or below c_min (eq. 1, second half)
  kColour = 6,           ///< (R - B) / (max - min) at or above c_b (eq. 1, first half)
  kMorphology = 7,       ///< passed the colour tests, removed by opening or as a small component
  kGeometry = 8,         ///< fused masks only: the geometry says solid (fusion/geometry_fusion.hpp)
};
inline constexpr int kMaskReasonCount = 9;

/// "not_sky", "cloud", "blue_sky", "sky_not_measured".
std::string ToString(MaskLabel label);
/// "none", "no_ray", "below_horizon", "overexposed", "bloom", "dark", "colour", "morphology",
/// "geometry".
std::string ToString(MaskReason reason);

/// True for the labels that count as sky (every non-zero one).
inline constexpr bool IsSky(MaskLabel label) { return label != MaskLabel::kNotSky; }

/// True for the sky labels whose radiance the fit, the veil and the dome take (cloud, blue sky).
inline constexpr bool IsMeasuredSky(MaskLabel label) {
  return label == MaskLabel::kCloud || label == MaskLabel::kBlueSky;
}

}  // namespace skydome
