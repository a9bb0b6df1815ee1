#include "skydome/simulation/true_sky.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/core/solar_position.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d UnitSun(const Eigen::Vector3d& sun) {
  if (!sun.allFinite() || sun.squaredNorm() == 0) {
    throw InputError("true sky: the sun direction must be finite and non-zero");
  }
  return sun.normalized();
}

}  // namespace

void TrueSkyOptions::Validate() const {
  atmosphere.Validate();
  if (clouds) clouds->Validate();
  sun_disk.Validate();
  grid.Validate();
  if (threads < 0) throw InputError("TrueSkyOptions.threads: must be >= 0");
}

TrueSkyModel::TrueSkyModel(const TrueSkyOptions& options, const Eigen::Vector3d& sun_dir_enu)
    : options_((options.Validate(), options)),
      sun_dir_(UnitSun(sun_dir_enu)),
      atmosphere_(options.atmosphere) {
  if (options_.clouds) {
    clouds_.emplace(*options_.clouds, options_.atmosphere.earth_radius_m,
                    options_.atmosphere.ground_altitude_m);
  }
  // Skylight on a horizontal surface: midpoint rule, 8 zenith x 16 azimuth cells, clear sky.
  constexpr int kZenith = 8, kAzimuth = 16;
  const double dz = kPi / 2 / kZenith, da = 2 * kPi / kAzimuth;
  for (int i = 0; i < kZenith; ++i) {
    const double z = (i + 0.5) * dz;
    for (int j = 0; j < kAzimuth; ++j) {
      const Eigen::Vector3d d = EnuFromZenithAzimuth(z, (j + 0.5) * da);
      const Spectrum l = atmosphere_.Radiance(Eigen::Vector3d::Zero(), d, sun_dir_);
      for (int k = 0; k < kBandCount; ++k) {
        clear_sky_irradiance_[k] += l[k] * std::cos(z) * std::sin(z) * dz * da;
      }
    }
  }
}

SkySample TrueSkyModel::Evaluate(const Eigen::Vector3d& observer_enu_m,
                                 const Eigen::Vector3d& view_dir) const {
  SkySample out;
  if (view_dir.z() < 0) return out;
  const Eigen::Vector3d p = atmosphere_.PlanetFromEnu(observer_enu_m);
  const double t_top = atmosphere_.DistanceToTopM(p, view_dir);
  const CloudOccluder* occluder = nullptr;
  std::optional<CloudOccluder> occluder_storage;
  std::optional<double> t_cloud;
  if (clouds_) {
    occluder = &occluder_storage.emplace(*clouds_);
    t_cloud = clouds_->Intersect(p, view_dir);
  }
  if (!t_cloud || *t_cloud >= t_top) {
    out.radiance = atmosphere_.March(p, view_dir, 0, t_top, sun_dir_, occluder).radiance;
    return out;
  }
  // Air in front of the cloud, the cloud (its light and what it lets through), the air behind.
  const PathRadiance front = atmosphere_.March(p, view_dir, 0, *t_cloud, sun_dir_, occluder);
  const PathRadiance behind = atmosphere_.March(p, view_dir, *t_cloud, t_top, sun_dir_, occluder);
  const Eigen::Vector3d at = p + *t_cloud * view_dir;
  const Spectrum sun_transmittance = atmosphere_.SunTransmittance(at, sun_dir_);
  Spectrum sun_at_cloud{};
  for (int k = 0; k < kBandCount; ++k) {
    sun_at_cloud[k] = atmosphere_.solar_irradiance()[k] * sun_transmittance[k];
  }
  const CloudShading cloud =
      clouds_->Shade(at, view_dir, sun_dir_, sun_at_cloud, clear_sky_irradiance_);
  for (int k = 0; k < kBandCount; ++k) {
    out.radiance[k] = front.radiance[k] + front.transmittance[k] *
                                              (cloud.transmittance * behind.radiance[k] +
                                               cloud.radiance[k]);
  }
  out.cloud_optical_depth = clouds_->SlantOpticalDepth(p, view_dir);
  return out;
}

Spectrum TrueSkyModel::DirectIrradiance(const Eigen::Vector3d& observer_enu_m) const {
  Spectrum e = atmosphere_.DirectIrradiance(observer_enu_m, sun_dir_);
  if (clouds_) {
    const double t =
        clouds_->SunTransmittance(atmosphere_.PlanetFromEnu(observer_enu_m), sun_dir_);
    for (double& v : e) v *= t;
  }
  return e;
}

TrueSky::TrueSky(const TrueSkyOptions& options, const Eigen::Vector3d& sun_dir_enu,
                 const Eigen::Vector3d& observer_enu_m)
    : model_(options, sun_dir_enu), observer_(observer_enu_m), dome_(options.grid) {
  if (!observer_.allFinite()) throw InputError("TrueSky: the observer position must be finite");
  const DomeGrid& grid = dome_.grid;
  cloud_optical_depth_.assign(grid.PixelCount(), 0.0f);
  const auto rows = [&](const tbb::blocked_range<int>& range) {
    for (int y = range.begin(); y < range.end(); ++y) {
      if (grid.UpperHemisphereShare(y) == 0) continue;  // the contract's zero lower hemisphere
      for (int x = 0; x < grid.width_px; ++x) {
        const SkySample s = model_.Evaluate(observer_, grid.DirectionEnu(x, y));
        dome_.Set(x, y, model_.atmosphere().rgb_map().Rgb(s.radiance).cast<float>());
        cloud_optical_depth_[std::size_t(y) * grid.width_px + x] = float(s.cloud_optical_depth);
      }
    }
  };
  if (options.threads > 0) {
    tbb::task_arena arena(options.threads);
    arena.execute([&] { tbb::parallel_for(tbb::blocked_range<int>(0, grid.height_px), rows); });
  } else {
    tbb::parallel_for(tbb::blocked_range<int>(0, grid.height_px), rows);
  }
  direct_ = model_.DirectIrradiance(observer_);
}

TrueSky TrueSky::ForSiteAndTime(const TrueSkyOptions& options, const Geodetic& site,
                                const UtcTime& time, const Eigen::Vector3d& observer_enu_m) {
  const SolarPosition sun = ComputeSolarPosition(time, site);
  TrueSkyOptions o = options;
  o.atmosphere.sun_distance_au = sun.earth_radius_au;
  return TrueSky(o, SunDirectionEnu(sun), observer_enu_m);
}

Eigen::Vector3d TrueSky::RadianceRgb(const Eigen::Vector3d& dir_enu) const {
  return dome_.LookupEnu(dir_enu);
}

Eigen::Vector3d TrueSky::RadianceWithSunRgb(const Eigen::Vector3d& dir_enu) const {
  Eigen::Vector3d l = RadianceRgb(dir_enu);
  const double disk = model_.options().sun_disk.Radiance(dir_enu, sun_direction_enu(), 1.0);
  if (disk > 0 && dir_enu.z() >= 0) l += disk * DirectIrradianceRgb();
  return l;
}

Eigen::Vector3d TrueSky::DirectIrradianceRgb() const {
  return model_.atmosphere().rgb_map().Rgb(direct_);
}

}  // namespace skydome
