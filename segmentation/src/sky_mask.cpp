#include "skydome/segmentation/sky_mask.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "colour_encoding.hpp"
#include "skydome/core/error.hpp"
#include "skydome/segmentation/horizon.hpp"
#include "skydome/segmentation/overexposure.hpp"

namespace skydome {
namespace {

std::string PixelName(std::size_t index, int width_px) {
  return "(" + std::to_string(index % width_px) + ", " + std::to_string(index / width_px) + ")";
}

void CheckInputs(const LinearImage& radiance, const MaskInputs& inputs) {
  const std::size_t n = radiance.PixelCount();
  if (radiance.width_px < 0 || radiance.height_px < 0 || radiance.rgb.size() != 3 * n ||
      radiance.saturated.size() != n) {
    throw InputError("sky mask: image of " + std::to_string(radiance.width_px) + " x " +
                     std::to_string(radiance.height_px) + " px holds " +
                     std::to_string(radiance.rgb.size()) + " values and " +
                     std::to_string(radiance.saturated.size()) + " saturation flags");
  }
  if (!inputs.flat_field_rgb.empty() && inputs.flat_field_rgb.size() != 3 * n) {
    throw InputError("sky mask: flat-field of " + std::to_string(inputs.flat_field_rgb.size()) +
                     " values for " + std::to_string(n) + " pixels");
  }
  if (!inputs.elevation_deg.empty() && inputs.elevation_deg.size() != n) {
    throw InputError("sky mask: " + std::to_string(inputs.elevation_deg.size()) +
                     " elevations for " + std::to_string(n) + " pixels");
  }
  if (!std::isfinite(inputs.full_scale_dn) || inputs.full_scale_dn <= 0.0) {
    throw InputError("sky mask: full scale " + std::to_string(inputs.full_scale_dn) +
                     " must be finite and > 0");
  }
  for (int c = 0; c < 3; ++c) {
    const double s = inputs.dn_per_radiance[c];
    if (!std::isfinite(s) || s <= 0.0) {
      throw InputError("sky mask: dn_per_radiance[" + std::to_string(c) + "] = " +
                       std::to_string(s) + " must be finite and > 0");
    }
    const double wb = inputs.white_balance[c];
    if (!std::isfinite(wb) || wb <= 0.0) {
      throw InputError("sky mask: white_balance[" + std::to_string(c) + "] = " +
                       std::to_string(wb) + " must be finite and > 0");
    }
  }
  for (std::size_t i = 0; i < 3 * n; ++i) {
    if (!std::isfinite(radiance.rgb[i])) {
      throw InputError("sky mask: radiance not finite at pixel " +
                       PixelName(i / 3, radiance.width_px) + ", channel " +
                       std::to_string(i % 3));
    }
  }
  for (std::size_t i = 0; i < inputs.flat_field_rgb.size(); ++i) {
    const float f = inputs.flat_field_rgb[i];
    if (!std::isfinite(f) || f <= 0.0f) {
      throw InputError("sky mask: flat-field not finite and > 0 at pixel " +
                       PixelName(i / 3, radiance.width_px));
    }
  }
}

// The colour tests' values: radiance times the camera's white balance (see MaskInputs).
std::array<float, 3> BalancedAt(const LinearImage& image, const MaskInputs& inputs, std::size_t i) {
  std::array<float, 3> out{};
  for (int c = 0; c < 3; ++c) {
    out[c] = static_cast<float>(std::max(image.rgb[3 * i + c], 0.0f) * inputs.white_balance[c]);
  }
  return out;
}

// Eq. 2 on the whole image: one cvtColor call (the one-pixel test uses the same encoding).
// Only where `read` is set: elsewhere no test reads the result, and it is left false.
std::vector<std::uint8_t> BlueSkyPixels(const LinearImage& image, const MaskInputs& inputs,
                                        const BlueSkyOptions& options, const std::vector<std::uint8_t>& read) {
  const std::size_t n = image.PixelCount();
  if (n == 0) return {};
  cv::Mat encoded(image.height_px, image.width_px, CV_32FC3);
  auto* out = encoded.ptr<float>();
  for (std::size_t i = 0; i < n; ++i) {
    if (!read[i]) {
      std::fill(out + 3 * i, out + 3 * i + 3, 0.0f);  // black: not blue
      continue;
    }
    const std::array<float, 3> l = BalancedAt(image, inputs, i);
    const std::array<float, 3> e = options.display_encoded ? DisplayEncode(l) : l;
    std::copy(e.begin(), e.end(), out + 3 * i);
  }
  cv::Mat hsv;
  cv::cvtColor(encoded, hsv, cv::COLOR_RGB2HSV);
  std::vector<std::uint8_t> blue(n);
  const auto* h = hsv.ptr<float>();
  for (std::size_t i = 0; i < n; ++i) blue[i] = InBlueSkyRange(h[3 * i], h[3 * i + 1], options);
  return blue;
}

MaskReason ColourReason(const LinearImage& image, const MaskInputs& inputs, std::size_t i,
                        const SkyColourOptions& options) {
  const std::array<float, 3> l = BalancedAt(image, inputs, i);
  std::array<float, 3> dn{};
  double smallest_scale = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double flat = inputs.flat_field_rgb.empty() ? 1.0 : inputs.flat_field_rgb[3 * i + c];
    const double scale = inputs.dn_per_radiance[c] / inputs.white_balance[c] * flat;
    dn[c] = static_cast<float>(l[c] * scale);
    smallest_scale = c == 0 ? scale : std::min(smallest_scale, scale);
  }
  // One noise step in DN is a larger radiance step on the channel with the smallest scale.
  const double grey_radiance = options.grey_noise_fraction * inputs.full_scale_dn / smallest_scale;
  const double c_min_dn = options.c_min_fraction * inputs.full_scale_dn;
  switch (EvaluateSkyTest(l, dn, c_min_dn, grey_radiance, options)) {
    case SkyTestResult::kSky: return MaskReason::kNone;
    case SkyTestResult::kDark: return MaskReason::kDark;
    case SkyTestResult::kColour: return MaskReason::kColour;
  }
  return MaskReason::kColour;
}

double DnMaxAt(const LinearImage& image, const MaskInputs& inputs, std::size_t i) {
  double dn_max = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double flat = inputs.flat_field_rgb.empty() ? 1.0 : inputs.flat_field_rgb[3 * i + c];
    dn_max = std::max(dn_max, std::max(image.rgb[3 * i + c], 0.0f) * inputs.dn_per_radiance[c] * flat);
  }
  return dn_max;
}

