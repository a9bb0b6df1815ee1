#pragma once
// The paper's colour tests (section 3.1 eq. 1, section 3.2 eq. 2) on one pixel. Which values each
// test reads is part of the test (docs/colour_masks.md):
//  - eq. 1's ratio (R - B) / (max - min) reads white-balanced radiance (relative radiance times
//    the camera's white balance, MaskInputs::white_balance): free of exposure and gain, and neutral
//    where the camera's gains make it so (relative radiance itself is the sensor's colour space).
//  - eq. 1's c_min is a sensor threshold (the paper: "depends on the camera response and its bit
//    depth"): it reads stored values (DN), as a fraction of full scale, so it scales with bit depth.
//  - eq. 2 reads hue and saturation of the white-balanced radiance display-encoded (sRGB transfer curve on the
//    pixel divided by its brightest channel), since Schmitt & Priese's thresholds were set on
//    display images; OpenCV's convention for float images: hue in degrees 0..360, S and V 0..1.
#include <array>

namespace skydome {

/// Eq. 1 and the rule for grey pixels. Defaults tuned on synthetic development seeds and frozen
/// (docs/colour_masks.md, "How the defaults were chosen").
struct SkyColourOptions {
  /// (R - B) / (max - min) must be below this. In [-1, 1]: -1 pure blue-with-red-lowest, 0 red = blue,
  /// 1 red highest and blue lowest (warm walls, soil).
  double c_b = -0.9;
  /// c_min = c_min_fraction * full scale (2^bit_depth - 1 or the camera's saturation): max of the
  /// stored values must be above it.
  double c_min_fraction = 0.30;
  /// Grey rule: where max - min of a pixel is within this fraction of full scale (one noise step at
  /// the sensor, per channel, converted to radiance) eq. 1's ratio is 0/0 or noise; such a pixel
  /// passes the ratio test (white and grey clouds are grey) and is sky iff it passes c_min.
  double grey_noise_fraction = 0.0;
  /// Neutral rule: a pixel whose saturation (max - min) / max of the white-balanced radiance (HSV's
  /// S, linear) is at most this passes the ratio test, whatever its hue: a white or grey cloud
  /// that is a little warm has ratio +1 and would fail any c_b. 0: off (the clear regime; under
  /// an overcast regime, sky_regime.hpp, it is on).
  double neutral_saturation_max = 0.0;
  /// Throws InputError naming the field if a value is out of range or not finite.
  void Check() const;
};

/// Eq. 2. Defaults are the paper's.
struct BlueSkyOptions {
  double hue_min_deg = 190.0;
  double hue_max_deg = 240.0;
  double saturation_min = 0.2;
  /// true (default): hue and saturation of the sRGB-encoded pixel (see the header comment);
  /// false: of the linear radiance.
  bool display_encoded = true;
  void Check() const;
};

/// What eq. 1 decides for one pixel.
enum class SkyTestResult { kSky, kDark, kColour };

/// One pixel through eq. 1. `radiance` is relative radiance R, G, B; `dn` the same pixel's stored
/// values (radiance times white balance, exposure, gain and flat-field); `grey_noise_radiance` the
/// grey tolerance in radiance units (see SkyMask). c_min is tested first.
SkyTestResult EvaluateSkyTest(const std::array<float, 3>& radiance, const std::array<float, 3>& dn,
                              double c_min_dn, double grey_noise_radiance,
                              const SkyColourOptions& options);

/// Hue (degrees, 0..360) and saturation (0..1) the blue-sky test sees for one radiance pixel,
/// computed with OpenCV's cvtColor (RGB2HSV on float); black gives hue 0, saturation 0.
struct HueSaturation {
  double hue_deg = 0.0;
  double saturation = 0.0;
};
HueSaturation BlueSkyHueSaturation(const std::array<float, 3>& radiance, bool display_encoded);

/// Eq. 2 for one radiance pixel: hue_min < hue < hue_max and saturation > saturation_min.
bool PassesBlueSkyTest(const std::array<float, 3>& radiance, const BlueSkyOptions& options);

/// The sRGB transfer curve (IEC 61966-2-1) of a linear value in [0, 1] (clamped).
double SrgbEncode(double linear);

}  // namespace skydome
