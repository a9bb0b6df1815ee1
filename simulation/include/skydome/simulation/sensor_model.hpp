#pragma once
// The camera of the synthetic segments: from a rendered linear radiance image to the stored
// bit_depth-bit image a worn mobile-mapping camera gives (the paper's section 2.2, figures 1-3),
// each artifact switchable and with a strength. docs/sensor_model.md gives the equations.
//
// Chain, per pixel p and channel c, in electrons:
//   e_c   = k_c * t * V_c(p) * (L_c(p) + veil_c + glare_c(p))      (k_c: radiance_to_electrons)
//   e_c  += smear (column sums of e_c);   clamp at the full well, bloom spill, clamp again
//   e_c   = Poisson(e_c) (shot noise), clamp at the full well, + N(0, read_noise_e^2)
//   raw_c = clip(round(e_c * gain / gain_e_per_dn))               (the ADC, 0 .. 2^bit_depth - 1)
//   DN_c  = clip(round(raw_c * white_balance_c))                   (the stored value)
// so that, for a pixel free of clipping, noise and artifacts, CONTRACT.md's relative radiance
// DN_c / (white_balance_c * t * gain * flat_field_c) equals k_c * L_c / gain_e_per_dn up to the
// rounding: L_c = relative_c * relative_to_radiance_c.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "skydome/simulation/flat_field.hpp"
#include "skydome/simulation/sensor_artifacts.hpp"

namespace skydome {

/// Linear radiance as the renderer gives it, float RGB interleaved, row-major, in the truth dome's
/// units (whatever they are: radiance_to_electrons carries the scale).
struct LinearRadianceImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<float> rgb;  ///< 3 * width_px * height_px, finite, >= 0
};

/// The sensor and its artifacts. The defaults are a sound camera with mild artifacts;
/// Ideal() switches every artifact off, Worn() is the paper's figure 3 camera.
struct SensorOptions {
  int bit_depth = 12;            ///< in [1, 16]: stored values are 0 .. 2^bit_depth - 1
  double full_well_e = 20000.0;  ///< > 0, electrons a pixel holds
  /// > 0, electrons per raw DN at gain 1. With 4.5, a full well is 4444 DN: the ADC (and the
  /// white-balanced output) clips before the well fills, so a clipped pixel reads 2^bit_depth - 1
  /// as the contract's saturation test expects (for gain >= 4.5 * 4095 / 20000 = 0.92).
  double gain_e_per_dn = 4.5;
  double read_noise_e = 6.0;  ///< >= 0, standard deviation; 0 switches read noise off
  bool shot_noise = true;     ///< Poisson noise of the photo-electrons
  /// > 0, electrons per (radiance unit * second), R, G, B: the spectral response and the optics.
  /// The defaults are 30000 / white_balance, a camera balanced for white light.
  std::array<double, 3> radiance_to_electrons{30000.0 / 1.9, 30000.0, 30000.0 / 1.6};
  /// > 0, gains the camera applies to R, G, B before storing (CONTRACT.md "white_balance"): a
  /// channel with a gain > 1 clips before the others (the rosy artifact of figure 1).
  std::array<double, 3> white_balance{1.9, 1.0, 1.6};
  VignettingOptions vignetting;
  BloomOptions bloom;
  SmearOptions smear;
  FlareOptions flare;

  /// Everything off: no noise, no vignetting, no bloom, smear, veil or glare, white balance 1 and
  /// the same response (30000) in every channel.
  static SensorOptions Ideal();
  /// The worn-out sensor of the paper's figure 3: strong smear and bloom, more veil.
  static SensorOptions Worn();

  /// Throws InputError naming the option ("SensorOptions.bloom.strength") for a value out of range.
  void Check() const;
};

/// What the camera sees of the sun at this exposure.
struct SensorContext {
  /// Unit direction towards the sun in the camera frame (OpenCV: x right, y down, z forward);
  /// z = cos of the angle between the sun and the optical axis. Zero vector: no sun (no flare).
  Eigen::Vector3d sun_direction_camera = Eigen::Vector3d::Zero();
  /// The sun's image in pixels (OpenCV centres), when it projects (inside the frame or near it).
  std::optional<Eigen::Vector2d> sun_px;
  /// The sun's irradiance on the lens, normal to the sun, per channel, in radiance units * sr (the
  /// sun disk's radiance integrated over its solid angle, of the part of the disk the world leaves
  /// visible from the lens: zero behind a building, see sun_visibility.hpp). Drives the sun's part of
  /// the veil and the glare; >= 0.
  std::array<double, 3> sun_irradiance{0.0, 0.0, 0.0};
  std::uint64_t seed = 0;         ///< of the segment
  std::uint64_t image_index = 0;  ///< of the image in the segment: each image its own noise
};

/// The stored image and its truth.
struct SensorOutput {
  int width_px = 0;
  int height_px = 0;
  int bit_depth = 12;
  std::vector<std::uint16_t> dn;  ///< RGB interleaved, 0 .. 2^bit_depth - 1 (the low bits of a 16-bit PNG)
  /// Per pixel, bit c (1 R, 2 G, 4 B) set where channel c lost its linearity: the well filled, the
  /// ADC or the stored value clipped. The contract's test (stored value >= 2^bit_depth - 1) finds
  /// these as long as gain * full_well_e / gain_e_per_dn >= 2^bit_depth - 1 and white_balance >= 1.
  std::vector<std::uint8_t> clipped;
  /// The veil added to this image, per channel: in relative radiance (CONTRACT.md units; uniform
  /// over the image) and in DN where the flat-field is 1 (flat_field_c DN-times that elsewhere).
  std::array<double, 3> veil_relative{0.0, 0.0, 0.0};
  std::array<double, 3> veil_dn{0.0, 0.0, 0.0};
  /// Radiance (input units) = relative radiance * relative_to_radiance, per channel.
  std::array<double, 3> relative_to_radiance{1.0, 1.0, 1.0};
  FlatField flat_field;  ///< the lens's vignetting; the file that corrects it exactly
};

/// The factor per channel from the contract's relative radiance to the input radiance units:
/// gain_e_per_dn / radiance_to_electrons_c.
std::array<double, 3> RelativeToRadiance(const SensorOptions& options);

/// Exposes `radiance` for `exposure_s` seconds at analog `gain`. Deterministic: the same inputs and
/// seed give the same bits whatever the thread count. Throws InputError for bad options, a
/// non-finite or negative radiance (naming the pixel), exposure_s or gain <= 0 or non-finite.
SensorOutput Expose(const LinearRadianceImage& radiance, double exposure_s, double gain, const SensorContext& context,
                    const SensorOptions& options);

/// The exposure that puts the `quantile` (in (0, 1)) of the green radiance of `radiance` at
/// `target_dn` stored DN (noise-free, no artifacts, on axis): an auto-exposure for the renderer.
double ChooseExposure(const LinearRadianceImage& radiance, double gain, const SensorOptions& options,
                      double quantile = 0.5, double target_dn = 1500.0);

}  // namespace skydome
