#pragma once
// Vignetting of the lens and the flat-field that undoes it (CONTRACT.md: "the flat-field is a float
// EXR of the image's size, R, G, B channels, 1 where the lens does not darken the image").
#include <array>
#include <vector>

namespace skydome {

/// A cos^4-like falloff: V_c(rho) = (1 + (rho tan(alpha))^2)^(-2 strength scale_c), rho the distance
/// to the image centre ((W-1)/2, (H-1)/2) over the half-diagonal (1 at the corner pixel centres),
/// alpha = corner_angle_deg. With strength 1 this is the natural cos^4 law of a pinhole lens whose
/// corners see alpha off axis; real lenses are partly compensated (strength < 1).
struct VignettingOptions {
  bool enabled = true;
  double strength = 0.5;                               ///< >= 0; 0.5 darkens the corners to 0.5 at alpha = 45°
  double corner_angle_deg = 45.0;                      ///< in (0, 89]: the field angle of the corners
  std::array<double, 3> channel_scale{1.0, 1.0, 1.0};  ///< R, G, B multipliers of strength (>= 0)

  /// Throws InputError naming the field ("vignetting.strength") for a value out of range.
  void Check() const;
};

/// The per-pixel, per-channel factor of the lens (float, as the flat-field EXR holds it), RGB
/// interleaved, row-major: a pixel receives factor * the light an unvignetted lens would give.
/// Dividing a pixel's value by it undoes the vignetting. 1 everywhere when vignetting is off.
struct FlatField {
  int width_px = 0;
  int height_px = 0;
  std::vector<float> factor;  ///< 3 * width_px * height_px, in (0, 1]

  float At(int x, int y, int channel) const {
    return factor[(static_cast<std::size_t>(y) * width_px + x) * 3 + channel];
  }
};

/// The exact vignetting factor at pixel (x, y), channel c, in double.
double VignettingFactor(double x_px, double y_px, int width_px, int height_px, int channel,
                        const VignettingOptions& options);

/// The flat-field of a width x height camera; throws InputError for a size < 1 or bad options.
FlatField MakeFlatField(int width_px, int height_px, const VignettingOptions& options);

/// A calibration file that is off (the paper's "inaccuracy of the flat-field correction"):
/// `truth` times (1 + corner_error * rho^2), rho as for VignettingOptions, so the centre is exact
/// and the corners are off by the relative `corner_error` (finite, > -1, else InputError).
FlatField MiscalibratedFlatField(const FlatField& truth, double corner_error);

}  // namespace skydome
