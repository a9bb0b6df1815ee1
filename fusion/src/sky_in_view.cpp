// Whether an image can see sky, before its rays are cast (sky_in_view.hpp).
#include "skydome/fusion/sky_in_view.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"

namespace skydome {
namespace {

constexpr int kProbeColumns = 24, kProbeRows = 18;

bool AtOrAbove(const Eigen::Vector3f& d, float sin_horizon) { return d.allFinite() && d.z() >= sin_horizon * d.norm(); }

// One ray per cell of a kProbeColumns x kProbeRows grid: the cell's first ray above the horizon.
std::vector<Ray> ProbeRays(const Eigen::Vector3d& c_world, std::span<const Eigen::Vector3f> rays_world, int w,
                           float sin_horizon) {
  const int h = static_cast<int>(rays_world.size() / static_cast<std::size_t>(w));
  std::vector<Ray> probes;
  for (int gy = 0; gy < kProbeRows; ++gy) {
    for (int gx = 0; gx < kProbeColumns; ++gx) {
      const int x0 = gx * w / kProbeColumns, x1 = (gx + 1) * w / kProbeColumns;
      const int y0 = gy * h / kProbeRows, y1 = (gy + 1) * h / kProbeRows;
      bool found = false;
      for (int y = y0; y < y1 && !found; ++y) {
        for (int x = x0; x < x1 && !found; ++x) {
          const Eigen::Vector3f& d = rays_world[static_cast<std::size_t>(y) * w + x];
          if (!AtOrAbove(d, sin_horizon)) continue;
          Ray r;
          r.origin_enu = c_world;
          r.direction = d;
          probes.push_back(r);
          found = true;
        }
      }
    }
  }
  return probes;
}

}  // namespace

SkyInView ImageSkyInView(const SegmentGeometry& geometry, const Eigen::Vector3d& c_world,
                         std::span<const Eigen::Vector3f> rays_world, int width_px, double horizon_deg,
                         const GeometryLabelOptions& options) {
  if (width_px <= 0 || rays_world.size() % static_cast<std::size_t>(width_px) != 0) {
    throw InputError("ImageSkyInView: " + std::to_string(rays_world.size()) + " rays for a width of " +
                     std::to_string(width_px) + " px");
  }
  SkyInView out;
  const auto sin_horizon = static_cast<float>(std::sin(horizon_deg * std::numbers::pi / 180.0));
  bool any = false;
  for (const Eigen::Vector3f& d : rays_world) {
    if (AtOrAbove(d, sin_horizon)) {
      any = true;
      break;
    }
  }
  if (!any) {
    out.possible = false;
    out.why = "no ray at or above the horizon";
    return out;
  }
  if (geometry.empty()) return out;
  if (CameraInsideCityMesh(geometry, c_world)) {
    out.possible = false;
    out.why = "the camera is inside a city-model building";
    return out;
  }
  const std::vector<Ray> probes = ProbeRays(c_world, rays_world, width_px, sin_horizon);
  std::vector<Hit> hits(probes.size());
  RayCasterOptions caster_options;
  caster_options.threads = options.threads;
  RayCaster(geometry.scene, caster_options).Intersect(probes, hits);
  out.probe_rays = probes.size();
  std::size_t near = 0;
  for (const Hit& hit : hits) near += hit.hit() && hit.distance_m < options.inside_distance_m;
  if (static_cast<double>(near) > options.inside_hit_share * static_cast<double>(probes.size())) {
    out.possible = false;
    out.why = "the camera is inside the geometry (" + std::to_string(near) + " of " +
              std::to_string(probes.size()) + " probe rays hit within " +
              std::to_string(options.inside_distance_m) + " m)";
  }
  return out;
}

}  // namespace skydome
