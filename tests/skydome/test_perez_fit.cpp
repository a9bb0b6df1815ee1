// The Perez fit against skies made from known parameters with the Perez formula typed again here
// (gamma by acos, not by the library's atan2), the CIE type 12 formula with its exp(d pi/2) term
// (whose Perez equivalent is a closed form), a non-Perez sky with a derived RMS bound, noise with the
// covariance's honesty, outliers against the robust loss, and the bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <functional>
#include <limits>
#include <random>

#include "skydome/core/error.hpp"
#include "skydome/sky/perez_fit.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;

struct Sky {
  double lz, a, b, c, d, e;
};

Eigen::Vector3d SunEnu(double zenith_deg, double azimuth_deg) {
  const double z = zenith_deg * kPi / 180, az = azimuth_deg * kPi / 180;
  return {std::sin(z) * std::sin(az), std::sin(z) * std::cos(az), std::cos(z)};
}

// Perez 1993, eq. 1, with the guard cos theta >= 0.01 of perez.hpp.
double PerezTyped(const Sky& s, const Eigen::Vector3d& dir, const Eigen::Vector3d& sun) {
  const Eigen::Vector3d v = dir.normalized(), u = sun.normalized();
  const double cz = std::max(v.z(), 0.01);
  const double gamma = std::acos(std::clamp(v.dot(u), -1.0, 1.0));
  const double sun_zenith = std::acos(std::clamp(u.z(), -1.0, 1.0));
  const auto f = [&](double cos_z, double g) {
    return (1 + s.a * std::exp(s.b / cos_z)) * (1 + s.c * std::exp(s.d * g) + s.e * std::cos(g) * std::cos(g));
  };
  return s.lz * f(cz, gamma) / f(1.0, sun_zenith);
}

// A Fibonacci spiral over the upper hemisphere: near-uniform in solid angle, horizon included.
std::vector<Eigen::Vector3d> HemisphereDirections(int n) {
  std::vector<Eigen::Vector3d> dirs;
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (i + 0.5) / n;
    const double r = std::sqrt(1 - z * z);
    dirs.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
  }
  return dirs;
}

std::vector<SkySample> Sample(const std::array<Sky, 3>& skies, const Eigen::Vector3d& sun,
                              const std::vector<Eigen::Vector3d>& dirs) {
  std::vector<SkySample> out;
  for (const auto& d : dirs) {
    SkySample s;
    s.dir_enu = d;
    for (int c = 0; c < 3; ++c) s.rgb[c] = static_cast<float>(PerezTyped(skies[c], d, sun));
    out.push_back(s);
  }
  return out;
}

std::array<double, 6> Params(const PerezChannelFit& f) { return {f.lz, f.k.a, f.k.b, f.k.c, f.k.d, f.k.e}; }
std::array<double, 6> Params(const Sky& s) { return {s.lz, s.a, s.b, s.c, s.d, s.e}; }

// The relative RMS, over a dense set of sky directions, of fitted against true radiance.
double RadianceRmsRelative(const PerezFitResult& fit, int c,
                           const std::function<double(const Eigen::Vector3d&)>& truth) {
  double sum = 0;
  const auto dirs = HemisphereDirections(2000);
  for (const auto& d : dirs) sum += std::pow(fit.RadianceEnu(d)[c] / truth(d) - 1, 2);
  return std::sqrt(sum / dirs.size());
}

// float samples carry a relative rounding of 6e-8: far below 1e-4, so "exact".
TEST(PerezFit, RecoversKnownSkiesToOneInTenThousand) {
  const Sky clear{1.0, -1.0, -0.32, 10.0, -3.0, 0.45}, turbid{0.7, -0.9, -0.15, 16.0, -2.8, 0.3},
      intermediate{1.3, 0.6, -0.8, 2.5, -1.6, 0.15};
  const auto dirs = HemisphereDirections(1500);
  for (double sun_zenith : {10.0, 45.0, 80.0, 90.0}) {
    const Eigen::Vector3d sun = SunEnu(sun_zenith, 135.0);
    const std::array<Sky, 3> skies{clear, turbid, intermediate};
    const PerezFitResult fit = FitPerezSky(Sample(skies, sun, dirs), sun);
    for (int c = 0; c < 3; ++c) {
      const auto got = Params(fit.channels[c]), want = Params(skies[c]);
      for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(got[i], want[i], 1e-4 * std::abs(want[i]))
            << "sun " << sun_zenith << " channel " << c << " i " << i;
      }
      EXPECT_LT(fit.channels[c].rms_relative, 1e-6);
    }
  }
}

