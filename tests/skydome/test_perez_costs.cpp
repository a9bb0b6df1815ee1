// The Perez fit's written-out derivatives (skydome/src/perez_costs.hpp) against two independent
// references: Ceres' automatic differentiation of the templated model (PerezModelAutoDiff) and
// central differences of the value; the penalty against its one-sided formula.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "../../skydome/src/perez_costs.hpp"
#include "skydome/sky/perez.hpp"
#include "skydome/sky/perez_fit.hpp"

namespace skydome {
namespace {

using sky_internal::GradationPenaltyCost;
using sky_internal::IndicatrixPenaltyCost;
using sky_internal::PerezModelAndGradient;
using sky_internal::PerezSampleCost;
using sky_internal::PerezSampleGeometry;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// x = (log Lz, a, log(-b), c, log(-d), e) as PerezModelAutoDiff takes it.
double Written(const Vector6& x, const PerezSampleGeometry& g, Vector6* gradient) {
  const double shape[5] = {x[1], x[2], x[3], x[4], x[5]};
  double d_shape[5], d_log_lz;
  const double m = PerezModelAndGradient(g, shape, x[0], d_shape, &d_log_lz);
  if (gradient) *gradient << d_log_lz, d_shape[0], d_shape[1], d_shape[2], d_shape[3], d_shape[4];
  return m;
}

// Random shapes over the fit's box and beyond the CIE skies, views over the whole dome.
TEST(PerezCosts, ValueAndGradientAgreeWithTheJetsToRounding) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> a(-1.0, 2.0), lb(std::log(0.15), std::log(5.0)), c(-2.0, 25.0),
      ld(std::log(0.05), std::log(6.0)), e(-0.5, 1.0), cz(0.0, 1.0), gamma(0.0, M_PI), sun(0.0, 1.55);
  for (int t = 0; t < 2000; ++t) {
    Vector6 x;
    x << std::log(0.5 + t % 7), a(rng), lb(rng), c(rng), ld(rng), e(rng);
    const double cos_zenith = t % 50 == 0 ? 0.0 : cz(rng), g = gamma(rng), s = sun(rng);
    const PerezModelDerivative ad = PerezModelAutoDiff(x, cos_zenith, g, s);
    Vector6 grad;
    const double m = Written(x, {cos_zenith, g, s}, &grad);
    // Jets divide by multiplying with the reciprocal: the values agree to rounding, not bitwise.
    ASSERT_NEAR(m, ad.value, 1e-14 * std::abs(ad.value)) << "trial " << t;
    const double scale = ad.gradient.cwiseAbs().maxCoeff() + std::abs(ad.value);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(grad[i], ad.gradient[i], 1e-13 * scale) << "trial " << t << " i " << i;
  }
}

TEST(PerezCosts, GradientAgainstCentralDifferences) {
  Vector6 x;
  x << std::log(1.7), -1.0, std::log(0.32), 10.0, std::log(3.0), 0.45;
  const PerezSampleGeometry g(0.4, 1.2, 0.6);
  Vector6 grad;
  Written(x, g, &grad);
  const double h = 1e-6;
  for (int i = 0; i < 6; ++i) {
    Vector6 xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    EXPECT_NEAR(grad[i], (Written(xp, g, nullptr) - Written(xm, g, nullptr)) / (2 * h), 1e-6) << i;
  }
}

// At the horizon guard (cos theta 0 and 1e-6 read as 0.01) and with exp(b / 0.01) underflowing.
TEST(PerezCosts, FiniteAtTheHorizonGuard) {
  Vector6 x;
  x << 0.5, -1.0, std::log(0.32), 10.0, std::log(3.0), 0.45;
  Vector6 guard, at;
  const double m_guard = Written(x, {0.01, 1.2, 0.6}, &guard);
  for (double cz : {0.0, 1e-6}) {
    EXPECT_EQ(Written(x, {cz, 1.2, 0.6}, &at), m_guard);
    EXPECT_EQ(at, guard);
  }
  x[2] = std::log(50.0);
  Written(x, {0.0, 1.2, 0.6}, &at);
  EXPECT_TRUE(at.allFinite());
}

TEST(PerezCosts, SampleCostIsTheScaledResidual) {
  const PerezSampleGeometry g(0.7, 0.9, 0.5);
  const double shape[5] = {-0.9, std::log(0.4), 6.0, std::log(2.2), 0.3}, log_lz = 0.2;
  const double observed = 0.8, factor = 3.5;
  const PerezSampleCost cost(g, observed, factor);
  const double* params[2] = {shape, &log_lz};
  double residual, j_shape[5], j_lz;
  double* jacobians[2] = {j_shape, &j_lz};
  ASSERT_TRUE(cost.Evaluate(params, &residual, jacobians));
  double d_shape[5], d_lz;
  const double m = PerezModelAndGradient(g, shape, log_lz, d_shape, &d_lz);
  EXPECT_DOUBLE_EQ(residual, (m - observed) * factor);
  EXPECT_DOUBLE_EQ(j_lz, d_lz * factor);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(j_shape[i], d_shape[i] * factor) << i;
  double* only_lz[2] = {nullptr, &j_lz};  // Ceres may ask for one block's Jacobian only
  ASSERT_TRUE(cost.Evaluate(params, &residual, only_lz));
  EXPECT_DOUBLE_EQ(j_lz, d_lz * factor);
}

// The cache changes nothing: the same residuals and Jacobians, bit for bit, whether the shape's
// terms were computed for this residual or kept from the last one, and after the shape changes.
TEST(PerezCosts, TheShapeCacheGivesTheSameBits) {
  const double sun_zenith = 0.7;
  sky_internal::PerezShapeCache cache(sun_zenith);
  const PerezSampleCost cached({0.5, 1.1, sun_zenith}, 0.9, 2.0, &cache), plain({0.5, 1.1, sun_zenith}, 0.9, 2.0);
  const IndicatrixPenaltyCost pen_cached(0.3, 1e-3, 1e3, &cache), pen_plain(0.3, 1e-3, 1e3);
  const double shapes[3][5] = {{-0.9, std::log(0.4), 6.0, std::log(2.2), 0.3},
                               {-0.5, std::log(0.3), -1.5, std::log(0.5), 0.1},
                               {-0.9, std::log(0.4), 6.0, std::log(2.2), 0.3}};
  const double log_lz = -0.4;
  for (const auto& shape : shapes) {
    for (int repeat = 0; repeat < 2; ++repeat) {
      const double* params[2] = {shape, &log_lz};
      double r1, r2, j1[6], j2[6];
      double* jac1[2] = {j1, j1 + 5};
      double* jac2[2] = {j2, j2 + 5};
      cached.Evaluate(params, &r1, jac1);
      plain.Evaluate(params, &r2, jac2);
      EXPECT_EQ(r1, r2);
      for (int i = 0; i < 6; ++i) EXPECT_EQ(j1[i], j2[i]) << i;
      pen_cached.Evaluate(params, &r1, jac1);
      pen_plain.Evaluate(params, &r2, jac2);
      EXPECT_EQ(r1, r2);
      for (int i = 0; i < 5; ++i) EXPECT_EQ(j1[i], j2[i]) << i;
    }
  }
}

// A penalty's gradient below its floor against central differences of minus weight times the
// guarded quantity; and above the floor, residual and gradient 0.
template <typename Quantity>
void ExpectPenaltyGradient(const double* j, const double* shape, double weight, const Quantity& quantity) {
  const double h = 1e-7;
  for (int i = 0; i < 5; ++i) {
    double p[5], m[5];
    std::copy(shape, shape + 5, p);
    std::copy(shape, shape + 5, m);
    p[i] += h;
    m[i] -= h;
    EXPECT_NEAR(j[i], -weight * (quantity(p) - quantity(m)) / (2 * h), 1e-4) << i;
  }
}

void ExpectZeroAbove(const ceres::CostFunction& cost, const double* shape) {
  double residual, j[5];
  double* jacobians[1] = {j};
  const double* parameters[1] = {shape};
  ASSERT_TRUE(cost.Evaluate(parameters, &residual, jacobians));
  EXPECT_EQ(residual, 0.0);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(j[i], 0.0) << i;
}

// The indicatrix 1 + c exp(d gamma) + e cos^2 gamma: a shape whose c < 0 takes it below the floor
// near the sun; there the penalty is weight * (floor - indicatrix), its gradient minus weight times
// the indicatrix's; above the floor both are 0.
TEST(PerezCosts, PenaltyIsOneSidedAndLinear) {
  const double floor = 1e-3, weight = 1e3;
  const double below_shape[5] = {0, 0, -1.5, std::log(0.5), 0.1};  // at gamma 0.2: 1 - 1.357 + 0.096 < 0
  const double above_shape[5] = {0, 0, 5.0, std::log(2.0), 0.3};
  const double gamma = 0.2;
  const IndicatrixPenaltyCost cost(gamma, floor, weight);
  const auto indicatrix = [&](const double* s) {
    return PerezIndicatrix(PerezCoefficients<double>{s[0], -std::exp(s[1]), s[2], -std::exp(s[3]), s[4]}, gamma);
  };
  double residual, j[5];
  double* jacobians[1] = {j};
  const double* below[1] = {below_shape};
  ASSERT_TRUE(cost.Evaluate(below, &residual, jacobians));
  ASSERT_LT(indicatrix(below_shape), floor);
  EXPECT_NEAR(residual, weight * (floor - indicatrix(below_shape)), 1e-12 * weight);
  ExpectPenaltyGradient(j, below_shape, weight, indicatrix);
  ExpectZeroAbove(cost, above_shape);
}

// The zenith gradation 1 + a exp(b): a shape with a = -1.3, b = -0.2 puts it at 1 - 1.3 exp(-0.2)
// = -0.064, below the floor; there the penalty is weight * (floor - G0) and its gradient minus
// weight times G0's (d/d log(-b) through b = -exp(log(-b))); a = -1.1, b = -0.5 gives 0.333, above.
TEST(PerezCosts, GradationPenaltyIsOneSidedAndLinear) {
  const double floor = 1.0 - std::exp(-0.15), weight = 1e3;
  const double below_shape[5] = {-1.3, std::log(0.2), 5.0, std::log(2.0), 0.3};
  const double above_shape[5] = {-1.1, std::log(0.5), 5.0, std::log(2.0), 0.3};
  const auto zenith_gradation_typed = [](const double* s) { return 1.0 + s[0] * std::exp(-std::exp(s[1])); };
  EXPECT_NEAR(zenith_gradation_typed(below_shape), 1.0 - 1.3 * std::exp(-0.2), 1e-15);
  EXPECT_LT(zenith_gradation_typed(below_shape), 0.0) << "below zero, not only below the floor";
  const GradationPenaltyCost cost(floor, weight);
  double residual, j[5];
  double* jacobians[1] = {j};
  const double* below[1] = {below_shape};
  ASSERT_TRUE(cost.Evaluate(below, &residual, jacobians));
  EXPECT_NEAR(residual, weight * (floor - zenith_gradation_typed(below_shape)), 1e-12 * weight);
  ExpectPenaltyGradient(j, below_shape, weight, zenith_gradation_typed);
  EXPECT_GT(zenith_gradation_typed(above_shape), floor);
  ExpectZeroAbove(cost, above_shape);
}

}  // namespace
}  // namespace skydome

