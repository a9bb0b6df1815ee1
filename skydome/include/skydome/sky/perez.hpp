#pragma once
// The Perez all-weather sky model (Perez, Seals and Michalsky 1993), templated so that Ceres can
// differentiate it. Relative radiance
//   f(theta, gamma) = (1 + a exp(b / cos theta)) (1 + c exp(d gamma) + e cos^2 gamma),
// theta the zenith angle of the view, gamma its angle to the sun; the sky is L = Lz f(theta, gamma)
// / f(0, theta_sun), so that L(zenith) = Lz.
//
// Horizon guard: b / cos theta is 0/0-like at the horizon (theta = 90 deg). The model is
// evaluated with cos theta clamped to at least kPerezMinCosZenith (cos 89.43 deg). With b < 0 the
// term exp(b / cos theta) and its derivatives vanish smoothly there; the clamp keeps them finite
// for any b (during a fit, or for a user's b >= 0) and makes the horizon row equal the row just
// above it.
#include <cmath>

namespace skydome {

inline constexpr double kPerezMinCosZenith = 0.01;

/// The five shape coefficients of the Perez model. Physical skies have b < 0 and d < 0.
template <typename T>
struct PerezCoefficients {
  T a, b, c, d, e;
};

/// Gradation term 1 + a exp(b / cos theta), with the horizon guard.
template <typename T>
T PerezGradation(const PerezCoefficients<T>& k, double cos_zenith) {
  using std::exp;
  const double cos_guarded = cos_zenith > kPerezMinCosZenith ? cos_zenith : kPerezMinCosZenith;
  return T(1.0) + k.a * exp(k.b / T(cos_guarded));
}

/// Indicatrix term 1 + c exp(d gamma) + e cos^2 gamma, gamma in radians, with cos gamma given
/// (shared by the channels of one direction).
template <typename T>
T PerezIndicatrix(const PerezCoefficients<T>& k, double gamma_rad, double cos_gamma) {
  using std::exp;
  return T(1.0) + k.c * exp(k.d * T(gamma_rad)) + k.e * T(cos_gamma * cos_gamma);
}

/// Indicatrix term 1 + c exp(d gamma) + e cos^2 gamma, gamma in radians.
template <typename T>
T PerezIndicatrix(const PerezCoefficients<T>& k, double gamma_rad) {
  return PerezIndicatrix(k, gamma_rad, std::cos(gamma_rad));
}

/// f(theta, gamma): the unnormalised relative radiance.
template <typename T>
T PerezRelative(const PerezCoefficients<T>& k, double cos_zenith, double gamma_rad) {
  return PerezGradation(k, cos_zenith) * PerezIndicatrix(k, gamma_rad);
}

/// L(theta, gamma) / Lz = f(theta, gamma) / f(0, theta_sun): 1 at the zenith.
template <typename T>
T PerezRelativeToZenith(const PerezCoefficients<T>& k, double cos_zenith, double gamma_rad,
                        double sun_zenith_rad) {
  return PerezRelative(k, cos_zenith, gamma_rad) / PerezRelative(k, 1.0, sun_zenith_rad);
}

}  // namespace skydome