// Preetham, Shirley and Smits 1999 (A Practical Analytic Model for Daylight, appendix A.2): the
// Perez coefficients of the luminance Y at turbidity T are A = 0.1787 T - 1.4630, B = -0.3554 T +
// 0.4275, C = -0.0227 T + 5.3251, D = 0.1206 T - 2.5771, E = -0.0670 T + 0.3703. Their clear skies
// have a < -1 (T = 2: a = -1.1056, b = -0.2833, the zenith's gradation 1 + a exp(b) = 0.167, the
// horizon 6.0 times it): the zenith floor fits them exactly, the old box a >= -1 cannot.
Sky PreethamLuminance(double turbidity, double lz) {
  const double t = turbidity;
  return {lz, 0.1787 * t - 1.4630, -0.3554 * t + 0.4275, -0.0227 * t + 5.3251, 0.1206 * t - 2.5771,
          -0.0670 * t + 0.3703};
}

TEST(PerezFit, RecoversPreethamsClearSkiesWhoseAIsBelowMinusOne) {
  const std::array<Sky, 3> skies{PreethamLuminance(2.0, 1.0), PreethamLuminance(2.3, 1.2),
                                 PreethamLuminance(3.0, 1.5)};
  EXPECT_NEAR(skies[0].a, -1.1056, 1e-12);
  EXPECT_NEAR(skies[1].a, -1.05199, 1e-12);
  EXPECT_NEAR(skies[2].a, -0.9269, 1e-12);
  const auto dirs = HemisphereDirections(1500);
  for (double sun_zenith : {20.0, 50.0, 75.0}) {
    const Eigen::Vector3d sun = SunEnu(sun_zenith, 200.0);
    const std::vector<SkySample> samples = Sample(skies, sun, dirs);
    const PerezFitResult fit = FitPerezSky(samples, sun);
    for (int c = 0; c < 3; ++c) {
      const auto got = Params(fit.channels[c]), want = Params(skies[c]);
      for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(got[i], want[i], 1e-4 * std::abs(want[i])) << "sun " << sun_zenith << " channel " << c << " i " << i;
      }
      EXPECT_TRUE(fit.channels[c].parameters_at_bound.empty()) << fit.Report();
    }
    PerezFitOptions a_box;
    a_box.gradation_guard = PerezGradationGuard::kABox;
    const PerezFitResult boxed = FitPerezSky(samples, sun, a_box);
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(boxed.channels[c].k.a, -1.0, 1e-6) << "sun " << sun_zenith << " channel " << c;
      EXPECT_GT(boxed.channels[c].rms_relative, 100 * fit.channels[c].rms_relative + 1e-5);
    }
  }
}

TEST(PerezFit, AFittedSkyIsUsableOneWithANonFiniteOrNonPositiveParameterIsNot) {
  const Sky clear{1.0, -1.0, -0.32, 10.0, -3.0, 0.45};
  const Eigen::Vector3d sun = SunEnu(45.0, 135.0);
  const PerezFitResult fit = FitPerezSky(Sample({clear, clear, clear}, sun, HemisphereDirections(400)), sun);
  EXPECT_TRUE(fit.Usable());
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (int which = 0; which < 4; ++which) {
    PerezFitResult bad = fit;
    PerezChannelFit& g = bad.channels[1];
    if (which == 0) g.lz = 0.0;  // a sky of no light cannot be scaled
    if (which == 1) g.lz = inf;
    if (which == 2) g.k.a = nan;
    if (which == 3) g.k.e = -inf;
    EXPECT_FALSE(bad.Usable()) << which;
  }
}

