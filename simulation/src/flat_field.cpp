#include "skydome/simulation/flat_field.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

void Require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw InputError("vignetting." + field + ": " + what);
}

}  // namespace

void VignettingOptions::Check() const {
  Require(std::isfinite(strength) && strength >= 0.0, "strength", "must be finite and >= 0");
  Require(std::isfinite(corner_angle_deg) && corner_angle_deg > 0.0 && corner_angle_deg <= 89.0,
          "corner_angle_deg", "must be in (0, 89]");
  for (int c = 0; c < 3; ++c)
    Require(std::isfinite(channel_scale[c]) && channel_scale[c] >= 0.0, "channel_scale[" + std::to_string(c) + "]",
            "must be finite and >= 0");
}

double VignettingFactor(double x_px, double y_px, int width_px, int height_px, int channel,
                        const VignettingOptions& options) {
  if (!options.enabled) return 1.0;
  const double cx = (width_px - 1) / 2.0;
  const double cy = (height_px - 1) / 2.0;
  const double half_diagonal = std::hypot(cx, cy);
  const double rho = half_diagonal > 0.0 ? std::hypot(x_px - cx, y_px - cy) / half_diagonal : 0.0;
  const double tan_field = rho * std::tan(options.corner_angle_deg * std::numbers::pi / 180.0);
  return std::pow(1.0 + tan_field * tan_field, -2.0 * options.strength * options.channel_scale[channel]);
}

FlatField MakeFlatField(int width_px, int height_px, const VignettingOptions& options) {
  if (width_px < 1 || height_px < 1)
    throw InputError("MakeFlatField: image size " + std::to_string(width_px) + " x " + std::to_string(height_px) +
                     " must be at least 1 x 1");
  options.Check();
  FlatField flat;
  flat.width_px = width_px;
  flat.height_px = height_px;
  flat.factor.assign(3 * static_cast<std::size_t>(width_px) * height_px, 1.0f);
  if (!options.enabled) return flat;
  for (int y = 0; y < height_px; ++y)
    for (int x = 0; x < width_px; ++x)
      for (int c = 0; c < 3; ++c)
        flat.factor[(static_cast<std::size_t>(y) * width_px + x) * 3 + c] =
            static_cast<float>(VignettingFactor(x, y, width_px, height_px, c, options));
  return flat;
}

}  // namespace skydome
