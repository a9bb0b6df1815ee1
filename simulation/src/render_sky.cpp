#include "skydome/simulation/render_sky.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/simulation/true_sky.hpp"

namespace skydome {
namespace {

void RequireFiniteNonNegative(const Eigen::Vector3d& v, const char* what) {
  if (!v.allFinite() || (v.array() < 0).any()) {
    throw InputError(std::string("UniformSky: ") + what + " must be finite and >= 0");
  }
}

// Within ~25 deg of the sun (the disk is at most 5 deg in radius): only then is the disk's exact
// angle worth its atan2.
bool NearSun(const Eigen::Vector3d& dir, const Eigen::Vector3d& sun) {
  return dir.dot(sun) >= 0.9 * dir.norm();
}

}  // namespace

bool RenderSky::InSunDisk(const Eigen::Vector3d& dir_enu) const {
  if (dir_enu.z() < 0) return false;
  const Eigen::Vector3d s = SunDirection();
  if (!NearSun(dir_enu, s)) return false;
  // atan2 keeps precision at the disk's tiny angles; the bound matches SunDisk::LimbDarkening's.
  return std::atan2(dir_enu.cross(s).norm(), dir_enu.dot(s)) < SunAngularRadiusRad();
}

TrueSkyLight::TrueSkyLight(const TrueSky& sky)
    : sky_(&sky),
      sun_irradiance_(sky.DirectIrradianceRgb()),
      sun_direction_(sky.sun_direction_enu().normalized()),
      sun_radius_rad_(sky.model().options().sun_disk.AngularRadiusRad()) {}

Eigen::Vector3d TrueSkyLight::Radiance(const Eigen::Vector3d& dir_enu) const {
  return sky_->RadianceRgb(dir_enu);
}

Eigen::Vector3d TrueSkyLight::SunDiskRadiance(const Eigen::Vector3d& dir_enu) const {
  if (dir_enu.z() < 0 || !NearSun(dir_enu, sun_direction_)) return Eigen::Vector3d::Zero();
  const double disk = sky_->model().options().sun_disk.Radiance(dir_enu, sun_direction_, 1.0);
  return disk > 0 ? Eigen::Vector3d(disk * sun_irradiance_) : Eigen::Vector3d::Zero();
}

double TrueSkyLight::CloudOpticalDepth(const Eigen::Vector3d& dir_enu) const {
  if (dir_enu.z() < 0) return 0.0;
  const DomeGrid& grid = sky_->dome().grid;
  const Eigen::Vector2d p = grid.PixelFromDirectionEnu(dir_enu);
  const int x = std::clamp(int(std::lround(p.x())), 0, grid.width_px - 1);
  const int y = std::clamp(int(std::lround(p.y())), 0, grid.height_px - 1);
  return sky_->cloud_optical_depth()[std::size_t(y) * grid.width_px + x];
}

UniformSky::UniformSky(const Eigen::Vector3d& radiance, const Eigen::Vector3d& sun_direction_enu,
                       const Eigen::Vector3d& sun_irradiance, SunDisk disk,
                       double cloud_optical_depth)
    : radiance_(radiance),
      sun_irradiance_(sun_irradiance),
      disk_(disk),
      cloud_optical_depth_(cloud_optical_depth) {
  RequireFiniteNonNegative(radiance, "radiance");
  RequireFiniteNonNegative(sun_irradiance, "sun irradiance");
  if (!sun_direction_enu.allFinite() || sun_direction_enu.squaredNorm() == 0) {
    throw InputError("UniformSky: the sun direction must be finite and non-zero");
  }
  if (!std::isfinite(cloud_optical_depth) || cloud_optical_depth < 0) {
    throw InputError("UniformSky: the cloud optical depth must be finite and >= 0");
  }
  disk_.Validate();
  sun_direction_ = sun_direction_enu.normalized();
}

Eigen::Vector3d UniformSky::Radiance(const Eigen::Vector3d& dir_enu) const {
  return dir_enu.z() < 0 ? Eigen::Vector3d::Zero() : radiance_;
}

Eigen::Vector3d UniformSky::SunDiskRadiance(const Eigen::Vector3d& dir_enu) const {
  if (dir_enu.z() < 0 || !NearSun(dir_enu, sun_direction_)) return Eigen::Vector3d::Zero();
  const double disk = disk_.Radiance(dir_enu, sun_direction_, 1.0);
  return disk > 0 ? Eigen::Vector3d(disk * sun_irradiance_) : Eigen::Vector3d::Zero();
}

double UniformSky::CloudOpticalDepth(const Eigen::Vector3d& dir_enu) const {
  return dir_enu.z() < 0 ? 0.0 : cloud_optical_depth_;
}

}  // namespace skydome