TEST(PerezFit, SharedShapeRecoversOneShapeWithThreeScales) {
  const Sky g{1.0, -1.0, -0.32, 10.0, -3.0, 0.45};
  Sky r = g, b = g;
  r.lz = 0.4;
  b.lz = 2.2;
  const Eigen::Vector3d sun = SunEnu(35, 200);
  PerezFitOptions o;
  o.shared_shape = true;
  const PerezFitResult fit = FitPerezSky(Sample({r, g, b}, sun, HemisphereDirections(1000)), sun, o);
  const std::array<Sky, 3> skies{r, g, b};
  for (int c = 0; c < 3; ++c) {
    const auto got = Params(fit.channels[c]), want = Params(skies[c]);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(got[i], want[i], 1e-4 * std::abs(want[i]));
    EXPECT_TRUE(fit.channels[c].covariance_ok);
  }
}

// CIE S 011 indicatrix 1 + c (exp(d gamma) - exp(d pi/2)) + e cos^2 gamma is (1 - c exp(d pi/2))
// times a Perez indicatrix with c' = c / (1 - c exp(d pi/2)), e' = e / (1 - c exp(d pi/2)); the
// factor cancels in L / Lz. So the fit must find (a, b, c', d, e').
TEST(PerezFit, CieType12FormulaGivesItsClosedFormPerezEquivalent) {
  const double a = -1, b = -0.32, c = 10, d = -3, e = 0.45;
  const Eigen::Vector3d sun = SunEnu(40, 90);
  const auto cie12 = [&](const Eigen::Vector3d& dir) {
    const Eigen::Vector3d v = dir.normalized();
    const auto phi = [&](double cz) { return 1 + a * std::exp(b / std::max(cz, 0.01)); };
    const auto ind = [&](double g) {
      return 1 + c * (std::exp(d * g) - std::exp(d * kPi / 2)) + e * std::cos(g) * std::cos(g);
    };
    const double gamma = std::acos(std::clamp(v.dot(sun), -1.0, 1.0)), zs = std::acos(sun.z());
    return 2.5 * phi(v.z()) * ind(gamma) / (phi(1) * ind(zs));
  };
  std::vector<SkySample> samples;
  for (const auto& dir : HemisphereDirections(1500)) {
    SkySample s;
    s.dir_enu = dir;
    s.rgb.setConstant(static_cast<float>(cie12(dir)));
    samples.push_back(s);
  }
  const PerezFitResult fit = FitPerezSky(samples, sun);
  const double k = 1 - c * std::exp(d * kPi / 2);
  const std::array<double, 6> want{2.5, a, b, c / k, d, e / k};
  const auto got = Params(fit.channels[1]);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(got[i], want[i], 1e-4 * std::abs(want[i])) << i;
}

// Not a Perez sky: a Perez sky times (1 + 0.1 sin(azimuth)). With the L2 loss and the true Perez
// parameters among the starts, the fitted cost is at most the true parameters' cost, so the fit's
// residual RMS is at most the RMS of delta / (1 + delta), the true parameters' relative residual.
TEST(PerezFit, NonPerezSkyFitsWithinTheBoundOfTheTrueShape) {
  const Sky truth{1.0, -1.0, -0.32, 10.0, -3.0, 0.45};
  const Eigen::Vector3d sun = SunEnu(50, 0);
  std::vector<SkySample> samples;
  double bound = 0;
  const auto dirs = HemisphereDirections(1500);
  for (const auto& dir : dirs) {
    const double delta = 0.1 * dir.x() / std::max(std::hypot(dir.x(), dir.y()), 1e-12);
    SkySample s;
    s.dir_enu = dir;
    s.rgb.setConstant(static_cast<float>(PerezTyped(truth, dir, sun) * (1 + delta)));
    samples.push_back(s);
    bound += std::pow(delta / (1 + delta), 2);
  }
  bound = std::sqrt(bound / dirs.size());
  PerezFitOptions o;
  o.loss = PerezFitLoss::kL2;
  o.starts = DefaultPerezStarts();
  o.starts.push_back({"truth", {truth.a, truth.b, truth.c, truth.d, truth.e}});
  o.finalists = static_cast<int>(o.starts.size());  // every start, the truth's too, runs to the end
  const PerezFitResult fit = FitPerezSky(samples, sun, o);
  EXPECT_LE(fit.channels[0].rms_relative, bound * (1 + 1e-6));
  EXPECT_GT(fit.channels[0].rms_relative, 0.5 * bound);  // an odd-in-east term no Perez sky can mimic
  EXPECT_NEAR(bound, 0.1 / std::sqrt(2.0), 0.01);
}

