// Clipped open sky as lower bounds on the model (clipped_sky.hpp).
#include "skydome/sky/clipped_sky.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "skydome/core/error.hpp"

namespace skydome {

void ClippedSkyOptions::Check() const {
  auto fail = [](const std::string& field, double v) {
    throw InputError("ClippedSkyOptions." + field + " out of range: " + std::to_string(v));
  };
  if (!(min_clipped_share >= 0.0 && min_clipped_share <= 1.0)) fail("min_clipped_share", min_clipped_share);
  if (!(met_share > 0.0 && met_share <= 1.0)) fail("met_share", met_share);
  if (min_samples < 1) fail("min_samples", min_samples);
}

namespace {

// The smallest factor k >= 1 with k * model >= bound at `share` of the ratios bound / model.
double LiftMeeting(std::vector<double> ratios, double share) {
  if (ratios.empty()) return 1.0;
  std::sort(ratios.begin(), ratios.end());
  const auto at = static_cast<std::size_t>(std::ceil(share * static_cast<double>(ratios.size()))) - 1;
  return std::max(1.0, ratios[std::min(at, ratios.size() - 1)]);
}

}  // namespace

ClippedSkyCheck CheckAgainstClippedSky(const SkyModelRgb& model, std::span<const SkySample> clipped,
                                       long long open_sky_pixels, long long clipped_pixels,
                                       const ClippedSkyOptions& options) {
  options.Check();
  if (!model) throw InputError("CheckAgainstClippedSky: the sky model is empty");
  if (open_sky_pixels < 0 || clipped_pixels < 0 || clipped_pixels > open_sky_pixels) {
    throw InputError("CheckAgainstClippedSky: " + std::to_string(clipped_pixels) + " clipped of " +
                     std::to_string(open_sky_pixels) + " open-sky pixels");
  }
  ClippedSkyCheck check;
  check.open_sky_pixels = open_sky_pixels;
  check.clipped_pixels = clipped_pixels;
  check.clipped_share = open_sky_pixels > 0 ? double(clipped_pixels) / double(open_sky_pixels) : 0.0;
  check.samples = static_cast<int>(clipped.size());
  std::array<std::vector<double>, 3> ratios;
  for (std::size_t i = 0; i < clipped.size(); ++i) {
    const SkySample& s = clipped[i];
    if (!s.dir_enu.allFinite() || !s.rgb.allFinite() || s.dir_enu.squaredNorm() == 0.0) {
      throw InputError("CheckAgainstClippedSky: clipped sample " + std::to_string(i) +
                       " has a non-finite value or direction");
    }
    const Eigen::Vector3d m = model(s.dir_enu);
    for (int c = 0; c < 3; ++c) {
      const double bound = s.rgb[c];
      if (!(bound > 0.0)) continue;  // a zero bound says nothing
      if (!(m[c] > 0.0) || !std::isfinite(m[c])) {
        throw ProcessingError("the sky model gives " + std::to_string(m[c]) + " in channel " +
                              std::to_string(c) + " where a clipped open-sky pixel stored " +
                              std::to_string(bound) + ": no factor can raise it to the clip level");
      }
      ratios[c].push_back(bound / m[c]);
      check.below_share[c] += m[c] < bound;
    }
  }
  for (int c = 0; c < 3; ++c) {
    if (!ratios[c].empty()) check.below_share[c] /= static_cast<double>(ratios[c].size());
  }
  if (check.clipped_share < options.min_clipped_share || check.samples < options.min_samples) return check;
  for (int c = 0; c < 3; ++c) check.lift[c] = LiftMeeting(ratios[c], options.met_share);
  check.lifted = (check.lift.array() > 1.0).any();
  return check;
}

SkyModelRgb ScaledSkyModel(SkyModelRgb model, const Eigen::Vector3d& scale) {
  return [model = std::move(model), scale](const Eigen::Vector3d& d) -> Eigen::Vector3d {
    return model(d).cwiseProduct(scale);
  };
}

}  // namespace skydome
