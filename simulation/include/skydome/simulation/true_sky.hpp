#pragma once
// The true sky of a synthetic segment: the single-scattering atmosphere, the cloud layer and the
// sun disk, evaluated per direction from any observer (TrueSkyModel) and tabulated once on a fine
// dome for one observer, the segment's centre (TrueSky), so that renderers and tests look it up
// instead of marching rays. The truth dome leaves the sun disk out; the disk and its direct
// irradiance are kept apart for the light simulation.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "skydome/core/geodesy.hpp"
#include "skydome/core/time.hpp"
#include "skydome/simulation/atmosphere.hpp"
#include "skydome/simulation/clouds.hpp"
#include "skydome/simulation/sun_disk.hpp"
#include "skydome/sky/dome_grid.hpp"

namespace skydome {

struct TrueSkyOptions {
  AtmosphereParams atmosphere;
  /// No value: a clear sky.
  std::optional<CloudParams> clouds;
  SunDisk sun_disk;
  /// The tabulated dome (W = 2 H); 1024 x 512 resolves the aureole and cloud edges.
  DomeGrid grid{1024, 512};
  /// Worker threads for the tabulation (0: TBB's default). The result does not depend on it.
  int threads = 0;

  void Validate() const;
};

/// One direction's sky: spectral radiance (sun disk left out) and the slant cloud optical depth
/// the view ray crossed (0: no cloud).
struct SkySample {
  Spectrum radiance{};
  double cloud_optical_depth = 0;
};

/// The sky evaluated per direction, from any observer position (ENU metres).
class TrueSkyModel {
 public:
  /// `sun_dir_enu` need not be unit; throws InputError on bad options or a zero/non-finite sun.
  TrueSkyModel(const TrueSkyOptions& options, const Eigen::Vector3d& sun_dir_enu);

  const TrueSkyOptions& options() const { return options_; }
  const SingleScatteringSky& atmosphere() const { return atmosphere_; }
  const std::optional<CloudLayer>& clouds() const { return clouds_; }
  const Eigen::Vector3d& sun_direction_enu() const { return sun_dir_; }

  /// The sky along a unit ENU view direction from an ENU point (0 below the horizon plane).
  SkySample Evaluate(const Eigen::Vector3d& observer_enu_m, const Eigen::Vector3d& view_dir) const;
  /// Direct solar irradiance at normal incidence at an ENU point, after the air and the clouds.
  Spectrum DirectIrradiance(const Eigen::Vector3d& observer_enu_m) const;
  /// The clear sky's diffuse irradiance on a horizontal surface at the cloud layer's foot (the
  /// skylight that lights the clouds), from a coarse quadrature at the ENU origin.
  const Spectrum& clear_sky_irradiance() const { return clear_sky_irradiance_; }

 private:
  TrueSkyOptions options_;
  Eigen::Vector3d sun_dir_;
  SingleScatteringSky atmosphere_;
  std::optional<CloudLayer> clouds_;
  Spectrum clear_sky_irradiance_{};
};

/// The sky tabulated on a dome for one observer.
class TrueSky {
 public:
  /// Tabulates every direction of `options.grid` seen from `observer_enu_m` (each pixel written
  /// by its index: bit-identical whatever the thread count).
  TrueSky(const TrueSkyOptions& options, const Eigen::Vector3d& sun_dir_enu,
          const Eigen::Vector3d& observer_enu_m);
  /// The sun by core's SPA (topocentric, refracted) at the site and instant.
  static TrueSky ForSiteAndTime(const TrueSkyOptions& options, const Geodetic& site,
                                const UtcTime& time, const Eigen::Vector3d& observer_enu_m);

  const TrueSkyModel& model() const { return model_; }
  const Eigen::Vector3d& observer_enu_m() const { return observer_; }
  const Eigen::Vector3d& sun_direction_enu() const { return model_.sun_direction_enu(); }
  /// The truth dome: linear camera RGB (CameraRgbMap), sun disk left out, lower hemisphere zero.
  const Dome& dome() const { return dome_; }
  /// Per pixel (row-major) the slant cloud optical depth of the view ray, 0 where clear.
  const std::vector<float>& cloud_optical_depth() const { return cloud_optical_depth_; }

  /// Bilinear lookup of the truth dome (no sun disk).
  Eigen::Vector3d RadianceRgb(const Eigen::Vector3d& dir_enu) const;
  /// The same plus the sun disk (limb-darkened, carrying the direct irradiance), for rendering.
  Eigen::Vector3d RadianceWithSunRgb(const Eigen::Vector3d& dir_enu) const;
  /// Direct solar irradiance at normal incidence at the observer, after the air and the clouds.
  const Spectrum& direct_irradiance() const { return direct_; }
  Eigen::Vector3d DirectIrradianceRgb() const;

 private:
  TrueSkyModel model_;
  Eigen::Vector3d observer_;
  Dome dome_;
  std::vector<float> cloud_optical_depth_;
  Spectrum direct_{};
};

}  // namespace skydome
