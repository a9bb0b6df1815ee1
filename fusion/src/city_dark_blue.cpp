#include "city_dark_blue.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "pixel_colour.hpp"
#include "skydome/core/error.hpp"
#include "skydome/segmentation/morphology.hpp"

namespace skydome::fusion_internal {

std::vector<std::uint8_t> DarkBlueSky(const std::vector<std::uint8_t>& candidates, int width_px, int height_px,
                                      const LinearImage& radiance, const std::array<double, 3>& white_balance,
                                      double reference, const DarkBlueSkyOptions& options) {
  const std::size_t n = candidates.size();
  if (width_px < 0 || height_px < 0 || static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) != n ||
      radiance.rgb.size() != 3 * n) {
    throw InputError("DarkBlueSky: " + std::to_string(n) + " candidates, " + std::to_string(radiance.rgb.size() / 3) +
                     " radiance pixels for " + std::to_string(width_px) + " x " + std::to_string(height_px));
  }
  std::vector<std::uint8_t> blue(n, 0);
  if (std::isnan(reference)) return blue;
  for (std::size_t i = 0; i < n; ++i) {
    if (candidates[i] == 0) continue;
    const std::array<double, 3> c = Balanced(radiance, i, white_balance);
    const double hi = Brightest(c);
    if (!(hi > 0.0) || !(hi >= options.min_relative_brightness * reference)) continue;
    blue[i] = Warmth(c) <= options.max_warmth ? 1 : 0;
  }
  const std::vector<std::uint8_t> kept =
      KeepLargeComponents(blue, width_px, height_px,
                          options.min_component_fraction * static_cast<double>(n));
  for (std::size_t i = 0; i < n; ++i) blue[i] = blue[i] != 0 && kept[i] != 0 ? 1 : 0;
  return blue;
}

}  // namespace skydome::fusion_internal