TEST(PerezFit, CovarianceIsHonestUnderOnePercentNoise) {
  const Sky truth{1.0, -1.0, -0.32, 10.0, -3.0, 0.45};
  const Eigen::Vector3d sun = SunEnu(30, 180);
  const auto dirs = HemisphereDirections(400);
  int within2 = 0, within3 = 0, total = 0;
  for (int seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.01);
    std::vector<SkySample> samples = Sample({truth, truth, truth}, sun, dirs);
    for (auto& s : samples) {
      for (int c = 0; c < 3; ++c) s.rgb[c] *= static_cast<float>(1 + noise(rng));
    }
    PerezFitOptions o;
    o.starts = {{"cie-11", {-1.0, -0.55, 10.0, -3.0, 0.45}}};
    const PerezFitResult fit = FitPerezSky(samples, sun, o);
    for (int c = 0; c < 3; ++c) {
      ASSERT_TRUE(fit.channels[c].covariance_ok);
      const auto got = Params(fit.channels[c]), want = Params(truth);
      const auto sd = fit.channels[c].StandardDeviations();
      for (int i = 0; i < 6; ++i) {
        ASSERT_GT(sd[i], 0);
        const double z = std::abs(got[i] - want[i]) / sd[i];
        within2 += z < 2;
        within3 += z < 3;
        ++total;
      }
    }
  }
  const double f2 = double(within2) / total, f3 = double(within3) / total;
  std::printf("within 2 sigma: %.3f, within 3 sigma: %.3f\n", f2, f3);
  // 360 correlated draws: the 95 % and 99.7 % of a Gaussian, with room for the correlation.
  EXPECT_GT(f2, 0.85);
  EXPECT_LT(f2, 0.995);
  EXPECT_GT(f3, 0.96);
}

TEST(PerezFit, RobustLossIgnoresCloudsThatMoveAPlainFit) {
  const Sky truth{1.0, -1.0, -0.32, 10.0, -3.0, 0.45};
  const Eigen::Vector3d sun = SunEnu(40, 60);
  std::vector<SkySample> samples = Sample({truth, truth, truth}, sun, HemisphereDirections(1500));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (auto& s : samples) {
    if (u(rng) < 0.1) s.rgb *= 3.0f;  // a cloud pixel: 3x brighter
  }
  const auto truth_fn = [&](const Eigen::Vector3d& d) { return PerezTyped(truth, d, sun); };
  PerezFitOptions robust;
  robust.compute_covariance = false;
  PerezFitOptions plain = robust;
  plain.loss = PerezFitLoss::kL2;
  const double robust_error = RadianceRmsRelative(FitPerezSky(samples, sun, robust), 0, truth_fn);
  const double plain_error = RadianceRmsRelative(FitPerezSky(samples, sun, plain), 0, truth_fn);
  std::printf("radiance RMS: robust %.4f, plain %.4f\n", robust_error, plain_error);
  EXPECT_LT(robust_error, 0.01) << plain_error;
  EXPECT_GT(plain_error, 5 * robust_error) << robust_error;
  EXPECT_GT(plain_error, 0.01);
  PerezFitOptions huber = robust;
  huber.loss = PerezFitLoss::kHuber;
  EXPECT_LT(RadianceRmsRelative(FitPerezSky(samples, sun, huber), 0, truth_fn), 0.5 * plain_error);
}

