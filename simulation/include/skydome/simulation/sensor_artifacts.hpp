#pragma once
// The sensor's artifacts, one function each, acting on the charge (electrons) of an exposure. The
// sensor model (sensor_model.hpp) chains them; they are public so that each can be checked alone.
#include <array>
#include <cstddef>
#include <vector>

namespace skydome {

/// An artifact that can be switched off, with a strength whose meaning each use documents.
struct Artifact {
  bool enabled = false;
  double strength = 0.0;
};

/// Electrons per pixel and channel, RGB interleaved, row-major.
struct ChargeImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<double> electrons;  ///< 3 * width_px * height_px

  ChargeImage() = default;
  ChargeImage(int width, int height) : width_px(width), height_px(height), electrons(3 * std::size_t(width) * height) {}
  double& At(int x, int y, int c) { return electrons[(std::size_t(y) * width_px + x) * 3 + c]; }
  double At(int x, int y, int c) const { return electrons[(std::size_t(y) * width_px + x) * 3 + c]; }
};

/// Bloom: charge beyond the full well spills into the neighbouring pixels. `strength` (in [0, 1])
/// is the share of the over-full charge that spills (the rest is drained by the anti-blooming
/// gate), spread by a kernel of unit sum: the mean of three Gaussians of sigma_px, 3 sigma_px and
/// 9 sigma_px, whose long tail makes the soft halo of figure 2 rather than a larger, sharp-edged
/// sun. Charge spread past the image's edge is lost.
struct BloomOptions {
  Artifact artifact{true, 0.002};
  double sigma_px = 3.0;  ///< > 0, the narrowest of the three
};

/// Vertical smear of a frame-transfer CCD whose shutter no longer closes during the transfer:
/// every pixel of a column gains `strength` times the column's total incident charge (unclamped,
/// since the light keeps falling while the charge moves). A worn sensor is a strong smear.
struct SmearOptions {
  Artifact artifact{true, 2e-6};
};

/// Flare: veil (a uniform additive radiance, per channel and image) and glare (a soft halo around
/// the sun's image). The sun's part of both scales with the sun's irradiance on the lens, E_sun,c
/// (radiance units * sr; zero when the world hides the sun from the lens): veil radiance =
/// strength * E_sun,c / pi * cos(gamma)^veil_exponent for the sun in front of the camera (gamma the
/// angle between the sun and the optical axis, < 90°), 0 behind; glare radiance at r pixels from
/// the sun's image = glare_strength * E_sun,c / pi * (1 + (r / glare_radius_px)^2)^(-3/2). The
/// scene's part (the base veil, whatever the sun): veil_scene.strength times the image's median
/// radiance per channel, the light of the whole view scattered in the lens (the median leaves the
/// sun's few pixels out, which the sun's part counts).
struct FlareOptions {
  Artifact veil{true, 0.01};
  Artifact veil_scene{true, 0.003};
  double veil_exponent = 1.0;  ///< >= 0
  Artifact glare{true, 0.3};
  double glare_radius_px = 20.0;  ///< > 0
};

/// The veil radiance per channel for a sun `cos_sun_axis` = cos(gamma) (the camera-frame z of the
/// unit sun direction); zero when the veil is off or the sun is behind (cos <= 0).
std::array<double, 3> VeilRadiance(const std::array<double, 3>& sun_irradiance, double cos_sun_axis,
                                   const FlareOptions& options);

/// The base veil radiance per channel: veil_scene.strength * `median_radiance` (zero when off).
std::array<double, 3> SceneVeilRadiance(const std::array<double, 3>& median_radiance, const FlareOptions& options);

/// The glare radiance of channel c at `r_px` pixels from the sun's image.
double GlareRadiance(double sun_irradiance_c, double r_px, const FlareOptions& options);

/// Adds the smear to `charge`: for every column and channel, strength * the column's sum of
/// `incident` (the charge before any clamping).
void ApplySmear(const ChargeImage& incident, const SmearOptions& options, ChargeImage& charge);

/// Clamps `charge` at `full_well_e` and spreads the over-full part as BloomOptions says, then
/// clamps again (a pixel filled by the spill holds only a full well). Returns the over-full charge
/// that was taken out before the spread, summed over pixels, per channel.
std::array<double, 3> ApplyFullWellAndBloom(double full_well_e, const BloomOptions& options, ChargeImage& charge);

}  // namespace skydome
