#include "camera_distortion.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace skydome::camera_detail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The rational model's fold is searched on a log grid of undistorted radii: fine enough (0.1 % per
// step) to see any fold that is not an isolated double root, wide enough to reach 6e-5° from 90°.
constexpr double kFoldSearchMinRadius = 1e-6;
constexpr double kFoldSearchMaxRadius = 1e6;
constexpr int kFoldSearchRadiusSteps = 24000;
// The fisheye's on a linear grid of θ over (0, π].
constexpr int kFoldSearchAngleSteps = 20000;

// Newton's residual targets, relative to max(1, distorted radius): iterate down to the first,
// accept within the second (1e-12 of a normalised radius is 1e-9 px at f = 1000 px).
constexpr double kNewtonStopTolerance = 1e-15;
constexpr double kNewtonAcceptTolerance = 1e-12;
constexpr int kNewtonMaxIterations = 100;

// The last grid point t_i where ok(t_i) holds before the first where it fails, refined by
// bisection to adjacent doubles; nullopt if ok holds on the whole grid.
template <class Predicate, class Grid>
std::optional<double> LastOkBeforeFirstFailure(const Predicate& ok, const Grid& t_at, int steps) {
  double previous = t_at(0);
  for (int i = 1; i <= steps; ++i) {
    const double t = t_at(i);
    if (ok(t)) {
      previous = t;
      continue;
    }
    double lo = previous, hi = t;
    for (;;) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (ok(mid) ? lo : hi) = mid;
    }
    return lo;
  }
  return std::nullopt;
}

// f(t) = target for t in [0, hi), f increasing there with f(0) = 0 <= target < f(hi): Newton's
// method kept inside a shrinking bracket, bisecting whenever a step would leave it.
template <class F, class Slope>
double SolveIncreasing(const F& f, const Slope& slope, double target, double hi) {
  double lo = 0;
  double t = target < hi ? target : 0.5 * hi;
  for (int i = 0; i < 4 * kNewtonMaxIterations; ++i) {
    const double value = f(t) - target;
    if (value == 0) return t;
    (value < 0 ? lo : hi) = t;
    const double d = slope(t);
    double next = t - value / d;
    if (!(d > 0) || !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) <= 1e-16 * t) return next;
    t = next;
  }
  return t;
}

}  // namespace

Eigen::Vector2d RationalDistortion::Distort(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y();
  const double s = x * x + y * y;
  const double g = Numerator(s) / Denominator(s);
  const double p1 = k_[2], p2 = k_[3];
  return {x * g + 2 * p1 * x * y + p2 * (s + 2 * x * x),
          y * g + p1 * (s + 2 * y * y) + 2 * p2 * x * y};
}

Eigen::Matrix2d RationalDistortion::Jacobian(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y();
  const double s = x * x + y * y;
  const double n = Numerator(s), d = Denominator(s);
  const double dn = k_[0] + s * (2 * k_[1] + s * 3 * k_[4]);
  const double dd = k_[5] + s * (2 * k_[6] + s * 3 * k_[7]);
  const double g = n / d;
  const double dg = (dn * d - n * dd) / (d * d);  // dg/ds
  const double p1 = k_[2], p2 = k_[3];
  const double off_diagonal = 2 * x * y * dg + 2 * p1 * x + 2 * p2 * y;
  Eigen::Matrix2d jacobian;
  jacobian << g + 2 * x * x * dg + 2 * p1 * y + 6 * p2 * x, off_diagonal,  //
      off_diagonal, g + 2 * y * y * dg + 6 * p1 * y + 2 * p2 * x;
  return jacobian;
}

double RationalDistortion::RadialDistorted(double r) const {
  const double s = r * r;
  return r * Numerator(s) / Denominator(s);
}

double RationalDistortion::RadialSlope(double r) const {
  const double s = r * r;
  const double n = Numerator(s), d = Denominator(s);
  const double dn = k_[0] + s * (2 * k_[1] + s * 3 * k_[4]);
  const double dd = k_[5] + s * (2 * k_[6] + s * 3 * k_[7]);
  return n / d + 2 * s * (dn * d - n * dd) / (d * d);
}

bool RationalDistortion::HasRadialTerms() const {
  for (int i : {0, 1, 4, 5, 6, 7}) {
    if (k_[i] != 0) return true;
  }
  return false;
}

