// Pictures of `skydome eval --previews` (docs/results.md).
#include "skydome/simulation/dome_previews.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

float MeanAt(const Dome& dome, int i) {
  return (dome.rgb[3 * i] + dome.rgb[3 * i + 1] + dome.rgb[3 * i + 2]) / 3.0f;
}

}  // namespace

double PreviewWhite(const Dome& truth) {
  std::vector<float> brightest;
  for (int y = 0; y < truth.grid.height_px; ++y) {
    if (truth.grid.UpperHemisphereShare(y) <= 0) continue;
    for (int x = 0; x < truth.grid.width_px; ++x) brightest.push_back(truth.At(x, y).maxCoeff());
  }
  if (brightest.empty()) return 1.0;
  const auto p99 = brightest.begin() + static_cast<std::ptrdiff_t>(0.99 * (brightest.size() - 1));
  std::nth_element(brightest.begin(), p99, brightest.end());
  return *p99 > 0 && std::isfinite(*p99) ? *p99 : 1.0;
}

std::vector<float> RelativeDifferenceRgb(const Dome& result, const Dome& truth,
                                         const DifferenceMapInputs& inputs) {
  const DomeGrid& g = truth.grid;
  if (result.grid.width_px != g.width_px || result.grid.height_px != g.height_px ||
      result.rgb.size() != truth.rgb.size() || truth.rgb.size() != 3u * g.PixelCount()) {
    throw InputError("difference map: the result dome is not on the truth's grid");
  }
  if (!inputs.observed.empty() && inputs.observed.size() != static_cast<size_t>(g.PixelCount())) {
    throw InputError("difference map: the observed mask does not hold one value per dome pixel");
  }
  const double cos_cap = std::cos(inputs.sun_exclusion_deg * std::numbers::pi / 180.0);
  const Eigen::Vector3d sun = inputs.sun_dir_enu.normalized();
  std::vector<float> rgb(truth.rgb.size(), 0.0f);
  for (int y = 0; y < g.height_px; ++y) {
    if (g.UpperHemisphereShare(y) <= 0) continue;  // below the horizon: black
    for (int x = 0; x < g.width_px; ++x) {
      const int i = y * g.width_px + x;
      float* out = &rgb[3 * i];
      if (g.DirectionEnu(x, y).dot(sun) >= cos_cap) {
        out[0] = 1.0f, out[1] = 0.8f, out[2] = 0.0f;
        continue;
      }
      const float t_mean = MeanAt(truth, i);
      const double rel = t_mean > 0 ? (MeanAt(result, i) - t_mean) / t_mean : 0.0;
      const float t = static_cast<float>(std::clamp(std::abs(rel) / inputs.full_scale, 0.0, 1.0));
      out[0] = rel > 0 ? 1.0f : 1.0f - t;
      out[1] = 1.0f - t;
      out[2] = rel < 0 ? 1.0f : 1.0f - t;
      if (!inputs.observed.empty() && !inputs.observed[i]) {
        for (int c = 0; c < 3; ++c) out[c] *= 0.5f;
      }
    }
  }
  return rgb;
}

}  // namespace skydome
