// A fitted Perez sky with its direction-free terms computed once (perez_sky_radiance.hpp).
#include "skydome/sky/perez_sky_radiance.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "skydome/core/error.hpp"
#include "skydome/sky/perez_fit.hpp"

namespace skydome {

PerezSkyRadiance::PerezSkyRadiance(const PerezFitResult& fit) : sun_(fit.sun_dir_enu) {
  const double sun_zenith = std::atan2(std::hypot(sun_.x(), sun_.y()), sun_.z());
  for (int c = 0; c < 3; ++c) {
    k_[c] = fit.channels[c].k;
    lz_[c] = fit.channels[c].lz;
    normaliser_[c] = PerezRelative(k_[c], 1.0, sun_zenith);  // PerezRelativeToZenith's denominator
  }
}

Eigen::Vector3d PerezSkyRadiance::operator()(const Eigen::Vector3d& dir_enu) const {
  if (!dir_enu.allFinite() || dir_enu.squaredNorm() == 0) {
    throw InputError("PerezFitResult::RadianceEnu: the direction must be finite and non-zero");
  }
  const Eigen::Vector3d d = dir_enu.normalized();
  if (d.z() < 0) return Eigen::Vector3d::Zero();
  const double gamma = std::atan2(d.cross(sun_).norm(), d.dot(sun_));
  // PerezRelative(k, d.z(), gamma) with cos gamma computed once for the three channels.
  const double cos_gamma = std::cos(gamma);
  Eigen::Vector3d out;
  for (int c = 0; c < 3; ++c) {
    const PerezCoefficients<double>& k = k_[c];
    out[c] = lz_[c] * ((PerezGradation(k, d.z()) * PerezIndicatrix(k, gamma, cos_gamma)) / normaliser_[c]);
  }
  return out;
}

PerezBagSkyRadiance::PerezBagSkyRadiance(const std::vector<PerezFitResult>& fits) {
  if (fits.empty()) throw InputError("PerezBagRadiance: no fit");
  fits_.reserve(fits.size());
  for (const PerezFitResult& f : fits) fits_.emplace_back(f);
}

Eigen::Vector3d PerezBagSkyRadiance::operator()(const Eigen::Vector3d& dir_enu) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const PerezSkyRadiance& f : fits_) sum += f(dir_enu);
  return sum / static_cast<double>(fits_.size());
}

}  // namespace skydome