// The regime switch's counts (sky_regime.hpp): every pixel the colour tests could read.
void CountBlueLight(const LinearImage& image, const MaskInputs& inputs,
                    const std::vector<std::uint8_t>& blue, double floor_fraction, SkyMask& mask) {
  const double floor_dn = floor_fraction * inputs.full_scale_dn;
  for (std::size_t i = 0; i < mask.reasons.size(); ++i) {
    const auto reason = static_cast<MaskReason>(mask.reasons[i]);
    if (reason == MaskReason::kNoRay || reason == MaskReason::kBelowHorizon ||
        reason == MaskReason::kOverexposed) {
      continue;
    }
    ++mask.lit_pixels;
    if (blue[i] && DnMaxAt(image, inputs, i) > floor_dn) ++mask.blue_light_pixels;
  }
}

void CountLabels(SkyMask& mask) {
  mask.label_counts.fill(0);
  mask.reason_counts.fill(0);
  for (std::size_t i = 0; i < mask.labels.size(); ++i) {
    ++mask.label_counts[mask.labels[i]];
    ++mask.reason_counts[mask.reasons[i]];
  }
}

std::uint8_t SkyLabel(bool blue) {
  return static_cast<std::uint8_t>(blue ? MaskLabel::kBlueSky : MaskLabel::kCloud);
}

}  // namespace

double FullScaleDn(int bit_depth, std::optional<double> saturation) {
  if (bit_depth < 0 || bit_depth > 32) {
    throw InputError("bit_depth " + std::to_string(bit_depth) + ": must be in 0..32");
  }
  if (saturation) {
    if (!std::isfinite(*saturation) || *saturation <= 0.0) {
      throw InputError("saturation " + std::to_string(*saturation) + ": must be finite and > 0");
    }
    return *saturation;
  }
  if (bit_depth >= 1 && bit_depth <= 31) return std::ldexp(1.0, bit_depth) - 1.0;
  return 1.0;
}

MaskInputs MaskInputsFor(double full_scale_dn, const ExposureSettings& settings,
                         const FlatField* flat_field) {
  MaskInputs inputs;
  inputs.full_scale_dn = full_scale_dn;
  for (int c = 0; c < 3; ++c) {
    inputs.dn_per_radiance[c] = settings.white_balance[c] * settings.exposure_s * settings.gain;
  }
  inputs.white_balance = settings.white_balance;
  if (flat_field) inputs.flat_field_rgb = flat_field->rgb;
  return inputs;
}

