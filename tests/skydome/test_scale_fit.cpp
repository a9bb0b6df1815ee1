// The scale-only fallback against the closed form of weighted least squares computed here, the
// uniform sky's weighted mean, and the CIE overcast formula typed again.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "skydome/core/error.hpp"
#include "skydome/sky/scale_fit.hpp"

namespace skydome {
namespace {

std::vector<SkySample> RandomSamples(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1), value(0.5, 1.5), weight(0.2, 3.0);
  std::vector<SkySample> out;
  for (int i = 0; i < n; ++i) {
    const double z = u(rng), phi = 2 * std::numbers::pi * u(rng), r = std::sqrt(1 - z * z);
    SkySample s;
    s.dir_enu = {r * std::cos(phi), r * std::sin(phi), z};
    s.rgb = Eigen::Vector3f(float(value(rng)), float(value(rng)), float(value(rng)));
    s.weight = float(weight(rng));
    out.push_back(s);
  }
  return out;
}

TEST(ScaleFit, UniformScaleIsTheWeightedMean) {
  const auto samples = RandomSamples(500, 1);
  Eigen::Vector3d wy = Eigen::Vector3d::Zero();
  double w = 0;
  for (const auto& s : samples) {
    wy += s.weight * s.rgb.cast<double>();
    w += s.weight;
  }
  const ScaleFitResult r = FitUniformSkyScale(samples);
  EXPECT_TRUE(r.scale.isApprox(wy / w, 1e-12));
  EXPECT_EQ(r.sample_count, 500);
}

TEST(ScaleFit, CieOvercastMatchesTheClosedForm) {
  const auto samples = RandomSamples(400, 2);
  Eigen::Vector3d wmy = Eigen::Vector3d::Zero(), wrr = Eigen::Vector3d::Zero();
  double wmm = 0, w = 0;
  for (const auto& s : samples) {
    const double m = (1 + 2 * s.dir_enu.normalized().z()) / 3;  // Moon and Spencer
    wmy += s.weight * m * s.rgb.cast<double>();
    wmm += s.weight * m * m;
    w += s.weight;
  }
  const Eigen::Vector3d scale = wmy / wmm;
  for (const auto& s : samples) {
    const double m = (1 + 2 * s.dir_enu.normalized().z()) / 3;
    wrr += s.weight * (scale * m - s.rgb.cast<double>()).cwiseAbs2();
  }
  const ScaleFitResult r = FitCieOvercastSkyScale(samples);
  EXPECT_TRUE(r.scale.isApprox(scale, 1e-12));
  // Weights normalised to mean 1: sigma^2 = sum w' r^2 / (n - 1), se^2 = sigma^2 / sum w' m^2.
  const double n = 400, norm = n / w;
  const Eigen::Vector3d se = (wrr * norm / (n - 1) / (wmm * norm)).cwiseSqrt();
  EXPECT_TRUE(r.standard_error.isApprox(se, 1e-9));
  EXPECT_DOUBLE_EQ(CieOvercastRelative(Eigen::Vector3d::UnitZ()), 1.0);
  EXPECT_DOUBLE_EQ(CieOvercastRelative(Eigen::Vector3d(1, 0, 0)), 1.0 / 3.0);
}

TEST(ScaleFit, ExactOvercastSkyIsRecoveredAndItsErrorIsHonest) {
  auto samples = RandomSamples(2000, 3);
  const Eigen::Vector3d lz(0.8, 1.0, 1.3);
  for (auto& s : samples) {
    s.weight = 1;
    s.rgb = (lz * CieOvercastRelative(s.dir_enu)).cast<float>();
  }
  EXPECT_TRUE(FitCieOvercastSkyScale(samples).scale.isApprox(lz, 1e-6));
  // Additive noise sigma: se = sigma / sqrt(sum m^2).
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0, 0.02);
  double mm = 0;
  for (auto& s : samples) {
    for (int c = 0; c < 3; ++c) s.rgb[c] += float(noise(rng));
    mm += std::pow(CieOvercastRelative(s.dir_enu), 2);
  }
  const ScaleFitResult r = FitCieOvercastSkyScale(samples);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(r.standard_error[c], 0.02 / std::sqrt(mm), 0.1 * 0.02 / std::sqrt(mm));
    EXPECT_NEAR(r.scale[c], lz[c], 4 * r.standard_error[c]);
  }
}

TEST(ScaleFit, LeavesOutUnreliableAndBelowHorizonSamples) {
  auto samples = RandomSamples(100, 5);
  for (auto& s : samples) s.rgb.setConstant(2.0f);
  samples[0].reliable = false;
  samples[0].rgb.setConstant(100.0f);
  samples[1].dir_enu.z() = -0.5;
  samples[1].rgb.setConstant(100.0f);
  const ScaleFitResult r = FitUniformSkyScale(samples);
  EXPECT_EQ(r.sample_count, 98);
  EXPECT_TRUE(r.scale.isApprox(Eigen::Vector3d::Constant(2.0), 1e-12));
  ScaleFitOptions all;
  all.reliable_only = false;
  EXPECT_EQ(FitUniformSkyScale(samples, all).sample_count, 99);
}

TEST(ScaleFit, BadInputIsRejected) {
  EXPECT_THROW(FitUniformSkyScale({}), InputError);
  auto samples = RandomSamples(10, 6);
  samples[3].weight = -1;
  EXPECT_THROW(FitUniformSkyScale(samples), InputError);
  samples[3].weight = 1;
  samples[4].dir_enu.setZero();
  EXPECT_THROW(FitUniformSkyScale(samples), InputError);
  samples[4].dir_enu = Eigen::Vector3d::UnitZ();
  EXPECT_THROW(FitSkyScale(samples, [](const Eigen::Vector3d&) { return 0.0; }), InputError);
  EXPECT_THROW(FitSkyScale(samples, [](const Eigen::Vector3d&) { return std::nan(""); }), InputError);
}

}  // namespace
}  // namespace skydome
