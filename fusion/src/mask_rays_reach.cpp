#include "skydome/fusion/mask_rays_reach.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skydome {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

double MaxPixelAngleRad(const Camera& camera) {
  // A 33 x 33 grid with the borders and the corners, where lenses spread their pixels most.
  constexpr int kSteps = 32;
  const double w = camera.width_px() - 1.0, h = camera.height_px() - 1.0;
  double widest = 0.0;
  for (int j = 0; j <= kSteps; ++j) {
    for (int i = 0; i <= kSteps; ++i) {
      const Eigen::Vector2d p(w * i / kSteps, h * j / kSteps);
      const auto centre = camera.Unproject(p);
      if (!centre) continue;
      for (const Eigen::Vector2d& step : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(-1, 0),
                                         Eigen::Vector2d(0, -1)}) {
        const auto next = camera.Unproject(p + step);
        if (next) widest = std::max(widest, AngleBetween(*centre, *next));
      }
    }
  }
  return widest;
}

std::optional<CastRays> MaskRaysReach(const SegmentManifest& manifest, const MaskSettings& mask,
                                      const std::map<std::string, CameraIntrinsics>& processed_cameras) {
  if (mask.cast_below_horizon) return std::nullopt;
  // Sub-pixel rays lie within half a pixel of their pixel's centre (SubPixelOffsets); a whole
  // pixel's angle is the margin taken.
  double sub_ray_rad = 0.0;
  if (mask.geometry_labels.rays_per_pixel > 1 || mask.geometry_labels.edge_rays) {
    for (const auto& [name, intrinsics] : processed_cameras) {
      sub_ray_rad = std::max(sub_ray_rad, MaxPixelAngleRad(Camera::Create(intrinsics, "cameras." + name)));
    }
  }
  CastRays reach;
  reach.min_elevation_rad = mask.colour.horizon_deg * kDegToRad - sub_ray_rad;
  if (mask.geometry_labels.close_lidar_holes) reach.min_elevation_rad -= mask.geometry_labels.hole_max_angle_deg * kDegToRad;
  for (const ImageEntry& image : manifest.images) reach.origins_enu.push_back(image.pose.C_world);
  return reach;
}

}  // namespace skydome
