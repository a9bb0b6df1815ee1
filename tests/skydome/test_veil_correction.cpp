// Veil offsets added on purpose to some images come back within the standard error derived here
// (sigma / sqrt(n) for additive Gaussian noise sigma); the others are left untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "skydome/core/error.hpp"
#include "skydome/sky/veil_correction.hpp"

namespace skydome {
namespace {

Eigen::Vector3d Model(const Eigen::Vector3d& d) {
  const double z = d.normalized().z();
  return {0.2 + 0.3 * z, 0.3 + 0.3 * z, 0.6 + 0.2 * z};
}

std::vector<SkySample> Images(int sources, int per_source, double sigma, unsigned seed,
                              const std::vector<Eigen::Vector3d>& offsets) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, sigma);
  std::vector<SkySample> out;
  for (int id = 0; id < sources; ++id) {
    for (int i = 0; i < per_source; ++i) {
      const double z = u(rng), phi = 2 * std::numbers::pi * u(rng), r = std::sqrt(1 - z * z);
      SkySample s;
      s.dir_enu = {r * std::cos(phi), r * std::sin(phi), z};
      s.source_id = id;
      const Eigen::Vector3d v = Model(s.dir_enu) + offsets[id];
      for (int c = 0; c < 3; ++c) s.rgb[c] = float(v[c] + noise(rng));
      out.push_back(s);
    }
  }
  return out;
}

TEST(VeilCorrection, RecoversAddedOffsetsWithinTheirStandardError) {
  const std::vector<Eigen::Vector3d> offsets{
      {0, 0, 0}, {0.05, 0.02, 0.01}, {0, 0, 0}, {0.12, 0.06, -0.01}, {0, 0, 0}};
  const double sigma = 0.01;
  const int n = 500;
  const auto samples = Images(5, n, sigma, 1, offsets);
  const VeilCorrectionResult r = CorrectVeil(samples, Model, {3, 1});
  ASSERT_EQ(r.offsets.size(), 2u);
  EXPECT_EQ(r.offsets[0].source_id, 1u);
  EXPECT_EQ(r.offsets[1].source_id, 3u);
  const double se = sigma / std::sqrt(double(n));
  for (const VeilOffset& v : r.offsets) {
    EXPECT_EQ(v.sample_count, n);
    EXPECT_DOUBLE_EQ(v.effective_count, n);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(v.standard_error[c], se, 0.1 * se);
      EXPECT_NEAR(v.offset[c], offsets[v.source_id][c], 4 * se);
    }
  }
  ASSERT_EQ(r.corrected.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto id = samples[i].source_id;
    if (id == 1 || id == 3) {
      const Eigen::Vector3d residual = r.corrected[i].rgb.cast<double>() - Model(samples[i].dir_enu);
      EXPECT_LT(residual.cwiseAbs().maxCoeff(), 6 * sigma);
    } else {
      EXPECT_EQ(r.corrected[i].rgb, samples[i].rgb);  // untouched, bit for bit
    }
  }
  EXPECT_NE(r.Report().find("source 3"), std::string::npos);
}

TEST(VeilCorrection, AVeilOnlyAdds) {
  // An image 0.04 darker than the model in R and G and veiled by 0.03 in B: the mean offset is
  // (-0.04, -0.04, 0.03) within its standard error; as a veil only its B channel stands.
  const std::vector<Eigen::Vector3d> offsets{{-0.04, -0.04, 0.03}};
  const double sigma = 0.005;
  const VeilCorrectionResult r = CorrectVeil(Images(1, 400, sigma, 3, offsets), Model, {0});
  ASSERT_EQ(r.offsets.size(), 1u);
  const double se = sigma / std::sqrt(400.0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.offsets[0].offset[c], offsets[0][c], 4 * se);
  int negative = -1;
  const Eigen::Vector3d veil = PhysicalVeil(r.offsets[0].offset, &negative);
  EXPECT_EQ(negative, 2);
  EXPECT_EQ(veil[0], 0.0);
  EXPECT_EQ(veil[1], 0.0);
  EXPECT_EQ(veil[2], r.offsets[0].offset[2]);
  EXPECT_EQ(PhysicalVeil({0.0, 1e-9, 2.0}), Eigen::Vector3d(0.0, 1e-9, 2.0));
  EXPECT_EQ(PhysicalVeil({-0.0, -1e-300, -5.0}), Eigen::Vector3d::Zero());
}

TEST(VeilCorrection, WeightsGiveTheWeightedMeanAndEffectiveCount) {
  std::vector<SkySample> samples(4);
  const double d[4] = {0.1, 0.2, 0.3, 0.6};
  const float w[4] = {1, 1, 2, 4};
  for (int i = 0; i < 4; ++i) {
    samples[i].dir_enu = Eigen::Vector3d::UnitZ();
    samples[i].rgb = (Model(samples[i].dir_enu) + Eigen::Vector3d::Constant(d[i])).cast<float>();
    samples[i].weight = w[i];
    samples[i].source_id = 9;
  }
  const VeilCorrectionResult r = CorrectVeil(samples, Model, {9});
  ASSERT_EQ(r.offsets.size(), 1u);
  const double mean = (0.1 + 0.2 + 0.6 + 2.4) / 8;  // 0.4125
  const double n_eff = 64.0 / 22.0;
  double var = 0;
  for (int i = 0; i < 4; ++i) var += w[i] * (d[i] - mean) * (d[i] - mean);
  var = var / 8 * n_eff / (n_eff - 1);
  EXPECT_NEAR(r.offsets[0].offset[0], mean, 1e-6);
  EXPECT_NEAR(r.offsets[0].effective_count, n_eff, 1e-12);
  EXPECT_NEAR(r.offsets[0].standard_error[0], std::sqrt(var / n_eff), 1e-6);
}

TEST(VeilCorrection, WorksOnAPerezFitResult) {
  PerezFitResult model;
  model.sun_dir_enu = Eigen::Vector3d(0, 0.5, 0.8).normalized();
  for (int c = 0; c < 3; ++c) {
    model.channels[c].lz = 1.0 + c;
    model.channels[c].k = {-1.0, -0.32, 10.0, -3.0, 0.45};
  }
  std::vector<SkySample> samples(3);
  for (int i = 0; i < 3; ++i) {
    samples[i].dir_enu = Eigen::Vector3d(i, 1, 1);
    samples[i].rgb = (model.RadianceEnu(samples[i].dir_enu) + Eigen::Vector3d(0.1, 0.2, 0.3)).cast<float>();
  }
  const VeilCorrectionResult r = CorrectVeil(samples, model, {0});
  ASSERT_EQ(r.offsets.size(), 1u);
  EXPECT_TRUE(r.offsets[0].offset.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3), 1e-5));
}

TEST(VeilCorrection, NoAffectedSourceChangesNothingAndBadInputThrows) {
  const auto samples = Images(2, 20, 0.01, 2, {{0.1, 0, 0}, {0.1, 0, 0}});
  const VeilCorrectionResult r = CorrectVeil(samples, Model, {7});
  EXPECT_TRUE(r.offsets.empty());
  for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_EQ(r.corrected[i].rgb, samples[i].rgb);
  auto bad = samples;
  bad[0].rgb[0] = std::nanf("");
  EXPECT_THROW(CorrectVeil(bad, Model, {0}), InputError);
  EXPECT_THROW(CorrectVeil(samples, [](const Eigen::Vector3d&) { return Eigen::Vector3d::Constant(NAN); }, {0}),
               InputError);
}

}  // namespace
}  // namespace skydome
