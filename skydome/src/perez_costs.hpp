#pragma once
// Internal to perez_fit.cpp: the Perez fit's cost functions with their derivatives written out.
// Ceres' automatic differentiation carries a 6-wide Jet through every exp of every residual at
// every iteration; the fit spent most of its time there (perf on balanced, clear 101: the Jets,
// their exp and cos about half the run). Value and derivatives agree with the Jets' to rounding
// (test_perez_costs.cpp, with central differences as a second reference).
#include <ceres/sized_cost_function.h>

#include <array>

namespace skydome::sky_internal {

/// A sample's constant part: its guarded cos theta, gamma and cos^2 gamma; the sun's zenith.
struct PerezSampleGeometry {
  double cos_zenith_guarded = 1, gamma_rad = 0, cos2_gamma = 1;
  double sun_zenith_rad = 0, cos2_sun_zenith = 1;
  PerezSampleGeometry() = default;
  PerezSampleGeometry(double cos_zenith, double gamma_rad, double sun_zenith_rad);
};

/// What a shape (a, log(-b), c, log(-d), e) gives every sample alike: its coefficients and the
/// normalisation f(0, theta_sun) = G0 Is with G0 = 1 + a exp(b), Is = 1 + c exp(d theta_sun) +
/// e cos^2 theta_sun.
struct PerezShapeTerms {
  double a = 0, b = 0, c = 0, d = 0, e = 0;
  double e_zenith = 0, x_sun = 0, grad0 = 0, indic_sun = 0;
  PerezShapeTerms() = default;
  PerezShapeTerms(const double* shape, double sun_zenith_rad, double cos2_sun_zenith);
};

/// The terms of the last shape asked for. Ceres evaluates every residual of a problem at one
/// point before it moves, so the 4 exps of the shape are paid once per evaluation, not per
/// residual. Not thread-safe: one cache per problem, and a problem is solved on one thread
/// (PerezFitOptions::num_threads parallelises over problems). The terms do not depend on
/// whether they came from the cache, so neither does the fit.
class PerezShapeCache {
 public:
  explicit PerezShapeCache(double sun_zenith_rad);
  const PerezShapeTerms& At(const double* shape);
  /// exp(log_lz) of the last log Lz asked for: a problem's residuals are channel after channel,
  /// so one exp per channel and evaluation instead of one per residual (the same value: exp of
  /// the same argument).
  double Lz(double log_lz);

 private:
  double sun_zenith_rad_, cos2_sun_zenith_;
  std::array<double, 5> shape_{};
  bool valid_ = false;
  PerezShapeTerms terms_;
  double log_lz_ = 0, lz_ = 1;
  bool lz_valid_ = false;
};

/// The model Lz f(theta, gamma) / f(0, theta_sun) at shape = (a, log(-b), c, log(-d), e) and
/// log Lz, and its gradient: d/d shape[0..4] in `d_shape`, d/d log Lz in `d_log_lz` (either may
/// be null).
double PerezModelAndGradient(const PerezSampleGeometry& g, const PerezShapeTerms& k, double log_lz, double* d_shape,
                             double* d_log_lz);
/// The same with Lz = exp(log Lz) given.
double PerezModelAndGradientAtLz(const PerezSampleGeometry& g, const PerezShapeTerms& k, double lz, double* d_shape,
                                 double* d_log_lz);
double PerezModelAndGradient(const PerezSampleGeometry& g, const double* shape, double log_lz, double* d_shape,
                             double* d_log_lz);

/// (model - observed) * factor, the residual of one sample in one channel (blocks: shape, log Lz).
/// `cache` is shared by the problem's residuals (may be null: no cache).
class PerezSampleCost final : public ceres::SizedCostFunction<1, 5, 1> {
 public:
  PerezSampleCost(const PerezSampleGeometry& g, double observed, double factor, PerezShapeCache* cache = nullptr)
      : g_(g), observed_(observed), factor_(factor), cache_(cache) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  PerezSampleGeometry g_;
  double observed_, factor_;
  PerezShapeCache* cache_;
};

/// weight * (floor - indicatrix(gamma)) where the indicatrix is below `floor`, else 0: a one-sided
/// linear penalty (zero with zero gradient above the floor). Block: shape. `cache` as above.
class IndicatrixPenaltyCost final : public ceres::SizedCostFunction<1, 5> {
 public:
  IndicatrixPenaltyCost(double gamma_rad, double floor, double weight, PerezShapeCache* cache = nullptr);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  double gamma_rad_, cos2_gamma_, floor_, weight_;
  PerezShapeCache* cache_;
};

/// weight * max(0, floor - G0), G0 = 1 + a exp(b) the gradation at the zenith (its minimum over
/// the hemisphere for a < 0, b < 0): keeps the horizon within 1 / floor times the zenith.
class GradationPenaltyCost final : public ceres::SizedCostFunction<1, 5> {
 public:
  GradationPenaltyCost(double floor, double weight, PerezShapeCache* cache = nullptr);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  double floor_, weight_;
  PerezShapeCache* cache_;
};

}  // namespace skydome::sky_internal
