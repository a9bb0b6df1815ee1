// The Perez fit's cost functions with their derivatives written out (perez_costs.hpp).
#include "perez_costs.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "skydome/sky/perez.hpp"

namespace skydome::sky_internal {

PerezSampleGeometry::PerezSampleGeometry(double cos_zenith, double gamma, double sun_zenith)
    : cos_zenith_guarded(cos_zenith > kPerezMinCosZenith ? cos_zenith : kPerezMinCosZenith),
      gamma_rad(gamma),
      sun_zenith_rad(sun_zenith) {
  const double cg = std::cos(gamma), cs = std::cos(sun_zenith);
  cos2_gamma = cg * cg;
  cos2_sun_zenith = cs * cs;
}

PerezShapeTerms::PerezShapeTerms(const double* shape, double sun_zenith_rad, double cos2_sun_zenith)
    : a(shape[0]), b(-std::exp(shape[1])), c(shape[2]), d(-std::exp(shape[3])), e(shape[4]) {
  e_zenith = std::exp(b / 1.0);
  x_sun = std::exp(d * sun_zenith_rad);
  grad0 = 1.0 + a * e_zenith;
  indic_sun = 1.0 + c * x_sun + e * cos2_sun_zenith;
}

PerezShapeCache::PerezShapeCache(double sun_zenith_rad) : sun_zenith_rad_(sun_zenith_rad) {
  const double cs = std::cos(sun_zenith_rad);
  cos2_sun_zenith_ = cs * cs;
}

const PerezShapeTerms& PerezShapeCache::At(const double* shape) {
  if (!valid_ || !std::equal(shape_.begin(), shape_.end(), shape)) {
    std::copy(shape, shape + 5, shape_.begin());
    terms_ = PerezShapeTerms(shape, sun_zenith_rad_, cos2_sun_zenith_);
    valid_ = true;
  }
  return terms_;
}

// With G = 1 + a exp(b / cos theta), I = 1 + c exp(d gamma) + e cos^2 gamma and G0, Is their
// values at the zenith and at the sun's zenith angle, the model is m = Lz G I / (G0 Is); each
// derivative is that of the numerator over the denominator minus m times the denominator's
// log-derivative, which stays finite where G or I is 0. b = -exp(shape[1]) and d = -exp(shape[3])
// put a factor b and d on their derivatives.
double PerezShapeCache::Lz(double log_lz) {
  // Compared by bits: a NaN is its own key too, and -0 and +0 give the same exp anyway.
  if (!lz_valid_ || std::memcmp(&log_lz_, &log_lz, sizeof log_lz) != 0) {
    log_lz_ = log_lz;
    lz_ = std::exp(log_lz);
    lz_valid_ = true;
  }
  return lz_;
}

double PerezModelAndGradient(const PerezSampleGeometry& g, const PerezShapeTerms& k, double log_lz, double* d_shape,
                             double* d_log_lz) {
  return PerezModelAndGradientAtLz(g, k, std::exp(log_lz), d_shape, d_log_lz);
}

double PerezModelAndGradientAtLz(const PerezSampleGeometry& g, const PerezShapeTerms& k, double lz, double* d_shape,
                                 double* d_log_lz) {
  const double e_theta = std::exp(k.b / g.cos_zenith_guarded), x_gamma = std::exp(k.d * g.gamma_rad);
  const double grad = 1.0 + k.a * e_theta, indic = 1.0 + k.c * x_gamma + k.e * g.cos2_gamma;
  const double m = lz * ((grad * indic) / (k.grad0 * k.indic_sun));
  if (d_log_lz) *d_log_lz = m;
  if (d_shape) {
    const double r = lz / (k.grad0 * k.indic_sun);
    d_shape[0] = r * e_theta * indic - m * k.e_zenith / k.grad0;
    d_shape[1] = k.b * (r * k.a * e_theta * indic / g.cos_zenith_guarded - m * k.a * k.e_zenith / k.grad0);
    d_shape[2] = r * grad * x_gamma - m * k.x_sun / k.indic_sun;
    d_shape[3] = k.d * k.c * (r * grad * g.gamma_rad * x_gamma - m * g.sun_zenith_rad * k.x_sun / k.indic_sun);
    d_shape[4] = r * grad * g.cos2_gamma - m * g.cos2_sun_zenith / k.indic_sun;
  }
  return m;
}

double PerezModelAndGradient(const PerezSampleGeometry& g, const double* shape, double log_lz, double* d_shape,
                             double* d_log_lz) {
  return PerezModelAndGradient(g, PerezShapeTerms(shape, g.sun_zenith_rad, g.cos2_sun_zenith), log_lz, d_shape,
                               d_log_lz);
}

bool PerezSampleCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  double* d_shape = jacobians ? jacobians[0] : nullptr;
  double* d_log_lz = jacobians ? jacobians[1] : nullptr;
  const double* shape = parameters[0];
  const double m =
      cache_ ? PerezModelAndGradientAtLz(g_, cache_->At(shape), cache_->Lz(parameters[1][0]), d_shape, d_log_lz)
             : PerezModelAndGradient(g_, shape, parameters[1][0], d_shape, d_log_lz);
  residuals[0] = (m - observed_) * factor_;
  if (d_shape) {
    for (int i = 0; i < 5; ++i) d_shape[i] *= factor_;
  }
  if (d_log_lz) *d_log_lz *= factor_;
  return true;  // as the Jets did: Ceres itself refuses a non-finite residual or Jacobian
}

IndicatrixPenaltyCost::IndicatrixPenaltyCost(double gamma_rad, double floor, double weight, PerezShapeCache* cache)
    : gamma_rad_(gamma_rad), floor_(floor), weight_(weight), cache_(cache) {
  const double cg = std::cos(gamma_rad);
  cos2_gamma_ = cg * cg;
}

bool IndicatrixPenaltyCost::Evaluate(double const* const* parameters, double* residuals,
                                     double** jacobians) const {
  const double* shape = parameters[0];
  const double c = shape[2], d = cache_ ? cache_->At(shape).d : -std::exp(shape[3]), e = shape[4];
  const double x = std::exp(d * gamma_rad_);
  const double indic = 1.0 + c * x + e * cos2_gamma_;
  const bool below = indic < floor_;
  residuals[0] = below ? weight_ * (floor_ - indic) : 0.0;
  if (jacobians && jacobians[0]) {
    double* j = jacobians[0];
    j[0] = j[1] = 0.0;
    j[2] = below ? -weight_ * x : 0.0;
    j[3] = below ? -weight_ * c * gamma_rad_ * x * d : 0.0;
    j[4] = below ? -weight_ * cos2_gamma_ : 0.0;
  }
  return true;
}

GradationPenaltyCost::GradationPenaltyCost(double floor, double weight, PerezShapeCache* cache)
    : floor_(floor), weight_(weight), cache_(cache) {}

bool GradationPenaltyCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const double* shape = parameters[0];
  const double a = shape[0], b = cache_ ? cache_->At(shape).b : -std::exp(shape[1]);
  const double e_zenith = std::exp(b);
  const double grad0 = 1.0 + a * e_zenith;
  const bool below = grad0 < floor_;
  residuals[0] = below ? weight_ * (floor_ - grad0) : 0.0;
  if (jacobians && jacobians[0]) {
    double* j = jacobians[0];
    j[0] = below ? -weight_ * e_zenith : 0.0;
    j[1] = below ? -weight_ * a * e_zenith * b : 0.0;  // d b / d log(-b) = b
    j[2] = j[3] = j[4] = 0.0;
  }
  return true;
}

}  // namespace skydome::sky_internal
