#pragma once
// The fit of the Perez sky model (perez.hpp) to sky samples with Ceres (paper section 3.2): per
// channel by default, robust loss, a parametrisation that keeps the sky physical, several starts
// and the parameter covariance. docs/perez_fit.md explains the choices. Ceres stays in the .cpp.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "skydome/sky/perez.hpp"
#include "skydome/sky/sky_sample.hpp"

namespace skydome {

enum class PerezFitLoss { kL2, kHuber, kCauchy };

/// The fit keeps |b| at least this: the steepest gradation of the CIE standard skies (group VI,
/// b = -0.15), so that the horizon is at most 1 / (1 - exp(-0.15)) = 7.18 times the zenith
/// (docs/perez_fit.md, "The gradation's bound").
inline constexpr double kPerezMinGradationSteepness = 0.15;

/// How the fit keeps the gradation 1 + a exp(b / cos theta) positive and its horizon bounded.
/// Both keep the horizon within 7.18 times the zenith (the b bound's figure).
enum class PerezGradationGuard {
  /// A penalty on the zenith's gradation, its minimum over the hemisphere: 1 + a exp(b) >= 1 -
  /// exp(-0.15) = 0.139. It allows a < -1 where b is steeper than -0.15, as published clear skies
  /// have (Preetham, Shirley and Smits 1999: a = -1.106 at turbidity 2), and is what positivity
  /// needs, no more (docs/perez_fit.md, "The zenith's gradation, not a >= -1, session 19").
  kZenithFloor,
  /// The box a >= -1, sufficient for positivity but stricter than needed: the fits of the clear
  /// development segments ended on it in nearly every channel. The fit of sessions 1 to 18.
  kABox,
};

/// A named starting shape; its Lz start is the closed-form scale of that shape.
struct PerezStart {
  std::string name;
  PerezCoefficients<double> k;
};

/// The 15 CIE standard skies (ISO 15469 / CIE S 011) as Perez starts, exactly
/// (CiePerezCoefficients: their exp(d pi/2) term folded into c and e), then "default-clear".
std::vector<PerezStart> DefaultPerezStarts();

struct PerezFitOptions {
  /// Robust loss on the relative residuals. Default Cauchy.
  PerezFitLoss loss = PerezFitLoss::kCauchy;
  /// Scale of the loss in relative radiance: residuals well under it count as L2. Default 0.05
  /// (5 %): the noise of a calibrated sky pixel is a few percent, a cloud is tens of percent.
  double loss_scale = 0.05;
  /// Levenberg-Marquardt iterations per start. Default 200.
  int max_iterations = 200;
  /// Starts; empty means DefaultPerezStarts(). The lowest final cost wins, ties to the first.
  std::vector<PerezStart> starts;
  /// Every start first runs this many iterations; the `finalists` lowest costs then run to the
  /// end (max_iterations). Defaults 8 and 3: most of the 16 starts cost only 8 iterations.
  int screen_iterations = 8;
  int finalists = 3;
  /// Default false: one Perez sky per channel (Lz and a..e each), as the issue asks. True: one
  /// shape a..e shared by the three channels, an Lz per channel.
  bool shared_shape = false;
  /// Compute the covariance with ceres::Covariance. Default true.
  bool compute_covariance = true;
  /// Leave out the samples flagged unreliable. Default true.
  bool reliable_only = true;
  /// Fits (channel x start) run on this many TBB threads, each Ceres solve single-threaded, so the
  /// result does not depend on it. Default 1.
  int num_threads = 1;
  /// Weight of the positivity penalties (the indicatrix's and the zenith gradation's). Default 1e3.
  double positivity_weight = 1e3;
  /// Default kZenithFloor.
  PerezGradationGuard gradation_guard = PerezGradationGuard::kZenithFloor;
};

/// The fit of one channel. The covariance is in the order (Lz, a, b, c, d, e).
struct PerezChannelFit {
  double lz = 0;
  PerezCoefficients<double> k{0, -1, 0, -1, 0};
  double final_cost = 0;  ///< Ceres' cost, 1/2 sum of robustified squared residuals.
  int iterations = 0;
  bool converged = false;
  bool covariance_ok = false;
  /// sigma^2 (J^T J)^-1 mapped to (Lz, a..e), sigma^2 = sum r^2 / (n - p); zero if not ok.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  std::string start_name;
  /// Weighted RMS of (model - observed) / observed.
  double rms_relative = 0;
  int sample_count = 0;
  /// Guards that acted, so that a clamp is visible in the report (issue 6): the shape parameters
  /// that ended within 1e-6 of their box ("a", "log(-b)", "c", "log(-d)", "e"; "1 + a exp(b)" for
  /// the zenith gradation at its floor, PerezGradationGuard::kZenithFloor), and the points of
  /// the positivity grid where the indicatrix sits below its floor (the penalty is active).
  std::vector<std::string> parameters_at_bound;
  int positivity_penalty_points = 0;

