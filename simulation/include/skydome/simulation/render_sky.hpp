#pragma once
// The light a street renderer needs from a sky: radiance per direction (without the sun's disk,
// which the renderer samples on its own), the sun (direction, disk, direct irradiance) and the
// cloud optical depth per direction (for the truth labels). TrueSkyLight adapts the segment's
// TrueSky; UniformSky is the closed-form sky of the tests. Units are whatever the sky's radiance
// is in (the true sky's linear camera RGB); irradiance is that unit times sr.
#include <Eigen/Core>

#include "skydome/simulation/sun_disk.hpp"

namespace skydome {

class TrueSky;

class RenderSky {
 public:
  virtual ~RenderSky() = default;
  /// Radiance along a unit ENU direction, sun disk left out, 0 below the horizon (z < 0).
  virtual Eigen::Vector3d Radiance(const Eigen::Vector3d& dir_enu) const = 0;
  /// The sun disk's own radiance along a unit direction (0 outside the disk or below the horizon).
  virtual Eigen::Vector3d SunDiskRadiance(const Eigen::Vector3d& dir_enu) const = 0;
  /// Direct solar irradiance at normal incidence; zero: no sun.
  virtual Eigen::Vector3d SunIrradiance() const = 0;
  /// Unit ENU direction towards the sun's centre.
  virtual Eigen::Vector3d SunDirection() const = 0;
  virtual double SunAngularRadiusRad() const = 0;
  /// Slant optical depth of cloud along a unit direction (0: clear).
  virtual double CloudOpticalDepth(const Eigen::Vector3d& dir_enu) const = 0;

  /// Radiance plus the sun disk: what a ray escaping from the camera (or off a mirror) sees.
  Eigen::Vector3d RadianceWithSun(const Eigen::Vector3d& dir_enu) const {
    return Radiance(dir_enu) + SunDiskRadiance(dir_enu);
  }
  /// True when the direction lies inside the sun's disk (and above the horizon).
  bool InSunDisk(const Eigen::Vector3d& dir_enu) const;
};

/// The segment's tabulated true sky. Keeps a reference: the TrueSky must outlive it.
class TrueSkyLight final : public RenderSky {
 public:
  explicit TrueSkyLight(const TrueSky& sky);
  Eigen::Vector3d Radiance(const Eigen::Vector3d& dir_enu) const override;
  Eigen::Vector3d SunDiskRadiance(const Eigen::Vector3d& dir_enu) const override;
  Eigen::Vector3d SunIrradiance() const override { return sun_irradiance_; }
  Eigen::Vector3d SunDirection() const override { return sun_direction_; }
  double SunAngularRadiusRad() const override { return sun_radius_rad_; }
  /// Nearest dome pixel of the TrueSky's cloud optical depth table.
  double CloudOpticalDepth(const Eigen::Vector3d& dir_enu) const override;

 private:
  const TrueSky* sky_;
  Eigen::Vector3d sun_irradiance_;
  Eigen::Vector3d sun_direction_;
  double sun_radius_rad_;
};

/// A sky of one radiance in every upward direction (0 below the horizon), optionally with a sun
/// (disk radiance from SunDisk, integrating to `sun_irradiance`) and a uniform cloud optical depth.
class UniformSky final : public RenderSky {
 public:
  /// Throws InputError on a negative or non-finite radiance or irradiance, a zero or non-finite
  /// sun direction, or an invalid disk.
  explicit UniformSky(const Eigen::Vector3d& radiance,
                      const Eigen::Vector3d& sun_direction_enu = Eigen::Vector3d::UnitZ(),
                      const Eigen::Vector3d& sun_irradiance = Eigen::Vector3d::Zero(),
                      SunDisk disk = {}, double cloud_optical_depth = 0.0);
  Eigen::Vector3d Radiance(const Eigen::Vector3d& dir_enu) const override;
  Eigen::Vector3d SunDiskRadiance(const Eigen::Vector3d& dir_enu) const override;
  Eigen::Vector3d SunIrradiance() const override { return sun_irradiance_; }
  Eigen::Vector3d SunDirection() const override { return sun_direction_; }
  double SunAngularRadiusRad() const override { return disk_.AngularRadiusRad(); }
  double CloudOpticalDepth(const Eigen::Vector3d& dir_enu) const override;

 private:
  Eigen::Vector3d radiance_;
  Eigen::Vector3d sun_direction_;
  Eigen::Vector3d sun_irradiance_;
  SunDisk disk_;
  double cloud_optical_depth_;
};

}  // namespace skydome
