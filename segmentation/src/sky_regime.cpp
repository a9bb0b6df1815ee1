#include "skydome/segmentation/sky_regime.hpp"

#include <cmath>

#include "skydome/core/error.hpp"

namespace skydome {

std::string ToString(SkyRegime regime) {
  return regime == SkyRegime::kOvercast ? "overcast" : "clear";
}

SkyColourOptions OvercastColourOptions() {
  SkyColourOptions o;
  o.c_b = -0.9;
  o.c_min_fraction = 0.05;
  o.grey_noise_fraction = 0.0;
  o.neutral_saturation_max = 0.22;
  return o;
}

void SkyRegimeOptions::Check() const {
  if (!std::isfinite(overcast_below_blue_share) || overcast_below_blue_share < 0 ||
      overcast_below_blue_share > 1) {
    throw InputError("regime.overcast_below_blue_share = " +
                     std::to_string(overcast_below_blue_share) + ": must be in [0, 1]");
  }
  clear.Check();
  overcast.Check();
}

double BlueSkyCount::Share() const {
  return lit_pixels > 0 ? double(blue_light_pixels) / double(lit_pixels) : 0.0;
}

SkyRegime ChooseSkyRegime(const BlueSkyCount& count, const SkyRegimeOptions& options) {
  options.Check();
  if (count.blue_light_pixels < 0 || count.lit_pixels < 0 ||
      count.blue_light_pixels > count.lit_pixels) {
    throw InputError("ChooseSkyRegime: " + std::to_string(count.blue_light_pixels) +
                     " blue-light pixels of " + std::to_string(count.lit_pixels) + " lit pixels");
  }
  return count.Share() < options.overcast_below_blue_share ? SkyRegime::kOvercast
                                                           : SkyRegime::kClear;
}

const SkyColourOptions& ColourOptionsFor(SkyRegime regime, const SkyRegimeOptions& options) {
  return regime == SkyRegime::kOvercast ? options.overcast : options.clear;
}

}  // namespace skydome