namespace skydome {
namespace {

// The cache's Lz is std::exp of the argument to the bit, whatever came before (the fit's
// residuals are channel after channel: the same log Lz many times, then another).
TEST(PerezCosts, TheCachedLzIsExpOfItsArgumentToTheBit) {
  sky_internal::PerezShapeCache cache(0.7);
  const double values[] = {0.3, 0.3, 0.3, -1.25, -1.25, 0.3, 0.0, -0.0, 1e-300, -745.2, 709.0,
                           std::nan(""), std::nan(""), 2.5, 2.5 + 1e-15, 2.5};
  for (double v : values) {
    const double got = cache.Lz(v), want = std::exp(v);
    if (std::isnan(want)) {
      EXPECT_TRUE(std::isnan(got));
    } else {
      EXPECT_EQ(std::memcmp(&got, &want, sizeof got), 0) << v;
    }
  }
}

// The model at a given Lz is the model at its log, value and gradient, to the bit.
TEST(PerezCosts, TheModelAtLzIsTheModelAtItsLogToTheBit) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < 500; ++t) {
    const double shape[5] = {-1 + 3 * u(rng), std::log(0.15 + 4 * u(rng)), 25 * u(rng), std::log(0.05 + 5 * u(rng)),
                             u(rng) - 0.5};
    const sky_internal::PerezSampleGeometry g(u(rng), M_PI * u(rng), 1.5 * u(rng));
    const sky_internal::PerezShapeTerms k(shape, g.sun_zenith_rad, g.cos2_sun_zenith);
    const double log_lz = 4 * u(rng) - 2;
    double d1[5], d2[5], l1, l2;
    const double m1 = sky_internal::PerezModelAndGradient(g, k, log_lz, d1, &l1);
    const double m2 = sky_internal::PerezModelAndGradientAtLz(g, k, std::exp(log_lz), d2, &l2);
    EXPECT_EQ(std::memcmp(&m1, &m2, sizeof m1), 0);
    EXPECT_EQ(std::memcmp(&l1, &l2, sizeof l1), 0);
    EXPECT_EQ(std::memcmp(d1, d2, sizeof d1), 0);
  }
}

}  // namespace
}  // namespace skydome
