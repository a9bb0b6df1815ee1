#include "skydome/simulation/sun_disk.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "skydome/core/error.hpp"

namespace skydome {

void SunDisk::Validate() const {
  if (!(std::isfinite(angular_diameter_deg) && angular_diameter_deg > 0 &&
        angular_diameter_deg <= 10)) {
    throw InputError("SunDisk.angular_diameter_deg: must be in (0, 10]");
  }
  if (!(std::isfinite(limb_darkening_u) && limb_darkening_u >= 0 && limb_darkening_u <= 1)) {
    throw InputError("SunDisk.limb_darkening_u: must be in [0, 1]");
  }
}

double SunDisk::AngularRadiusRad() const {
  return 0.5 * angular_diameter_deg * std::numbers::pi / 180.0;
}

double SunDisk::SolidAngleSr() const {
  const double s = std::sin(AngularRadiusRad() / 2);
  return 4 * std::numbers::pi * s * s;  // 2 pi (1 - cos r) without the cancellation
}

double SunDisk::LimbDarkening(double angle) const {
  const double radius = AngularRadiusRad();
  if (angle < 0 || angle >= radius) return 0;
  const double r = std::sin(angle) / std::sin(radius);
  const double mu = std::sqrt(std::max(0.0, 1 - r * r));
  return 1 - limb_darkening_u * (1 - mu);
}

double SunDisk::Radiance(double angle, double irradiance) const {
  return irradiance * LimbDarkening(angle) / (SolidAngleSr() * (1 - limb_darkening_u / 3));
}

double SunDisk::Radiance(const Eigen::Vector3d& dir, const Eigen::Vector3d& sun_dir,
                         double irradiance) const {
  // atan2 of |a x b| and a.b keeps precision at the tiny angles of the disk.
  const double angle = std::atan2(dir.cross(sun_dir).norm(), dir.dot(sun_dir));
  return Radiance(angle, irradiance);
}

}  // namespace skydome