Fold RationalDistortion::FindFold() const {
  if (!HasRadialTerms()) return {kInfinity, kInfinity};
  // A fold is where r_d stops increasing (slope <= 0) or where g's denominator reaches 0 (a pole,
  // beyond which r_d changes sign).
  const auto ok = [this](double r) { return Denominator(r * r) > 0 && RadialSlope(r) > 0; };
  const double log_step = std::log(kFoldSearchMaxRadius / kFoldSearchMinRadius) / kFoldSearchRadiusSteps;
  const auto radius_at = [log_step](int i) { return kFoldSearchMinRadius * std::exp(log_step * i); };
  const std::optional<double> fold = LastOkBeforeFirstFailure(ok, radius_at, kFoldSearchRadiusSteps);
  if (!fold) return {kFoldSearchMaxRadius, RadialDistorted(kFoldSearchMaxRadius)};
  const double next = std::nextafter(*fold, kInfinity);
  const bool pole = !(Denominator(next * next) > 0);
  return {*fold, pole ? kInfinity : RadialDistorted(*fold)};
}

bool RationalDistortion::InDomain(const Eigen::Vector2d& xy, const Fold& fold) const {
  return xy.norm() < fold.undistorted && Jacobian(xy).determinant() > 0;
}

std::optional<Eigen::Vector2d> RationalDistortion::Undistort(const Eigen::Vector2d& xy_d,
                                                             const Fold& fold) const {
  const double rho = xy_d.norm();
  if (!std::isfinite(rho)) return std::nullopt;
  if (rho == 0) return Eigen::Vector2d::Zero();
  // Start from the radial part's exact inverse on its increasing branch; the 2-D Newton below then
  // only has the tangential terms to absorb.
  double r0 = rho;
  if (HasRadialTerms()) {
    if (rho < fold.distorted) {
      r0 = SolveIncreasing([this](double r) { return RadialDistorted(r); },
                           [this](double r) { return RadialSlope(r); }, rho, fold.undistorted);
    } else if (!HasTangentialTerms()) {
      return std::nullopt;  // beyond the image of the fold: no ray distorts to here
    } else {
      r0 = fold.undistorted * (1 - 1e-6);
    }
  }
  Eigen::Vector2d xy = xy_d * (r0 / rho);
  Eigen::Vector2d residual = Distort(xy) - xy_d;
  const double scale = std::max(1.0, rho);
  for (int i = 0; i < kNewtonMaxIterations && residual.norm() > kNewtonStopTolerance * scale; ++i) {
    const Eigen::Matrix2d jacobian = Jacobian(xy);
    if (!(jacobian.determinant() > 0)) break;
    const Eigen::Vector2d step = jacobian.inverse() * residual;
    // Halve the step until it stays in the domain and lowers the residual.
    bool moved = false;
    for (double fraction = 1; fraction > 1e-12 && !moved; fraction *= 0.5) {
      const Eigen::Vector2d candidate = xy - fraction * step;
      if (!InDomain(candidate, fold)) continue;
      const Eigen::Vector2d candidate_residual = Distort(candidate) - xy_d;
      if (candidate_residual.norm() < residual.norm()) {
        xy = candidate;
        residual = candidate_residual;
        moved = true;
      }
    }
    if (!moved) break;
  }
  if (!(residual.norm() <= kNewtonAcceptTolerance * scale) || !InDomain(xy, fold)) return std::nullopt;
  return xy;
}

double EquidistantDistortion::ThetaDistorted(double theta_rad) const {
  const double t2 = theta_rad * theta_rad;
  return theta_rad * (1 + t2 * (k_[0] + t2 * (k_[1] + t2 * (k_[2] + t2 * k_[3]))));
}

double EquidistantDistortion::ThetaSlope(double theta_rad) const {
  const double t2 = theta_rad * theta_rad;
  return 1 + t2 * (3 * k_[0] + t2 * (5 * k_[1] + t2 * (7 * k_[2] + t2 * 9 * k_[3])));
}

Fold EquidistantDistortion::FindFold() const {
  const auto ok = [this](double theta) { return ThetaSlope(theta) > 0; };
  const auto theta_at = [](int i) { return std::numbers::pi * i / kFoldSearchAngleSteps; };
  const double theta_max =
      LastOkBeforeFirstFailure(ok, theta_at, kFoldSearchAngleSteps).value_or(std::numbers::pi);
  return {theta_max, ThetaDistorted(theta_max)};
}

std::optional<double> EquidistantDistortion::Undistort(double theta_d_rad, const Fold& fold) const {
  if (!(theta_d_rad >= 0) || !(theta_d_rad < fold.distorted)) return std::nullopt;
  const double theta = SolveIncreasing([this](double t) { return ThetaDistorted(t); },
                                       [this](double t) { return ThetaSlope(t); }, theta_d_rad,
                                       fold.undistorted);
  const double residual = std::abs(ThetaDistorted(theta) - theta_d_rad);
  if (!(residual <= kNewtonAcceptTolerance * std::max(1.0, theta_d_rad))) return std::nullopt;
  if (!(theta < fold.undistorted)) return std::nullopt;
  return theta;
}

}  // namespace skydome::camera_detail