// The solver's Jet at the horizon guard: finite, equal to the guard row's, and right against a
// central difference of the typed formula in the interior.
TEST(PerezFit, DerivativesAreFiniteAtTheHorizonGuard) {
  const Sky s{1.7, -1.0, -0.32, 10.0, -3.0, 0.45};
  Eigen::Matrix<double, 6, 1> p;
  p << s.lz, s.a, s.b, s.c, s.d, s.e;
  const Eigen::Matrix<double, 6, 1> x = PerezFittedFromParameters(p);
  const double sun_zenith = 0.6, gamma = 1.2;
  const PerezModelDerivative guard = PerezModelAutoDiff(x, 0.01, gamma, sun_zenith);
  for (double cz : {0.0, 1e-6}) {
    const PerezModelDerivative at = PerezModelAutoDiff(x, cz, gamma, sun_zenith);
    EXPECT_TRUE(std::isfinite(at.value));
    EXPECT_TRUE(at.gradient.allFinite());
    EXPECT_EQ(at.value, guard.value);
    EXPECT_EQ(at.gradient, guard.gradient);
  }
  // A strongly negative b at the guard: exp(b / 0.01) underflows to 0, still finite.
  Eigen::Matrix<double, 6, 1> steep = x;
  steep[2] = std::log(50.0);
  EXPECT_TRUE(PerezModelAutoDiff(steep, 0.0, gamma, sun_zenith).gradient.allFinite());
  // Interior: against a central difference of the typed formula in the fitted parametrisation.
  const double cz = 0.4, h = 1e-6;
  const auto model = [&](const Eigen::Matrix<double, 6, 1>& xx) {
    const auto q = PerezParametersFromFitted(xx);
    const Sky k{q[0], q[1], q[2], q[3], q[4], q[5]};
    const double sz = std::sqrt(1 - cz * cz);
    const Eigen::Vector3d sun(std::sin(sun_zenith), 0, std::cos(sun_zenith));
    // A view direction at zenith cos cz whose angle to the sun is gamma.
    const double cos_az = (std::cos(gamma) - cz * std::cos(sun_zenith)) / (sz * std::sin(sun_zenith));
    const Eigen::Vector3d dir(sz * cos_az, sz * std::sqrt(1 - cos_az * cos_az), cz);
    return PerezTyped(k, dir, sun);
  };
  const PerezModelDerivative ad = PerezModelAutoDiff(x, cz, gamma, sun_zenith);
  EXPECT_NEAR(ad.value, model(x), 1e-12);
  for (int i = 0; i < 6; ++i) {
    Eigen::Matrix<double, 6, 1> xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    EXPECT_NEAR(ad.gradient[i], (model(xp) - model(xm)) / (2 * h), 1e-6) << i;
  }
}

void ExpectPhysical(const PerezFitResult& fit) {
  for (int c = 0; c < 3; ++c) {
    const auto& f = fit.channels[c];
    EXPECT_LT(f.k.b, 0);
    EXPECT_LT(f.k.d, 0);
    EXPECT_GT(f.lz, 0);
    EXPECT_TRUE(std::isfinite(f.k.a + f.k.c + f.k.e));
  }
  for (const auto& d : HemisphereDirections(3000)) EXPECT_TRUE((fit.RadianceEnu(d).array() >= 0).all());
}

TEST(PerezFit, NeverLeavesThePhysicalDomain) {
  const Eigen::Vector3d sun = SunEnu(60, 10);
  // Skies no physical Perez sky is: brightening towards the horizon, darkest at the sun, random.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.2, 2.0);
  for (int kind = 0; kind < 3; ++kind) {
    std::vector<SkySample> samples;
    for (const auto& d : HemisphereDirections(300)) {
      SkySample s;
      s.dir_enu = d;
      const double gamma = std::acos(std::clamp(d.dot(sun), -1.0, 1.0));
      const double v = kind == 0 ? 1 + 3 * (1 - d.z()) : kind == 1 ? 0.2 + gamma : u(rng);
      s.rgb = Eigen::Vector3f(float(v), float(0.5 * v), float(2 * v));
      samples.push_back(s);
    }
    ExpectPhysical(FitPerezSky(samples, sun));
  }
}

