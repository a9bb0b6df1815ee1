#pragma once
// The colour sky mask of one image: overexposure (grown by the bloom), the horizon cut, eq. 1
// (sky + cloud), eq. 2 (blue sky), morphology. An image in, labels out (docs/colour_masks.md).
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "skydome/core/linear_image.hpp"
#include "skydome/core/radiometry.hpp"
#include "skydome/segmentation/colour_tests.hpp"
#include "skydome/segmentation/mask_labels.hpp"
#include "skydome/segmentation/morphology.hpp"

namespace skydome {

/// What the mask needs besides the radiance: how to go back to stored values (for c_min and the
/// grey tolerance) and, optionally, each pixel's elevation (for the horizon cut).
struct MaskInputs {
  /// Stored value of a full channel: 2^bit_depth - 1, or the camera's saturation (FullScaleDn).
  double full_scale_dn = 255.0;
  /// Stored value per unit of radiance per channel, before flat-field: wb_c * exposure_s * gain.
  std::array<double, 3> dn_per_radiance{1.0, 1.0, 1.0};
  /// The gains the camera applied (CameraSpec::white_balance). Eq. 1's ratio and eq. 2 read the
  /// radiance times these: relative radiance is in the sensor's own colour space (the contract
  /// divides the white balance out), where a white surface is not R = G = B; the camera's gains
  /// are what make it neutral. {1, 1, 1}: the radiance is taken as neutral already.
  std::array<double, 3> white_balance{1.0, 1.0, 1.0};
  /// The flat-field the radiance was divided by, interleaved R, G, B per pixel; empty: none.
  std::span<const float> flat_field_rgb;
  /// Elevation of each pixel's ray in degrees (ElevationsDeg), NaN where none; empty: no cut.
  std::span<const float> elevation_deg;
};

/// Full scale of a camera: `saturation` if given, else 2^bit_depth - 1 for integer depths
/// (1..31), else 1.0 (float data without a saturation: values relative to 1). Throws InputError
/// on a depth outside 0..32 or a saturation that is not finite and > 0.
double FullScaleDn(int bit_depth, std::optional<double> saturation);

/// MaskInputs for an image read with ToRelativeRadiance(raw, settings, flat_field) (the flat-field
/// must outlive the result). No elevation: set it for the horizon cut.
MaskInputs MaskInputsFor(double full_scale_dn, const ExposureSettings& settings,
                         const FlatField* flat_field);

struct SkyMaskOptions {
  SkyColourOptions sky;
  BlueSkyOptions blue_sky;
  MorphologyOptions morphology;
  /// Elevation below which a pixel is not sky (0: the horizontal plane).
  double horizon_deg = 0.0;
  /// Overexposed pixels grown by this radius (the bloom around them); 0: none.
  int bloom_radius_px = 16;
  /// For the sky regime's switch (sky_regime.hpp): a pixel counts as blue light when eq. 2 holds
  /// and its brightest stored value exceeds this fraction of full scale (darker pixels' hue is
  /// noise). No c_min, bloom or morphology: blue light is the blue sky and what it lights.
  double blue_light_floor_fraction = 0.05;
  void Check() const;
};

/// Per-pixel labels and reasons, row-major, the image's size.
struct SkyMask {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> labels;   ///< MaskLabel values
  std::vector<std::uint8_t> reasons;  ///< MaskReason values
  std::array<std::size_t, kMaskLabelCount> label_counts{};
  std::array<std::size_t, kMaskReasonCount> reason_counts{};
  /// For the regime switch: pixels above the horizon and not overexposed, and of them those
  /// that are blue light (SkyMaskOptions::blue_light_floor_fraction).
  std::size_t lit_pixels = 0;
  std::size_t blue_light_pixels = 0;

  MaskLabel LabelAt(int x, int y) const {
    return static_cast<MaskLabel>(labels[static_cast<std::size_t>(y) * width_px + x]);
  }
  MaskReason ReasonAt(int x, int y) const {
    return static_cast<MaskReason>(reasons[static_cast<std::size_t>(y) * width_px + x]);
  }
  /// Pixels labelled kCloud or kBlueSky (the measured sky; kSkyNotMeasured is not counted).
  std::size_t SkyCount() const { return label_counts[1] + label_counts[2]; }

};

/// The colour mask of `radiance` (relative radiance, saturation flags from the stored values).
/// Negative radiance (noise of an HDR merge) is read as 0. Throws InputError if a radiance value
/// is not finite (naming the pixel), the sizes of `inputs` disagree with the image, a scale is not
/// finite and > 0, or an option is out of range.
SkyMask ComputeColourSkyMask(const LinearImage& radiance, const MaskInputs& inputs,
                             const SkyMaskOptions& options = {});

/// Writes the labels as an 8-bit single-channel PNG of the image's size (the contract's mask),
/// under a temporary name renamed when whole. ProcessingError naming the file on failure.
void WriteMaskPng(const std::filesystem::path& path, const SkyMask& mask);

/// A colour picture of the mask for people: blue sky blue, cloud white, and each reason its own
/// colour (docs/colour_masks.md has the legend). With `radiance`, the image (tone-mapped so its
/// 99th percentile is near white) is put to the left. Scaled down to `max_width_px` if wider
/// (0: full size).
void WriteMaskPreviewPng(const std::filesystem::path& path, const SkyMask& mask,
                         const LinearImage* radiance = nullptr, int max_width_px = 0);

}  // namespace skydome
