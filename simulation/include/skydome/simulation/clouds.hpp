#pragma once
// A procedural cloud layer: fBm noise on a thin spherical shell at a height above the ground,
// thresholded to a cover, with an optical depth that grows from 0 at the edges to thick cores.
// Seen from an observer position, so two positions see it with parallax. Its light: the sunlight
// single-scattered forward through thin parts (bright "silver" edges towards the sun), the
// diffusely transmitted sun and sky light (Eddington two-stream, grey), and the sky behind it
// seen through it. Model: docs/true_sky.md.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "skydome/simulation/atmosphere.hpp"
#include "skydome/simulation/noise.hpp"

namespace skydome {

/// The cloud layer. Defaults: broken cumulus, half the sky.
struct CloudParams {
  /// Share of the layer covered, 0 (none) .. 1 (overcast).
  double cover = 0.5;
  /// Height of the layer above the ground (the ENU origin's altitude), 1-3 km for cumulus.
  double height_m = 2000;
  /// Size of the largest noise cells on the layer.
  double feature_size_m = 3000;
  int octaves = 6;
  std::uint64_t seed = 1;
  /// Vertical optical depth at the densest cores, and the least inside a cloud (0 gives soft
  /// edges; an overcast deck wants a large floor).
  double optical_depth_max = 60;
  double optical_depth_floor = 0;
  /// Henyey-Greenstein asymmetry of the droplets (single-scatter term and two-stream scaling).
  double asymmetry = 0.85;
  /// Slant paths through the layer are capped at 1 / this cosine: a cloud is a few hundred metres
  /// thick and a few km wide, so a grazing ray does not cross it for ever.
  double min_path_cosine = 0.15;
  /// The noise's horizontal offset (m): moves the cloud field (wind) without changing its look.
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();

  /// Throws InputError naming the field (cover outside [0, 1], non-positive height or size,
  /// octaves outside 1..12, negative or non-finite optical depths, floor > max, g outside
  /// [0, 1), min_path_cosine outside (0, 1]).
  void Validate() const;
};

/// The light a cloud sends down a view ray, and how much of what lies behind it comes through.
struct CloudShading {
  Spectrum radiance{};
  double transmittance = 1;
};

class CloudLayer {
 public:
  /// `earth_radius_m` and `ground_altitude_m` as in AtmosphereParams: the layer is the sphere of
  /// radius earth_radius_m + ground_altitude_m + height_m about the planet's centre. The cover
  /// threshold is the (1 - cover) quantile of the noise over a 256 x 256 sample of the layer.
  CloudLayer(const CloudParams& params, double earth_radius_m, double ground_altitude_m);

  const CloudParams& params() const { return params_; }
  /// The noise value (0..1) and the vertical optical depth (0 outside clouds) at a horizontal
  /// ENU position of the layer, metres.
  double Density(double x_m, double y_m) const;
  double VerticalOpticalDepth(double x_m, double y_m) const;
  /// The distance along a unit direction from a planet point below the layer to the layer, if the
  /// ray goes up through it (none from above the layer).
  std::optional<double> Intersect(const Eigen::Vector3d& point_planet,
                                  const Eigen::Vector3d& dir) const;
  /// The slant optical depth of the layer along a ray (0 if it does not cross it).
  double SlantOpticalDepth(const Eigen::Vector3d& point_planet, const Eigen::Vector3d& dir) const;
  /// Transmittance of the direct sunlight to a point: exp(-slant optical depth), 1 above.
  double SunTransmittance(const Eigen::Vector3d& point_planet,
                          const Eigen::Vector3d& sun_dir) const;

  /// The cloud at the layer point `at_planet` seen along the view direction, lit by the sun
  /// (irradiance at normal incidence `sun_irradiance` at the cloud top, from `sun_dir`) and by the
  /// diffuse sky (`sky_irradiance`, on a horizontal surface).
  CloudShading Shade(const Eigen::Vector3d& at_planet, const Eigen::Vector3d& view_dir,
                     const Eigen::Vector3d& sun_dir, const Spectrum& sun_irradiance,
                     const Spectrum& sky_irradiance) const;

  double threshold() const { return threshold_; }

 private:
  double PathCosine(const Eigen::Vector3d& at_planet, const Eigen::Vector3d& dir) const;

  CloudParams params_;
  double layer_radius_m_ = 0;
  Fbm2d fbm_;
  double threshold_ = 0;  ///< clouds where the noise exceeds it
  double dense_ = 1;      ///< the noise value that gets optical_depth_max
};

/// Eddington two-stream total (direct + diffuse) transmittance of a conservative slab of optical
/// depth tau, asymmetry g, lit at cosine mu0: [1/2 + 3 mu0/4 + (1/2 - 3 mu0/4) e^(-t/mu0)] /
/// (1 + 3 t / 4), t = (1 - g) tau (Meador & Weaver 1980, conservative limit).
double TwoStreamTransmittance(double tau, double g, double mu0);

/// The cloud layer as a SunOccluder for the atmosphere's march.
class CloudOccluder : public SunOccluder {
 public:
  explicit CloudOccluder(const CloudLayer& layer) : layer_(layer) {}
  double SunTransmittance(const Eigen::Vector3d& point_planet,
                          const Eigen::Vector3d& sun_dir) const override {
    return layer_.SunTransmittance(point_planet, sun_dir);
  }

 private:
  const CloudLayer& layer_;
};

}  // namespace skydome