TEST(PerezFit, OneSidedSkyStillConvergesToAPhysicalSky) {
  const Sky truth{1.0, -1.0, -0.32, 10.0, -3.0, 0.45};
  const Eigen::Vector3d sun = SunEnu(45, 90);  // east
  std::vector<Eigen::Vector3d> west;
  for (const auto& d : HemisphereDirections(2000)) {
    if (d.x() < 0) west.push_back(d);  // only the half facing away from the sun
  }
  const PerezFitResult fit = FitPerezSky(Sample({truth, truth, truth}, sun, west), sun);
  ExpectPhysical(fit);
  for (int c = 0; c < 3; ++c) EXPECT_LT(fit.channels[c].rms_relative, 1e-3);
}

TEST(PerezFit, ThreadCountDoesNotChangeTheResult) {
  const Sky truth{1.0, -0.9, -0.4, 6.0, -2.2, 0.3};
  const Eigen::Vector3d sun = SunEnu(25, 250);
  std::vector<SkySample> samples = Sample({truth, truth, truth}, sun, HemisphereDirections(500));
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (auto& s : samples) s.rgb *= static_cast<float>(1 + noise(rng));
  PerezFitOptions one, two;
  two.num_threads = 2;
  const PerezFitResult a = FitPerezSky(samples, sun, one), b = FitPerezSky(samples, sun, two);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(Params(a.channels[c]), Params(b.channels[c]));
    EXPECT_EQ(a.channels[c].covariance, b.channels[c].covariance);
    EXPECT_EQ(a.channels[c].start_name, b.channels[c].start_name);
  }
  EXPECT_EQ(a.Report(), b.Report());
}

TEST(PerezFit, UnreliableSamplesAreLeftOutByDefault) {
  const Sky truth{1.0, -1.0, -0.32, 10.0, -3.0, 0.45};
  const Eigen::Vector3d sun = SunEnu(30, 0);
  std::vector<SkySample> samples = Sample({truth, truth, truth}, sun, HemisphereDirections(800));
  for (std::size_t i = 0; i < samples.size(); i += 3) {
    samples[i].rgb *= 1.5f;  // veiled
    samples[i].reliable = false;
  }
  PerezFitOptions o;
  o.starts = {{"cie-12", {-1.0, -0.32, 10.0, -3.0, 0.45}}};
  const PerezFitResult fit = FitPerezSky(samples, sun, o);
  EXPECT_NEAR(fit.channels[0].lz, 1.0, 1e-4);
  EXPECT_EQ(fit.channels[0].sample_count, 800 - 267);
}

TEST(PerezFit, RankDeficientCovarianceIsReportedNotFatal) {
  // A uniform sky: a = c = e = 0 leaves b and d without any effect on the data.
  std::vector<SkySample> samples;
  for (const auto& d : HemisphereDirections(300)) {
    SkySample s;
    s.dir_enu = d;
    s.rgb.setConstant(1.0f);
    samples.push_back(s);
  }
  PerezFitOptions o;
  o.starts = {{"flat", {0.0, -1.0, 0.0, -1.0, 0.0}}};
  const PerezFitResult fit = FitPerezSky(samples, SunEnu(30, 0), o);
  EXPECT_NEAR(fit.channels[0].lz, 1.0, 1e-6);
  EXPECT_FALSE(fit.channels[0].covariance_ok);
  EXPECT_NE(fit.Report().find("covariance not available"), std::string::npos);
}

TEST(PerezFit, BadInputIsRejected) {
  const Eigen::Vector3d sun = SunEnu(30, 0);
  std::vector<SkySample> few(5);
  EXPECT_THROW(FitPerezSky(few, sun), InputError);
  std::vector<SkySample> samples(50);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i].dir_enu = HemisphereDirections(50)[i];
    samples[i].rgb.setConstant(1.0f);
  }
  EXPECT_THROW(FitPerezSky(samples, Eigen::Vector3d::Zero()), InputError);
  PerezFitOptions bad;
  bad.loss_scale = 0;
  EXPECT_THROW(FitPerezSky(samples, sun, bad), InputError);
  bad = {};
  bad.starts = {{"b positive", {0.0, 0.5, 0.0, -1.0, 0.0}}};
  EXPECT_THROW(FitPerezSky(samples, sun, bad), InputError);
  samples[7].rgb[1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(FitPerezSky(samples, sun), InputError);
  samples[7].rgb[1] = 1.0f;
  samples[8].weight = 0;
  EXPECT_THROW(FitPerezSky(samples, sun), InputError);
  EXPECT_THROW(PerezFittedFromParameters(Eigen::Matrix<double, 6, 1>(1, 0, 0.1, 0, -1, 0)), InputError);
}
}  // namespace
}  // namespace skydome