void SkyMaskOptions::Check() const {
  sky.Check();
  blue_sky.Check();
  morphology.Check();
  if (!std::isfinite(horizon_deg) || horizon_deg < -90.0 || horizon_deg > 90.0) {
    throw InputError("horizon_deg = " + std::to_string(horizon_deg) + ": must be in [-90, 90]");
  }
  if (!std::isfinite(blue_light_floor_fraction) || blue_light_floor_fraction < 0.0 ||
      blue_light_floor_fraction >= 1.0) {
    throw InputError("blue_light_floor_fraction = " + std::to_string(blue_light_floor_fraction) +
                     ": must be in [0, 1)");
  }
  if (bloom_radius_px < 0 || bloom_radius_px > 1000) {
    throw InputError("bloom_radius_px = " + std::to_string(bloom_radius_px) +
                     ": must be in 0..1000");
  }
}

SkyMask ComputeColourSkyMask(const LinearImage& radiance, const MaskInputs& inputs,
                             const SkyMaskOptions& options) {
  options.Check();
  CheckInputs(radiance, inputs);
  const int w = radiance.width_px;
  const int h = radiance.height_px;
  const std::size_t n = radiance.PixelCount();
  SkyMask mask;
  mask.width_px = w;
  mask.height_px = h;
  mask.labels.assign(n, 0);
  mask.reasons.assign(n, 0);

  const std::vector<std::uint8_t> overexposed = OverexposedPixels(radiance);
  const std::vector<std::uint8_t> bloom = GrowOverexposure(overexposed, w, h, options.bloom_radius_px);
  // Eq. 2 is read (labels, closing, the regime's counts) only where a ray above the horizon
  // meets a pixel not overexposed.
  std::vector<std::uint8_t> read(n, 1);
  for (std::size_t i = 0; i < n; ++i) {
    const bool no_ray_or_below =
        !inputs.elevation_deg.empty() && !(static_cast<double>(inputs.elevation_deg[i]) >= options.horizon_deg);
    read[i] = !no_ray_or_below && !overexposed[i];
  }
  const std::vector<std::uint8_t> blue = BlueSkyPixels(radiance, inputs, options.blue_sky, read);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      MaskReason reason = MaskReason::kNone;
      if (!inputs.elevation_deg.empty() && std::isnan(inputs.elevation_deg[i])) {
        reason = MaskReason::kNoRay;
      } else if (!inputs.elevation_deg.empty() &&
                 !(static_cast<double>(inputs.elevation_deg[i]) >= options.horizon_deg)) {
        reason = MaskReason::kBelowHorizon;
      } else if (overexposed[i]) {
        reason = MaskReason::kOverexposed;
      } else if (bloom[i]) {
        reason = MaskReason::kBloom;
      } else {
        reason = ColourReason(radiance, inputs, i, options.sky);
      }
      mask.reasons[i] = static_cast<std::uint8_t>(reason);
      mask.labels[i] = reason == MaskReason::kNone ? SkyLabel(blue[i]) : 0;
    }
  });

  std::vector<std::uint8_t> kept = mask.labels;
  FilterSkyMorphology(kept, w, h, options.morphology);
  for (std::size_t i = 0; i < n; ++i) {
    if (mask.labels[i] != 0 && kept[i] == 0) {
      mask.labels[i] = 0;
      mask.reasons[i] = static_cast<std::uint8_t>(MaskReason::kMorphology);
    }
  }
  if (options.morphology.closing_radius_px > 0) {
    const std::vector<std::uint8_t> closed =
        CloseSet(kept, w, h, options.morphology.closing_radius_px);
    for (std::size_t i = 0; i < n; ++i) {
      const auto reason = static_cast<MaskReason>(mask.reasons[i]);
      if (closed[i] && (reason == MaskReason::kDark || reason == MaskReason::kColour)) {
        mask.labels[i] = SkyLabel(blue[i]);
        mask.reasons[i] = static_cast<std::uint8_t>(MaskReason::kNone);
      }
    }
  }
  CountLabels(mask);
  CountBlueLight(radiance, inputs, blue, options.blue_light_floor_fraction, mask);
  return mask;
}

}  // namespace skydome
