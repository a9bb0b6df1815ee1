#include "skydome/segmentation/horizon.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "skydome/core/error.hpp"

namespace skydome {

std::vector<float> ElevationsDeg(std::span<const Eigen::Vector3f> rays_world,
                                 std::span<const std::uint8_t> valid) {
  if (!valid.empty() && valid.size() != rays_world.size()) {
    throw InputError("ElevationsDeg: " + std::to_string(valid.size()) + " valid flags for " +
                     std::to_string(rays_world.size()) + " rays");
  }
  std::vector<float> elevation(rays_world.size(), std::numeric_limits<float>::quiet_NaN());
  for (std::size_t i = 0; i < rays_world.size(); ++i) {
    if (!valid.empty() && valid[i] == 0) continue;
    const Eigen::Vector3d ray = rays_world[i].cast<double>();
    const double horizontal = std::hypot(ray.x(), ray.y());
    if (!ray.allFinite() || (horizontal == 0.0 && ray.z() == 0.0)) continue;
    // atan2 keeps full precision near the zenith, where asin(z / |r|) does not.
    elevation[i] = static_cast<float>(std::atan2(ray.z(), horizontal) * 180.0 / std::numbers::pi);
  }
  return elevation;
}

std::vector<std::uint8_t> BelowHorizon(std::span<const float> elevation_deg, double horizon_deg) {
  std::vector<std::uint8_t> below(elevation_deg.size());
  for (std::size_t i = 0; i < below.size(); ++i) {
    // NaN compares false: !(e >= h) is true for it, "no ray" is never sky.
    below[i] = !(static_cast<double>(elevation_deg[i]) >= horizon_deg) ? 1 : 0;
  }
  return below;
}

}  // namespace skydome
