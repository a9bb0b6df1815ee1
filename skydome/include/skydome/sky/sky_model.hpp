#pragma once
// A parametric sky radiance model: uniform, one of the 15 CIE standard skies, or Perez with its
// own coefficients per channel. Radiance is Lz (per channel) times the model's relative radiance,
// which is 1 at the zenith; zero below the horizon (the contract's lower hemisphere). Formulas,
// the CIE table and the horizon guard: docs/sky_models.md.
#include <Eigen/Core>
#include <array>
#include <string>

#include "skydome/sky/perez.hpp"

namespace skydome {

struct SkyModel {
  enum class Kind { kUniform, kCie, kPerez };

  Kind kind = Kind::kUniform;
  /// 1..15 for kCie, else 0.
  int cie_type = 0;
  /// Per channel R, G, B. For kCie the standard's coefficients with the indicatrix constant
  /// folded in (CiePerezCoefficients); unused for kUniform.
  std::array<PerezCoefficients<double>, 3> coefficients{};
  /// Radiance at the zenith, per channel (1, 1, 1: the relative sky of `skydome sky`).
  Eigen::Vector3d zenith_radiance_rgb = Eigen::Vector3d::Ones();

  static SkyModel Uniform(const Eigen::Vector3d& radiance_rgb = Eigen::Vector3d::Ones());
  /// Throws InputError unless 1 <= type <= 15.
  static SkyModel Cie(int type, const Eigen::Vector3d& zenith_rgb = Eigen::Vector3d::Ones());
  /// The same coefficients in R, G and B.
  static SkyModel Perez(const PerezCoefficients<double>& k,
                        const Eigen::Vector3d& zenith_rgb = Eigen::Vector3d::Ones());
  /// Coefficients per channel R, G, B.
  static SkyModel PerezRgb(const std::array<PerezCoefficients<double>, 3>& k_rgb,
                           const Eigen::Vector3d& zenith_rgb = Eigen::Vector3d::Ones());

  /// Throws InputError naming the parameter: a non-finite coefficient or zenith radiance, a
  /// negative zenith radiance, a CIE type outside 1..15, or CIE coefficients that are not the
  /// table's.
  void Validate() const;

  /// Radiance towards `dir_enu` (any non-zero vector) under a sun towards `sun_dir_enu` (any
  /// non-zero vector; the sun may be below the horizon, the formulas are evaluated as they are).
  /// Zero for dir_enu.z() < 0. Throws InputError on a zero or non-finite direction, or where a
  /// Perez channel's normalisation f(0, theta_sun) is not a positive number (the sky would not be
  /// Lz at the zenith).
  Eigen::Vector3d RadianceRgb(const Eigen::Vector3d& dir_enu,
                              const Eigen::Vector3d& sun_dir_enu) const;

  /// Shape parameters a fit adjusts per channel, besides the zenith radiance: 0 uniform, 0 CIE
  /// (a discrete choice of type), 5 Perez.
  int ShapeParameterCountPerChannel() const;
  /// All free numbers of the model in R, G, B: 3 zenith radiances plus 3 x the shape parameters.
  int ParameterCount() const { return 3 * (1 + ShapeParameterCountPerChannel()); }

  /// "uniform", "cie:12 (CIE standard clear sky, low luminance turbidity)", "perez a=.. b=.. ..".
  std::string Describe() const;
  /// The command-line name: "uniform", "cie:12", "perez".
  std::string Name() const;
};

/// The angle between two non-zero vectors, radians, accurate near 0 and pi (atan2 of the cross
/// and dot products).
double AngleBetweenRad(const Eigen::Vector3d& u, const Eigen::Vector3d& v);

}  // namespace skydome
