// A clear sky seen in too few blue-sky samples for Perez: the scale models are scored on the blue
// sky, with the veil twins, not on all sky as under a deck. The sky is ISO 15469's type 12 typed
// here (a = -1, b = -0.32, c = 10, d = -3, e = 0.45); the bright clouds among the sky samples and
// the veil of the images with the sun in front are known, so is the zenith radiance the fit must give.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "skydome/core/error.hpp"
#include "skydome/sky/model_selection.hpp"

namespace skydome {
namespace {

constexpr double kPi = 3.14159265358979323846;

double Cie12(const Eigen::Vector3d& d, const Eigen::Vector3d& sun) {
  const auto f = [](double cos_z, double gamma) {
    return (1 - std::exp(-0.32 / std::max(cos_z, 0.01))) *
           (1 + 10 * std::exp(-3 * gamma) + 0.45 * std::cos(gamma) * std::cos(gamma));
  };
  const double gamma = std::acos(std::clamp(d.dot(sun), -1.0, 1.0));
  return f(d.z(), gamma) / f(1.0, std::acos(sun.z()));
}

const Eigen::Vector3d kLz{1.0, 1.4, 2.0};
const Eigen::Vector3d kVeil{0.4, 0.4, 0.4};

struct Sky {
  Eigen::Vector3d sun = Eigen::Vector3d(std::sin(0.7) * std::sin(2.0), std::sin(0.7) * std::cos(2.0), std::cos(0.7));
  std::vector<SkySample> blue, all;
  // `blue_n` blue samples over sources 0..5 (0..2 with the sun in front: reliable false, lifted
  // by kVeil), 1 % noise; all sky: the blue ones and `cloud_n` cloud samples at 3 x the clear sky.
  Sky(int blue_n, int cloud_n) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> g(0, 1);
    const auto sample = [&](int i, double factor) {
      const double cz = 0.15 + 0.85 * u(rng), phi = 2 * kPi * u(rng), sz = std::sqrt(1 - cz * cz);
      SkySample s;
      s.dir_enu = {sz * std::sin(phi), sz * std::cos(phi), cz};
      s.source_id = static_cast<std::uint32_t>(i % 6);
      s.reliable = s.source_id >= 3;
      Eigen::Vector3d v = factor * Cie12(s.dir_enu, sun) * kLz;
      if (!s.reliable) v += kVeil;
      for (int c = 0; c < 3; ++c) v[c] *= 1 + 0.01 * g(rng);
      s.rgb = v.cast<float>();
      s.weight = 1.0f;
      return s;
    };
    for (int i = 0; i < blue_n; ++i) blue.push_back(sample(i, 1.0));
    all = blue;
    for (int i = 0; i < cloud_n; ++i) all.push_back(sample(i, 3.0));
  }
};

double ZenithRatio(const ModelSelectionResult& r, const Eigen::Vector3d& sun, int c) {
  return r.model.RadianceRgb(Eigen::Vector3d::UnitZ(), sun)[c] / kLz[c];
}

// 120 blue samples: 60 reliable, 45 of them in the training share, under Perez's 60.
TEST(ClearWithoutPerez, TheScaleModelsAreScoredOnTheBlueSkyWithTheirVeilTwins) {
  const Sky sky(120, 600);
  const ModelSelectionResult r = SelectSkyModel(sky.all, sky.blue, sky.sun, {});
  EXPECT_FALSE(r.perez.has_value());
  EXPECT_EQ(r.scored_on, "blue sky") << r.reason;
  EXPECT_EQ(r.chosen, "cie:12+veil") << r.reason;
  EXPECT_NE(r.reason.find("the scale models on the blue sky"), std::string::npos) << r.reason;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(ZenithRatio(r, sky.sun, c), 1.0, 0.01) << c;
}

TEST(ClearWithoutPerez, OffItIsScoredOnAllSkyAndTheCloudsLiftTheScale) {
  const Sky sky(120, 600);
  ModelSelectionOptions o;
  o.min_clear_scale_samples = 0;
  const ModelSelectionResult r = SelectSkyModel(sky.all, sky.blue, sky.sun, o);
  EXPECT_EQ(r.scored_on, "all sky") << r.reason;
  // 600 reliable-or-not cloud samples at 3x beside 60 reliable blue ones: the scale is pulled up.
  EXPECT_GT(ZenithRatio(r, sky.sun, 0), 1.5) << r.reason;
}

TEST(ClearWithoutPerez, TooFewBlueSamplesStayOnAllSky) {
  const Sky sky(40, 600);  // 20 reliable, 15 in training: under the 30 the scale needs here
  const ModelSelectionResult r = SelectSkyModel(sky.all, sky.blue, sky.sun, {});
  EXPECT_EQ(r.scored_on, "all sky") << r.reason;
}

TEST(ClearWithoutPerez, ANegativeMinimumIsRefused) {
  ModelSelectionOptions o;
  o.min_clear_scale_samples = -1;
  const Sky sky(120, 0);
  EXPECT_THROW(SelectSkyModel(sky.all, sky.blue, sky.sun, o), InputError);
}

}  // namespace
}  // namespace skydome
