#pragma once
// Internal to core: the two distortion models of Camera, their folds and their inversions.
// Coordinates are normalised (x = X/Z, y = Y/Z for the rational model), angles in radians.
#include <Eigen/Core>
#include <array>
#include <optional>

namespace skydome::camera_detail {

/// Where a radial distortion ends being one-to-one: the undistorted radius (or angle) of the fold
/// and its distorted image. `distorted` is infinite when the fold is a pole of the rational model.
struct Fold {
  double undistorted = 0;
  double distorted = 0;
};

/// OpenCV's rational model, coefficients in OpenCV's order k1 k2 p1 p2 k3 k4 k5 k6.
class RationalDistortion {
 public:
  explicit RationalDistortion(const std::array<double, 8>& k) : k_(k) {}

  /// (x, y) -> (x_d, y_d), exactly cv::projectPoints' formula.
  Eigen::Vector2d Distort(const Eigen::Vector2d& xy) const;
  /// d(x_d, y_d) / d(x, y).
  Eigen::Matrix2d Jacobian(const Eigen::Vector2d& xy) const;
  /// The first fold of the radial part r -> r g(r²), searched for r in [1e-6, 1e6]; when none is
  /// found the bound is r = 1e6 (an angle 6e-5° short of 90°), or infinity without any radial term.
  Fold FindFold() const;
  /// True where (x, y) lies inside the fold and the Jacobian's determinant is positive.
  bool InDomain(const Eigen::Vector2d& xy, const Fold& fold) const;
  /// The (x, y) in the domain that distorts to xy_d; nullopt when none is found.
  std::optional<Eigen::Vector2d> Undistort(const Eigen::Vector2d& xy_d, const Fold& fold) const;

 private:
  double Numerator(double s) const { return 1 + s * (k_[0] + s * (k_[1] + s * k_[4])); }
  double Denominator(double s) const { return 1 + s * (k_[5] + s * (k_[6] + s * k_[7])); }
  /// r_d(r) = r g(r²) and its derivative.
  double RadialDistorted(double r) const;
  double RadialSlope(double r) const;
  bool HasRadialTerms() const;
  bool HasTangentialTerms() const { return k_[2] != 0 || k_[3] != 0; }

  std::array<double, 8> k_;
};

/// OpenCV's equidistant fisheye model: θ_d = θ (1 + k1 θ² + k2 θ⁴ + k3 θ⁶ + k4 θ⁸).
class EquidistantDistortion {
 public:
  EquidistantDistortion(double k1, double k2, double k3, double k4) : k_{k1, k2, k3, k4} {}

  double ThetaDistorted(double theta_rad) const;
  double ThetaSlope(double theta_rad) const;
  /// The first maximum of θ_d(θ) in (0, π], or π when θ_d increases all the way.
  Fold FindFold() const;
  /// The θ in [0, fold.undistorted) with θ_d(θ) = theta_d; nullopt at or beyond fold.distorted.
  std::optional<double> Undistort(double theta_d_rad, const Fold& fold) const;

 private:
  std::array<double, 4> k_;
};

}  // namespace skydome::camera_detail