namespace skydome {
namespace {

// Issue 6: a guard that acts is counted and said, never silent.
TEST(PerezFitGuards, ACleanFitReportsNoGuardAndHorizonSamplesAreCounted) {
  const Eigen::Vector3d sun = SunEnu(40, 120);
  const Sky sky{1.0, -0.9, -0.32, 10.0, -3.0, 0.45};  // inside every box (a = -1 would sit on one)
  std::vector<Eigen::Vector3d> dirs = HemisphereDirections(400);
  dirs.push_back({1, 0, 0.001});  // 89.94 deg: inside the guard (cos < 0.01)
  dirs.push_back({0, 1, 0.005});
  dirs.push_back({0, -1, 0.02});  // 88.9 deg: outside it
  const PerezFitResult fit = FitPerezSky(Sample({sky, sky, sky}, sun, dirs), sun);
  // The spiral's lowest point is at z = 1/800: the guard holds it too.
  const int expected = 2 + static_cast<int>(std::count_if(dirs.begin(), dirs.end() - 3, [](const auto& d) {
                         return d.z() / d.norm() < 0.01;
                       }));
  EXPECT_EQ(fit.horizon_guard_samples, expected);
  for (const auto& ch : fit.channels) {
    EXPECT_TRUE(ch.parameters_at_bound.empty());
    EXPECT_EQ(ch.positivity_penalty_points, 0);
  }
  const auto warnings = fit.Warnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("horizon guard"), std::string::npos) << warnings[0];
}

// A Perez sky with a flat indicatrix whose horizon is 20.5 zeniths: a = -1.35, b = -0.35, the
// zenith's gradation 1 - 1.35 exp(-0.35) = 0.0487, positive but below the floor. The zenith floor
// holds it at 1 - exp(-0.15) = 0.139 (the horizon 7.18 zeniths) and says so; the old box holds a at
// -1 and says that.
std::vector<SkySample> HorizonTwentyZeniths() {
  const Sky steep{1.0, -1.35, -0.35, 0.0, -1.0, 0.0};
  const Eigen::Vector3d sun = SunEnu(30, 0);
  EXPECT_NEAR(PerezTyped(steep, {1, 0, 0}, sun) / PerezTyped(steep, {0, 0, 1}, sun), 20.5, 0.1);
  return Sample({steep, steep, steep}, sun, HemisphereDirections(300));
}

bool Says(const PerezFitResult& fit, const std::string& what) {
  for (const auto& w : fit.Warnings()) {
    if (w.find(what) != std::string::npos) return true;
  }
  return false;
}

TEST(PerezFitGuards, ASkyDarkerAtTheZenithThanAnyPerezSkyPutsTheZenithGradationAtItsFloor) {
  const Eigen::Vector3d sun = SunEnu(30, 0);
  const PerezFitResult fit = FitPerezSky(HorizonTwentyZeniths(), sun);
  const double floor = 1.0 - std::exp(-kPerezMinGradationSteepness);
  for (const auto& ch : fit.channels) {
    const auto& at = ch.parameters_at_bound;
    EXPECT_NE(std::find(at.begin(), at.end(), "1 + a exp(b)"), at.end()) << fit.Report();
    // The penalty is a slope of 1e3 against residuals of order 1: it yields a few thousandths.
    EXPECT_NEAR(1.0 + ch.k.a * std::exp(ch.k.b), floor, 5e-3) << fit.Report();
    EXPECT_LT(ch.k.a, -1.0) << "the floor, not the old box, holds it";
  }
  EXPECT_TRUE(Says(fit, "1 + a exp(b) at its bound"));
  for (const auto& d : HemisphereDirections(200)) EXPECT_GE(fit.RadianceEnu(d).minCoeff(), 0.0);
}

TEST(PerezFitGuards, ASkyDarkerAtTheZenithPutsAAtTheOldBox) {
  const Eigen::Vector3d sun = SunEnu(30, 0);
  PerezFitOptions a_box;
  a_box.gradation_guard = PerezGradationGuard::kABox;
  const PerezFitResult fit = FitPerezSky(HorizonTwentyZeniths(), sun, a_box);
  const auto& at = fit.channels[0].parameters_at_bound;
  EXPECT_NE(std::find(at.begin(), at.end(), "a"), at.end()) << fit.Report();
  EXPECT_TRUE(Says(fit, "a at its bound"));
  for (const auto& d : HemisphereDirections(200)) EXPECT_GE(fit.RadianceEnu(d).minCoeff(), 0.0);
}

TEST(PerezFitGuards, SkySeenOnlyNearTheZenithCannotPutTheHorizonBeyondTheSteepestCieGradation) {
  // A canyon's view: sky only within 30 deg of the zenith, of a sky whose gradation is the
  // a -> -1, b -> 0 limit of Perez's, 1 / cos theta (a flat indicatrix). Without the bound on b the
  // fit follows it to |b| = 1e-4, and its horizon is 1 / (1 - exp(-1e-4)) = 10^4 times its zenith.
  // The old box holds b at -0.15 (a at -1); the zenith floor holds 1 + a exp(b) at 0.139 (b near
  // -0.16, a just below -1). Either way the horizon is 7.18 zeniths.
  const Eigen::Vector3d sun = SunEnu(35, 200);
  std::vector<SkySample> samples;
  for (const auto& d : HemisphereDirections(4000)) {
    if (d.z() < std::cos(30 * kPi / 180)) continue;
    SkySample s;
    s.dir_enu = d;
    s.rgb = Eigen::Vector3f(1.0f, 1.2f, 1.6f) / static_cast<float>(d.z());
    samples.push_back(s);
  }
  ASSERT_GT(samples.size(), 400u);
  const double steepest = 1.0 / (1.0 - std::exp(-kPerezMinGradationSteepness));  // 7.18
  EXPECT_NEAR(steepest, 7.1792, 1e-4);
  for (const PerezGradationGuard guard : {PerezGradationGuard::kZenithFloor, PerezGradationGuard::kABox}) {
    PerezFitOptions options;
    options.gradation_guard = guard;
    const PerezFitResult fit = FitPerezSky(samples, sun, options);
    const bool box = guard == PerezGradationGuard::kABox;
    for (const auto& ch : fit.channels) {
      EXPECT_LE(ch.k.b, -kPerezMinGradationSteepness + 1e-9) << fit.Report();
      if (box) EXPECT_NEAR(ch.k.b, -kPerezMinGradationSteepness, 1e-6) << "the data pull b to its bound";
      const char* held = box ? "log(-b)" : "1 + a exp(b)";
      EXPECT_NE(std::find(ch.parameters_at_bound.begin(), ch.parameters_at_bound.end(), held),
                ch.parameters_at_bound.end()) << held << "\n" << fit.Report();
      EXPECT_LE(1.0 / (1.0 + ch.k.a * std::exp(ch.k.b)), steepest * (1 + 1e-3)) << fit.Report();
    }
    // Whatever the indicatrix, the horizon stays within the gradation's 7.18 times the zenith's
    // times what the indicatrix can add: the model 1 deg above the horizon is finite and bounded.
    const Eigen::Vector3d zenith = fit.RadianceEnu({0, 0, 1});
    for (double az = 0; az < 360; az += 15) {
      const double el = 1 * kPi / 180, a = az * kPi / 180;
      const Eigen::Vector3d v =
          fit.RadianceEnu({std::cos(el) * std::sin(a), std::cos(el) * std::cos(a), std::sin(el)});
      for (int c = 0; c < 3; ++c) EXPECT_LT(v[c] / zenith[c], 50.0) << "azimuth " << az << " channel " << c;
    }
  }
}

}  // namespace
}  // namespace skydome
