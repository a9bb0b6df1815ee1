// The model selection scoring Perez as the dome will use it (ModelSelectionOptions::
// score_perez_bags): the mean of perez_bags fits dealt from the training share. Skies typed here
// (Perez 1993, ISO 15469 type 1), not taken from the code; the held-back residual's floor is the
// known noise and outlier share.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <tbb/task_arena.h>

#include "selection_test_scores.hpp"

#include "skydome/sky/model_selection.hpp"

namespace skydome {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Sky = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

Eigen::Vector3d SunAt(double zenith_deg, double azimuth_deg) {
  const double z = zenith_deg * kPi / 180, a = azimuth_deg * kPi / 180;
  return {std::sin(z) * std::sin(a), std::sin(z) * std::cos(a), std::cos(z)};
}

// Perez et al. (1993), relative to the zenith.
Sky PerezSky(const Eigen::Vector3d& sun) {
  const auto f = [](double cos_z, double gamma) {
    return (1 - 0.9 * std::exp(-0.25 / std::max(cos_z, 0.01))) *
           (1 + 6.0 * std::exp(-2.0 * gamma) + 0.2 * std::cos(gamma) * std::cos(gamma));
  };
  return [=](const Eigen::Vector3d& d) {
    const double gamma = std::acos(std::clamp(d.dot(sun), -1.0, 1.0));
    return Eigen::Vector3d(Eigen::Vector3d(0.5, 0.8, 1.4) * (f(d.z(), gamma) / f(1.0, std::acos(sun.z()))));
  };
}

// ISO 15469 type 1: gradation I (a = 4, b = -0.7), indicatrix 1 (no sun term).
Sky CieType1() {
  return [](const Eigen::Vector3d& d) {
    const double g = 1 + 4 * std::exp(-0.7 / std::max(d.z(), 1e-9));
    return Eigen::Vector3d(Eigen::Vector3d(1.0, 1.2, 1.5) * (g / (1 + 4 * std::exp(-0.7))));
  };
}

// Uniform over the upper hemisphere, unit weights; every `outlier_every`-th sample (0: none) is
// twice as bright as the sky (a cloud among the blue-sky samples).
std::vector<SkySample> Observe(const Sky& sky, int n, double noise, std::uint64_t seed, int outlier_every = 0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  std::vector<SkySample> out;
  for (int i = 0; i < n; ++i) {
    const double cz = u(rng), phi = 2 * kPi * u(rng), sz = std::sqrt(1 - cz * cz);
    SkySample s;
    s.dir_enu = {sz * std::sin(phi), sz * std::cos(phi), cz};
    s.source_id = static_cast<std::uint32_t>(i % 6);
    Eigen::Vector3d v = sky(s.dir_enu);
    if (outlier_every > 0 && i % outlier_every == 0) v *= 2;
    for (int c = 0; c < 3; ++c) v[c] *= 1 + noise * g(rng);
    s.rgb = v.cast<float>();
    s.weight = 1.0f;
    out.push_back(s);
  }
  return out;
}

using test::ScoreOf;

ModelSelectionOptions Bagged(bool score_bags, int bags = 4) {
  ModelSelectionOptions o;
  o.perez_bags = bags;
  o.score_perez_bags = score_bags;
  return o;
}

TEST(SelectionBags, APerezSkyWithCloudsAmongItsSamplesChoosesPerezScoredAtTheNoiseFloor) {
  const Eigen::Vector3d sun = SunAt(43, 116);
  constexpr double kNoise = 0.01;
  constexpr int kOutlierEvery = 50;  // 2 %: each costs the capped residual, (1 - 2) / 2 = -0.5
  const auto sky = Observe(PerezSky(sun), 1600, kNoise, 3, kOutlierEvery);
  const ModelSelectionResult single = SelectSkyModel(sky, sky, sun, Bagged(false));
  const ModelSelectionResult bagged = SelectSkyModel(sky, sky, sun, Bagged(true));
  ASSERT_EQ(bagged.chosen, "perez") << bagged.reason;
  EXPECT_EQ(bagged.perez_bags.size(), 4u) << bagged.reason;
  // No model beats the noise and the outliers: the floor is their mean square.
  const double f = 1.0 / kOutlierEvery;
  const double floor_rms = std::sqrt((1 - f) * kNoise * kNoise + f * 0.25);
  const double bag_rms = ScoreOf(bagged, "perez").heldout_rms_relative;
  EXPECT_GT(bag_rms, 0.9 * floor_rms);
  EXPECT_LT(bag_rms, 1.05 * floor_rms) << bagged.reason;
  // The bags' mean, each on a quarter of the training share, is about as good as the one fit on all
  // of it: both within the noise's share of the floor.
  const double single_rms = ScoreOf(single, "perez").heldout_rms_relative;
  EXPECT_NEAR(bag_rms, single_rms, 0.02 * floor_rms) << single.reason;
  // The switch touches the Perez candidates only.
  EXPECT_EQ(ScoreOf(bagged, "cie:12").bic, ScoreOf(single, "cie:12").bic);
  EXPECT_EQ(ScoreOf(bagged, "uniform").bic, ScoreOf(single, "uniform").bic);
}

// The bags' fits and the fit on all samples side by side (ModelSelectionOptions::parallel_fits)
// give the fits one after the other gives, to the bit, on 1 to 3 threads: a fit does not depend
// on what runs beside it.
TEST(SelectionBags, FitsSideBySideAreTheFitsOneAfterTheOther) {
  const Eigen::Vector3d sun = SunAt(43, 116);
  const auto sky = Observe(PerezSky(sun), 1600, 0.01, 3, 50);
  ModelSelectionOptions serial = Bagged(false);
  serial.parallel_fits = false;
  const ModelSelectionResult one = SelectSkyModel(sky, sky, sun, serial);
  ASSERT_EQ(one.chosen, "perez") << one.reason;
  ASSERT_EQ(one.perez_bags.size(), 4u) << one.reason;
  for (int threads : {1, 2, 3}) {
    ModelSelectionOptions side = Bagged(false);
    side.perez.num_threads = threads;
    ModelSelectionResult other;
    tbb::task_arena(threads).execute([&] { other = SelectSkyModel(sky, sky, sun, side); });
    EXPECT_EQ(other.reason, one.reason) << threads;
    ASSERT_EQ(other.perez_bags.size(), one.perez_bags.size());
    const auto same = [](const PerezFitResult& a, const PerezFitResult& b) {
      for (int c = 0; c < 3; ++c) {
        const PerezChannelFit &x = a.channels[c], &y = b.channels[c];
        if (x.lz != y.lz || x.k.a != y.k.a || x.k.b != y.k.b || x.k.c != y.k.c || x.k.d != y.k.d || x.k.e != y.k.e ||
            x.final_cost != y.final_cost || x.iterations != y.iterations || x.start_name != y.start_name ||
            x.covariance != y.covariance)
          return false;
      }
      return true;
    };
    EXPECT_TRUE(same(*other.perez, *one.perez)) << threads;
    for (std::size_t b = 0; b < one.perez_bags.size(); ++b) EXPECT_TRUE(same(other.perez_bags[b], one.perez_bags[b])) << b;
  }
}

TEST(SelectionBags, AnExactCieSkyStillChoosesCie) {
  const Eigen::Vector3d sun = SunAt(35, 200);
  for (double noise : {0.0, 0.03}) {
    const auto sky = Observe(CieType1(), 1200, noise, 2);
    const ModelSelectionResult r = SelectSkyModel(sky, sky, sun, Bagged(true));
    EXPECT_EQ(r.chosen, "cie:1") << noise << ": " << r.reason;
    EXPECT_LT(ScoreOf(r, "cie:1").bic, ScoreOf(r, "perez").bic) << noise;
    EXPECT_TRUE(r.perez_bags.empty());
  }
}

TEST(SelectionBags, TooSmallTrainingBagsAreScoredAsTheSingleFit) {
  // 240 samples: 180 in the training share, 45 a bag, under min_perez_samples (60).
  const Eigen::Vector3d sun = SunAt(43, 116);
  const auto sky = Observe(PerezSky(sun), 240, 0.01, 5);
  const ModelSelectionResult single = SelectSkyModel(sky, sky, sun, Bagged(false));
  const ModelSelectionResult bagged = SelectSkyModel(sky, sky, sun, Bagged(true));
  EXPECT_EQ(ScoreOf(bagged, "perez").bic, ScoreOf(single, "perez").bic);
  // One bag is the single fit.
  const ModelSelectionResult one = SelectSkyModel(sky, sky, sun, Bagged(true, 1));
  EXPECT_EQ(ScoreOf(one, "perez").bic, ScoreOf(single, "perez").bic);
}

TEST(SelectionBags, TheScoreDoesNotDependOnTheThreadCount) {
  const Eigen::Vector3d sun = SunAt(43, 116);
  const auto sky = Observe(PerezSky(sun), 1600, 0.01, 7, 40);
  ModelSelectionOptions one = Bagged(true), three = Bagged(true);
  one.perez.num_threads = 1;
  three.perez.num_threads = 3;
  const ModelSelectionResult a = SelectSkyModel(sky, sky, sun, one), b = SelectSkyModel(sky, sky, sun, three);
  ASSERT_EQ(a.scores.size(), b.scores.size());
  for (std::size_t i = 0; i < a.scores.size(); ++i) EXPECT_EQ(a.scores[i].bic, b.scores[i].bic) << a.scores[i].name;
  EXPECT_EQ(a.chosen, b.chosen);
}

}  // namespace
}  // namespace skydome
