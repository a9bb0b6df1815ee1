#pragma once
// Direction sampling and the glass's reflectance for the street renderer (internal).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace skydome::render {

/// An orthonormal basis (t, b, n) around a unit n (Duff et al. 2017, branchless).
inline void Basis(const Eigen::Vector3d& n, Eigen::Vector3d& t, Eigen::Vector3d& b) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double c = n.x() * n.y() * a;
  t = Eigen::Vector3d(1.0 + sign * n.x() * n.x() * a, sign * c, -sign * n.x());
  b = Eigen::Vector3d(c, sign + n.y() * n.y() * a, -n.y());
}

/// A direction around unit n with density cos(theta) / pi (Malley: a uniform disk point lifted
/// onto the hemisphere), from two numbers in [0, 1).
inline Eigen::Vector3d CosineHemisphere(const Eigen::Vector3d& n, double u1, double u2) {
  Eigen::Vector3d t, b;
  Basis(n, t, b);
  const double r = std::sqrt(u1);
  const double phi = 2.0 * std::numbers::pi * u2;
  const double z = std::sqrt(std::max(0.0, 1.0 - u1));
  return (r * std::cos(phi) * t + r * std::sin(phi) * b + z * n).normalized();
}

/// A direction uniform in the cone of half-angle `radius_rad` around unit `axis`.
inline Eigen::Vector3d UniformCone(const Eigen::Vector3d& axis, double radius_rad, double u1,
                                   double u2) {
  Eigen::Vector3d t, b;
  Basis(axis, t, b);
  const double s = std::sin(0.5 * radius_rad);
  const double one_minus_cos = u1 * 2.0 * s * s;  // 1 - cos(theta), without the cancellation
  const double cos_theta = 1.0 - one_minus_cos;
  const double sin_theta = std::sqrt(std::max(0.0, one_minus_cos * (2.0 - one_minus_cos)));
  const double phi = 2.0 * std::numbers::pi * u2;
  return (sin_theta * std::cos(phi) * t + sin_theta * std::sin(phi) * b + cos_theta * axis)
      .normalized();
}

/// Schlick's approximation of the Fresnel reflectance for the cosine of incidence.
inline double Schlick(double normal_reflectance, double cos_incidence) {
  const double m = 1.0 - std::clamp(cos_incidence, 0.0, 1.0);
  const double m2 = m * m;
  return normal_reflectance + (1.0 - normal_reflectance) * m2 * m2 * m;
}

/// The fractional part of j * (golden ratio - 1) + offset: a Weyl sequence, well spread in [0, 1).
inline double Weyl(std::uint64_t j, double offset) {
  constexpr double kAlpha = 0.6180339887498949;
  const double v = double(j) * kAlpha + offset;
  return v - std::floor(v);
}

}  // namespace skydome::render
