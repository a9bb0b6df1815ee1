#include "skydome/simulation/flat_field.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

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
  Require(std::isfinite(corner_angle_deg) && corner_angle_deg > 0.0 && corner_angle_deg <= 89.0, "corner_angle_deg",
          "must be in (0, 89]");
  for (int c = 0; c < 3; ++c)
    Require(std::isfinite(channel_scale[c]) && channel_scale[c] >= 0.0, "channel_scale[" + std::to_string(c) + "]",
            "must be finite and >= 0");
}

namespace {

// rho * tan(alpha) for pixel (x, y): the tangent of the field angle of a pinhole with that corner angle.
struct FieldTangent {
  double cx, cy, scale;
  FieldTangent(int width_px, int height_px, double corner_angle_deg)
      : cx((width_px - 1) / 2.0), cy((height_px - 1) / 2.0) {
    const double half_diagonal = std::hypot(cx, cy);
    scale = half_diagonal > 0.0 ? std::tan(corner_angle_deg * std::numbers::pi / 180.0) / half_diagonal : 0.0;
  }
  double operator()(double x, double y) const { return std::hypot(x - cx, y - cy) * scale; }
};

}  // namespace

double VignettingFactor(double x_px, double y_px, int width_px, int height_px, int channel,
                        const VignettingOptions& options) {
  if (!options.enabled) return 1.0;
  const double tan_field = FieldTangent(width_px, height_px, options.corner_angle_deg)(x_px, y_px);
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
  const FieldTangent tangent(width_px, height_px, options.corner_angle_deg);
  tbb::parallel_for(tbb::blocked_range<int>(0, height_px), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y)
      for (int x = 0; x < width_px; ++x) {
        const double t = tangent(x, y);
        const double log_base = std::log1p(t * t);
        for (int c = 0; c < 3; ++c)
          flat.factor[(static_cast<std::size_t>(y) * width_px + x) * 3 + c] =
              static_cast<float>(std::exp(-2.0 * options.strength * options.channel_scale[c] * log_base));
      }
  });
  return flat;
}

FlatField MiscalibratedFlatField(const FlatField& truth, double corner_error) {
  if (!(std::isfinite(corner_error) && corner_error > -1.0))
    throw InputError("MiscalibratedFlatField: corner_error must be finite and > -1, is " +
                     std::to_string(corner_error));
  FlatField off = truth;
  // tan(45°) = 1: the tangent is then rho itself.
  const FieldTangent rho(truth.width_px, truth.height_px, 45.0);
  for (int y = 0; y < truth.height_px; ++y)
    for (int x = 0; x < truth.width_px; ++x) {
      const double r = rho(x, y);
      for (int c = 0; c < 3; ++c) {
        float& f = off.factor[(static_cast<std::size_t>(y) * truth.width_px + x) * 3 + c];
        f = static_cast<float>(f * (1.0 + corner_error * r * r));
      }
    }
  return off;
}

}  // namespace skydome
