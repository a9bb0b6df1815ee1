#include "skydome/simulation/clouds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;

void Require(bool ok, const std::string& field, const std::string& why) {
  if (!ok) throw InputError("CloudParams." + field + ": " + why);
}

}  // namespace

void CloudParams::Validate() const {
  Require(std::isfinite(cover) && cover >= 0 && cover <= 1, "cover", "must be in [0, 1]");
  Require(std::isfinite(height_m) && height_m > 0 && height_m < 20e3, "height_m",
          "must be in (0, 20 km)");
  Require(std::isfinite(feature_size_m) && feature_size_m > 0, "feature_size_m",
          "must be finite and > 0");
  Require(octaves >= 1 && octaves <= 12, "octaves", "must be in 1..12");
  Require(std::isfinite(optical_depth_max) && optical_depth_max >= 0, "optical_depth_max",
          "must be finite and >= 0");
  Require(std::isfinite(optical_depth_floor) && optical_depth_floor >= 0 &&
              optical_depth_floor <= optical_depth_max,
          "optical_depth_floor", "must be finite, >= 0 and <= optical_depth_max");
  Require(std::isfinite(asymmetry) && asymmetry >= 0 && asymmetry < 1, "asymmetry",
          "must be in [0, 1)");
  Require(std::isfinite(min_path_cosine) && min_path_cosine > 0 && min_path_cosine <= 1,
          "min_path_cosine", "must be in (0, 1]");
  Require(offset_m.allFinite(), "offset_m", "must be finite");
}

double TwoStreamTransmittance(double tau, double g, double mu0) {
  const double t = (1 - g) * tau;
  return (0.5 + 0.75 * mu0 + (0.5 - 0.75 * mu0) * std::exp(-t / mu0)) / (1 + 0.75 * t);
}

CloudLayer::CloudLayer(const CloudParams& params, double earth_radius_m, double ground_altitude_m)
    : params_((params.Validate(), params)),
      layer_radius_m_(earth_radius_m + ground_altitude_m + params.height_m) {
  fbm_.octaves = params_.octaves;
  fbm_.seed = params_.seed;
  // The noise's distribution over a patch of ~100 x 100 cells sets the cover threshold.
  constexpr int kSide = 256;
  std::vector<double> sample;
  sample.reserve(kSide * kSide);
  for (int j = 0; j < kSide; ++j) {
    for (int i = 0; i < kSide; ++i) sample.push_back(fbm_(0.39 * i + 0.13, 0.39 * j + 0.71));
  }
  std::sort(sample.begin(), sample.end());
  const auto quantile = [&](double q) {
    return sample[std::min(kSide * kSide - 1, int(q * (kSide * kSide - 1) + 0.5))];
  };
  dense_ = quantile(0.995);
  if (params_.cover <= 0) {
    threshold_ = std::numeric_limits<double>::infinity();
  } else if (params_.cover >= 1) {
    threshold_ = -0.05;  // below any noise value (they lie in [0, 1]): cloud everywhere
  } else {
    threshold_ = quantile(1 - params_.cover);
  }
  dense_ = std::max(dense_, threshold_ + 1e-3);
}

double CloudLayer::Density(double x_m, double y_m) const {
  return fbm_((x_m + params_.offset_m.x()) / params_.feature_size_m,
              (y_m + params_.offset_m.y()) / params_.feature_size_m);
}

double CloudLayer::VerticalOpticalDepth(double x_m, double y_m) const {
  const double d = Density(x_m, y_m);
  if (!(d > threshold_)) return 0;
  const double e = std::clamp((d - threshold_) / (dense_ - threshold_), 0.0, 1.0);
  return params_.optical_depth_floor +
         (params_.optical_depth_max - params_.optical_depth_floor) * e;
}

std::optional<double> CloudLayer::Intersect(const Eigen::Vector3d& p,
                                            const Eigen::Vector3d& dir) const {
  const double c = p.squaredNorm() - layer_radius_m_ * layer_radius_m_;
  if (c >= 0) return std::nullopt;  // at or above the layer
  const double b = p.dot(dir);
  return -b + std::sqrt(b * b - c);  // from inside a sphere there is always an exit
}

double CloudLayer::PathCosine(const Eigen::Vector3d& at, const Eigen::Vector3d& dir) const {
  return std::max(params_.min_path_cosine, std::abs(dir.dot(at.normalized())));
}

double CloudLayer::SlantOpticalDepth(const Eigen::Vector3d& p, const Eigen::Vector3d& dir) const {
  const std::optional<double> t = Intersect(p, dir);
  if (!t) return 0;
  const Eigen::Vector3d q = p + *t * dir;
  const double tau = VerticalOpticalDepth(q.x(), q.y());
  return tau > 0 ? tau / PathCosine(q, dir) : 0.0;
}

double CloudLayer::SunTransmittance(const Eigen::Vector3d& p, const Eigen::Vector3d& sun) const {
  const double tau = SlantOpticalDepth(p, sun);
  return tau > 0 ? std::exp(-tau) : 1.0;
}

CloudShading CloudLayer::Shade(const Eigen::Vector3d& at, const Eigen::Vector3d& view,
                               const Eigen::Vector3d& sun, const Spectrum& sun_irradiance,
                               const Spectrum& sky_irradiance) const {
  CloudShading out;
  const double tau = VerticalOpticalDepth(at.x(), at.y());
  if (tau <= 0) return out;
  const Eigen::Vector3d up = at.normalized();
  const double mu_v = PathCosine(at, view);
  out.transmittance = std::exp(-tau / mu_v);
  const double g = params_.asymmetry;
  // Diffuse skylight through the slab (taken at the mean cosine 1/2), leaving it Lambertian.
  const double sky_share = TwoStreamTransmittance(tau, g, 0.5) / kPi;
  double sun_single = 0, sun_diffuse = 0;
  const double mu_s_true = sun.dot(up);
  if (mu_s_true > 0) {
    const double mu_s = std::max(params_.min_path_cosine, mu_s_true);
    // The plane-parallel slab's singly scattered light leaving its base:
    // P mu_s / (mu_s - mu_v) (e^{-tau/mu_s} - e^{-tau/mu_v}), whose limit is tau/mu e^{-tau/mu}.
    const double phase = HenyeyGreensteinPhase(view.dot(sun), g);
    const double es = std::exp(-tau / mu_s);
    const double ev = out.transmittance;
    const double geometry = std::abs(mu_s - mu_v) > 1e-6 ? mu_s / (mu_s - mu_v) * (es - ev)
                                                         : tau / mu_v * ev;
    sun_single = phase * geometry;
    // What the two-stream slab transmits diffusely, minus the direct beam.
    sun_diffuse =
        std::max(0.0, TwoStreamTransmittance(tau, g, mu_s) - es) * mu_s_true / kPi;
  }
  for (int k = 0; k < kBandCount; ++k) {
    out.radiance[k] = sun_irradiance[k] * (sun_single + sun_diffuse) + sky_irradiance[k] * sky_share;
  }
  return out;
}

}  // namespace skydome
