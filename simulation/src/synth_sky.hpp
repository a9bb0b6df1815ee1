#pragma once
// Internal to segment_synthesizer.cpp: a given lat-long sky (--sky-exr) as the renderer's sky.
#include <filesystem>

#include "skydome/simulation/render_sky.hpp"
#include "skydome/simulation/sun_disk.hpp"
#include "skydome/sky/dome_grid.hpp"

namespace skydome::synth {

/// Reads a float EXR on the contract's dome grid (W = 2 H; R, G, B or Y), lower hemisphere set to
/// zero. Throws InputError naming the file when it is missing, unreadable, not that grid, or holds
/// a negative or non-finite value.
Dome ReadSkyExr(const std::filesystem::path& path);

/// The cosine-weighted integral of a dome's upper hemisphere: its horizontal irradiance.
Eigen::Vector3d HorizontalIrradiance(const Dome& dome);

/// A given dome under the sun: radiance looked up in the dome (which may hold a sun of its own),
/// the sun disk and its direct irradiance from the segment's sun, clear of clouds.
class GivenDomeSky final : public RenderSky {
 public:
  GivenDomeSky(Dome dome, const Eigen::Vector3d& sun_direction_enu, const Eigen::Vector3d& sun_irradiance,
               const SunDisk& disk);
  Eigen::Vector3d Radiance(const Eigen::Vector3d& dir_enu) const override { return dome_.LookupEnu(dir_enu); }
  Eigen::Vector3d SunDiskRadiance(const Eigen::Vector3d& dir_enu) const override;
  Eigen::Vector3d SunIrradiance() const override { return sun_irradiance_; }
  Eigen::Vector3d SunDirection() const override { return sun_direction_; }
  double SunAngularRadiusRad() const override { return disk_.AngularRadiusRad(); }
  double CloudOpticalDepth(const Eigen::Vector3d&) const override { return 0.0; }
  const Dome& dome() const { return dome_; }

 private:
  Dome dome_;
  Eigen::Vector3d sun_direction_;
  Eigen::Vector3d sun_irradiance_;
  SunDisk disk_;
};

}  // namespace skydome::synth