  /// The standard deviations sqrt(diag(covariance)), order (Lz, a, b, c, d, e).
  Eigen::Matrix<double, 6, 1> StandardDeviations() const;
};

struct PerezFitResult {
  std::array<PerezChannelFit, 3> channels;
  Eigen::Vector3d sun_dir_enu = Eigen::Vector3d::UnitZ();
  bool shared_shape = false;
  /// Samples closer to the horizon than perez.hpp's guard (cos zenith < kPerezMinCosZenith): the
  /// model there is evaluated at the guard, not at the sample's zenith angle.
  int horizon_guard_samples = 0;
  /// Plain-language warnings: a rank-deficient covariance (the fit is ill-posed: some parameter is
  /// not determined by the data), a parameter at a bound, an active positivity penalty, a channel
  /// that did not converge, samples at the horizon guard. Empty when none applies.
  std::vector<std::string> Warnings() const;
  /// True when every channel's Lz is finite and positive and its a..e are finite: a sky that can
  /// be evaluated.
  bool Usable() const;

  /// The fitted sky's RGB radiance in an ENU direction (the horizon guard of perez.hpp applies;
  /// zero below the horizon).
  Eigen::Vector3d RadianceEnu(const Eigen::Vector3d& dir_enu) const;
  /// A human-readable summary: per channel the parameters, their standard deviations, cost,
  /// iterations, convergence, start, RMS.
  std::string Report() const;
};

/// Fits the Perez model to the samples above the horizon (up >= 0). Residuals are relative:
/// (model - y) / max(y, 1e-3 median y), times sqrt(weight / mean weight). Throws InputError on
/// fewer than 6 usable samples, a non-finite sample or sun direction, a weight <= 0 or bad options.
PerezFitResult FitPerezSky(const std::vector<SkySample>& samples, const Eigen::Vector3d& sun_dir_enu,
                           const PerezFitOptions& options = {});

/// Fitted parametrisation x = (log Lz, a, log(-b), c, log(-d), e) to (Lz, a, b, c, d, e), and back.
Eigen::Matrix<double, 6, 1> PerezParametersFromFitted(const Eigen::Matrix<double, 6, 1>& x);
Eigen::Matrix<double, 6, 1> PerezFittedFromParameters(const Eigen::Matrix<double, 6, 1>& p);

/// The residual's model value Lz f / f(0, theta_sun) and its derivative with respect to the fitted
/// parametrisation x, by Ceres' automatic differentiation of the templated model (perez.hpp). The
/// solver uses derivatives written out by hand (skydome/src/perez_costs.hpp, faster); this is the
/// independent reference they are tested against.
struct PerezModelDerivative {
  double value = 0;
  Eigen::Matrix<double, 6, 1> gradient = Eigen::Matrix<double, 6, 1>::Zero();
};
PerezModelDerivative PerezModelAutoDiff(const Eigen::Matrix<double, 6, 1>& x, double cos_zenith,
                                        double gamma_rad, double sun_zenith_rad);

}  // namespace skydome
