#include "skydome/segmentation/colour_tests.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "skydome/core/error.hpp"
#include "colour_encoding.hpp"

namespace skydome {
namespace {

void CheckFinite(double value, const std::string& name) {
  if (!std::isfinite(value)) throw InputError(name + " is not finite");
}

}  // namespace

void SkyColourOptions::Check() const {
  CheckFinite(c_b, "sky.c_b");
  CheckFinite(c_min_fraction, "sky.c_min_fraction");
  CheckFinite(grey_noise_fraction, "sky.grey_noise_fraction");
  CheckFinite(neutral_saturation_max, "sky.neutral_saturation_max");
  if (neutral_saturation_max < 0.0 || neutral_saturation_max >= 1.0) {
    throw InputError("sky.neutral_saturation_max = " + std::to_string(neutral_saturation_max) +
                     ": must be in [0, 1)");
  }
  if (c_b < -1.0 || c_b > 1.0) {
    throw InputError("sky.c_b = " + std::to_string(c_b) + ": must be in [-1, 1]");
  }
  if (c_min_fraction < 0.0 || c_min_fraction >= 1.0) {
    throw InputError("sky.c_min_fraction = " + std::to_string(c_min_fraction) +
                     ": must be in [0, 1)");
  }
  if (grey_noise_fraction < 0.0 || grey_noise_fraction >= 1.0) {
    throw InputError("sky.grey_noise_fraction = " + std::to_string(grey_noise_fraction) +
                     ": must be in [0, 1)");
  }
}

void BlueSkyOptions::Check() const {
  CheckFinite(hue_min_deg, "blue_sky.hue_min_deg");
  CheckFinite(hue_max_deg, "blue_sky.hue_max_deg");
  CheckFinite(saturation_min, "blue_sky.saturation_min");
  if (hue_min_deg < 0.0 || hue_max_deg > 360.0 || hue_min_deg >= hue_max_deg) {
    throw InputError("blue_sky hue range (" + std::to_string(hue_min_deg) + ", " +
                     std::to_string(hue_max_deg) + "): must satisfy 0 <= min < max <= 360");
  }
  if (saturation_min < 0.0 || saturation_min >= 1.0) {
    throw InputError("blue_sky.saturation_min = " + std::to_string(saturation_min) +
                     ": must be in [0, 1)");
  }
}

SkyTestResult EvaluateSkyTest(const std::array<float, 3>& radiance, const std::array<float, 3>& dn,
                              double c_min_dn, double grey_noise_radiance,
                              const SkyColourOptions& options) {
  const double dn_max = std::max({dn[0], dn[1], dn[2]});
  if (!(dn_max > c_min_dn)) return SkyTestResult::kDark;
  const double r = radiance[0];
  const double b = radiance[2];
  const double brightest = std::max({r, static_cast<double>(radiance[1]), b});
  const double spread = brightest - std::min({r, static_cast<double>(radiance[1]), b});
  // Grey: the ratio is 0/0 or noise over noise. Stated rule: grey passes the ratio test.
  if (spread <= grey_noise_radiance || spread <= 0.0) return SkyTestResult::kSky;
  // Neutral (overcast regime): a pale pixel's hue says nothing; it passes whatever its ratio.
  if (spread <= options.neutral_saturation_max * brightest) return SkyTestResult::kSky;
  return (r - b) / spread < options.c_b ? SkyTestResult::kSky : SkyTestResult::kColour;
}

double SrgbEncode(double linear) {
  const double x = std::clamp(linear, 0.0, 1.0);
  return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

HueSaturation BlueSkyHueSaturation(const std::array<float, 3>& radiance, bool display_encoded) {
  std::array<float, 3> rgb = radiance;
  if (display_encoded) rgb = DisplayEncode(radiance);
  cv::Mat pixel(1, 1, CV_32FC3, rgb.data());
  cv::Mat hsv;
  cv::cvtColor(pixel, hsv, cv::COLOR_RGB2HSV);
  const cv::Vec3f value = hsv.at<cv::Vec3f>(0, 0);
  return {value[0], value[1]};
}

bool PassesBlueSkyTest(const std::array<float, 3>& radiance, const BlueSkyOptions& options) {
  const HueSaturation hs = BlueSkyHueSaturation(radiance, options.display_encoded);
  return InBlueSkyRange(hs.hue_deg, hs.saturation, options);
}

}  // namespace skydome
