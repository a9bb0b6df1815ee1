// Shadow rays from a lens to the sun's disk.
#include "skydome/simulation/sun_visibility.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"

namespace skydome {
namespace {

/// Two unit vectors completing `axis` (unit) to an orthonormal basis.
void Basis(const Eigen::Vector3d& axis, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d helper = std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  u = axis.cross(helper).normalized();
  v = axis.cross(u);
}

}  // namespace

SunVisibility SunVisibleFrom(const RayScene& scene, const Eigen::Vector3d& point_enu, const RenderSky& sky, int rays) {
  if (!point_enu.allFinite()) throw InputError("SunVisibleFrom: the point is not finite");
  if (rays < 1) throw InputError("SunVisibleFrom: rays must be >= 1, is " + std::to_string(rays));
  SunVisibility out;
  const Eigen::Vector3d sun = sky.SunDirection().normalized();
  if (!(sun.z() > 0.0) || !sun.allFinite()) return out;
  Eigen::Vector3d u, v;
  Basis(sun, u, v);
  const double radius = sky.SunAngularRadiusRad();
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  std::vector<Ray> shadow(static_cast<std::size_t>(rays) + 1);
  std::vector<double> weight(shadow.size(), 0.0);
  for (int i = 0; i <= rays; ++i) {
    Eigen::Vector3d dir = sun;  // ray `rays`: the centre
    if (i < rays) {
      // Equal-area rings: the i-th point at radius R sqrt((i + 1/2) / n).
      const double a = radius * std::sqrt((i + 0.5) / rays);
      const double phi = golden * i;
      dir = (std::cos(a) * sun + std::sin(a) * (std::cos(phi) * u + std::sin(phi) * v)).normalized();
      weight[i] = sky.SunDiskRadiance(dir).sum();
    }
    shadow[i].origin_enu = point_enu;
    shadow[i].direction = dir.cast<float>();
    shadow[i].t_near = 1e-3f;  // off the lens, not off a surface: nothing is skipped
  }
  std::vector<std::uint8_t> blocked(shadow.size(), 0);
  RayCasterOptions options;
  options.threads = 1;  // a few dozen rays
  RayCaster(scene, options).Occluded(shadow, blocked);
  double total = 0.0, seen = 0.0;
  for (int i = 0; i < rays; ++i) {
    total += weight[i];
    if (!blocked[i]) seen += weight[i];
  }
  out.centre_visible = !blocked[rays];
  out.fraction = total > 0.0 ? seen / total : (out.centre_visible ? 1.0 : 0.0);
  return out;
}

SensorContext LensSunContext(const RenderSky& sky, const Camera& camera, const Pose& pose, double visible_fraction,
                             std::uint64_t seed, std::uint64_t image_index) {
  if (!(visible_fraction >= 0.0 && visible_fraction <= 1.0))
    throw InputError("LensSunContext: visible_fraction must be in [0, 1], is " + std::to_string(visible_fraction));
  SensorContext ctx;
  const Eigen::Vector3d sun = sky.SunDirection().normalized();
  ctx.sun_direction_camera = pose.CameraFromWorldDirection(sun);
  if (const auto px = camera.Project(ctx.sun_direction_camera)) ctx.sun_px = *px;
  if (sun.z() > 0) {
    const Eigen::Vector3d e = visible_fraction * sky.SunIrradiance();
    ctx.sun_irradiance = {e.x(), e.y(), e.z()};
  }
  ctx.seed = seed;
  ctx.image_index = image_index;
  return ctx;
}

}  // namespace skydome
