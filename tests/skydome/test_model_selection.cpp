// Model selection against skies whose generating model the test knows: the formulas are typed
// here (Perez 1993, Moon & Spencer's overcast sky, ISO 15469's type 1), not taken from the code.
#include "skydome/sky/model_selection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "selection_test_scores.hpp"
#include "skydome/core/error.hpp"

namespace skydome {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct PerezTyped {
  double a, b, c, d, e;
  double F(double cos_z, double gamma) const {
    return (1 + a * std::exp(b / std::max(cos_z, 0.01))) *
           (1 + c * std::exp(d * gamma) + e * std::cos(gamma) * std::cos(gamma));
  }
};

using Sky = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

Sky PerezSky(const PerezTyped& k, const Eigen::Vector3d& lz, const Eigen::Vector3d& sun) {
  return [=](const Eigen::Vector3d& d) {
    const double gamma = std::acos(std::clamp(d.dot(sun), -1.0, 1.0));
    const double zs = std::acos(sun.z());
    return Eigen::Vector3d(lz * (k.F(d.z(), gamma) / k.F(1.0, zs)));
  };
}

// Moon and Spencer (1942): L / Lz = (1 + 2 cos theta) / 3.
Sky MoonSpencer(double lz) {
  return [=](const Eigen::Vector3d& d) { return Eigen::Vector3d::Constant(lz * (1 + 2 * d.z()) / 3); };
}

// ISO 15469 type 1: gradation I (a = 4, b = -0.7), indicatrix 1 (no sun term).
Sky CieType1(const Eigen::Vector3d& lz) {
  return [=](const Eigen::Vector3d& d) {
    const double g = 1 + 4 * std::exp(-0.7 / std::max(d.z(), 1e-9));
    return Eigen::Vector3d(lz * (g / (1 + 4 * std::exp(-0.7))));
  };
}

Eigen::Vector3d SunAt(double zenith_deg, double azimuth_deg) {
  const double z = zenith_deg * kPi / 180, a = azimuth_deg * kPi / 180;
  return {std::sin(z) * std::sin(a), std::sin(z) * std::cos(a), std::cos(z)};
}

// Uniform over the upper hemisphere, `sources` images, the first `unreliable` of them unreliable
// and offset by `veil` (added to their observations).
std::vector<SkySample> Observe(const Sky& sky, int n, double noise, std::uint64_t seed,
                               int sources = 6, int unreliable = 0,
                               const Eigen::Vector3d& veil = Eigen::Vector3d::Zero()) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  std::vector<SkySample> out;
  for (int i = 0; i < n; ++i) {
    const double cz = u(rng), phi = 2 * kPi * u(rng), sz = std::sqrt(1 - cz * cz);
    SkySample s;
    s.dir_enu = {sz * std::sin(phi), sz * std::cos(phi), cz};
    s.source_id = static_cast<std::uint32_t>(i % sources);
    s.reliable = static_cast<int>(s.source_id) >= unreliable;
    Eigen::Vector3d v = sky(s.dir_enu);
    if (!s.reliable) v += veil;
    for (int c = 0; c < 3; ++c) v[c] *= 1 + noise * g(rng);
    s.rgb = v.cast<float>();
    s.weight = static_cast<float>(0.5 + u(rng));
    out.push_back(s);
  }
  return out;
}

using test::ScoreOf;

TEST(ModelSelection, OvercastWithoutBlueSkyGetsAScaleModelAndSaysWhy) {
  const auto sky = Observe(CieType1({2.0, 2.0, 2.1}), 1500, 0.03, 1);
  const ModelSelectionResult r = SelectSkyModel(sky, {}, SunAt(40, 120));
  EXPECT_NE(r.model.kind, SkyModel::Kind::kPerez);
  EXPECT_FALSE(r.perez.has_value());
  EXPECT_NE(r.reason.find("no Perez fit"), std::string::npos) << r.reason;
  EXPECT_EQ(r.scored_on, "all sky");
  EXPECT_EQ(r.scores.size(), 16u);  // uniform and the 15 CIE skies
  EXPECT_EQ(r.chosen, "cie:1") << r.reason;
  // 3 % noise: the held-back RMS of the true model is the noise.
  EXPECT_NEAR(ScoreOf(r, "cie:1").heldout_rms_relative, 0.03, 0.005) << r.reason;
}

TEST(ModelSelection, MoonAndSpencersOvercastSkyGetsTheStandardOvercastType) {
  // Not a CIE type (it is 19 % brighter near the horizon than type 1), but type 1 is its heir.
  const auto sky = Observe(MoonSpencer(2.0), 1500, 0.03, 1);
  const ModelSelectionResult r = SelectSkyModel(sky, {}, SunAt(40, 120));
  EXPECT_EQ(r.chosen, "cie:1") << r.reason;
  EXPECT_LT(ScoreOf(r, "cie:1").bic, ScoreOf(r, "uniform").bic);
}

TEST(ModelSelection, ACieSkyWithNoiseIsNotChasedByPerez) {
  // Every sample offered as blue sky so that Perez is tried: it can represent type 1 exactly, but
  // its 15 extra parameters only fit noise, and the held-back BIC must see that.
  const Eigen::Vector3d sun = SunAt(35, 200);
  const auto sky = Observe(CieType1({1.0, 1.2, 1.5}), 1200, 0.03, 2);
  const ModelSelectionResult r = SelectSkyModel(sky, sky, sun);
  EXPECT_EQ(r.scored_on, "blue sky");
  ASSERT_EQ(r.chosen, "cie:1") << r.reason;
  EXPECT_LT(ScoreOf(r, "cie:1").bic, ScoreOf(r, "perez").bic);
  EXPECT_NEAR(r.model.zenith_radiance_rgb[2], 1.5, 1.5 * 0.01);
}

TEST(ModelSelection, AClearPerezSkyChoosesPerez) {
  const Eigen::Vector3d sun = SunAt(43, 116);
  const PerezTyped k{-0.9, -0.25, 6.0, -2.0, 0.2};  // between CIE types: no CIE sky fits it
  const Sky truth = PerezSky(k, {0.5, 0.8, 1.4}, sun);
  const auto sky = Observe(truth, 1200, 0.01, 3);
  const ModelSelectionResult r = SelectSkyModel(sky, sky, sun);
  ASSERT_EQ(r.chosen, "perez") << r.reason;
  ASSERT_TRUE(r.perez.has_value());
  EXPECT_LT(ScoreOf(r, "perez").heldout_rms_relative, 0.015);
  // The chosen model is the truth over the dome to about the noise.
  for (double zen : {0.0, 30.0, 60.0, 85.0}) {
    const Eigen::Vector3d d = SunAt(zen, 300);
    const Eigen::Vector3d m = r.model.RadianceRgb(d, sun), t = truth(d);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c] / t[c], 1.0, 0.02) << zen << " " << c;
  }
}

TEST(ModelSelection, VeiledImagesChoosePerezPlusVeilOnlyWhenTheVeilIsThere) {
  const Eigen::Vector3d sun = SunAt(50, 90);
  const Sky truth = PerezSky({-0.9, -0.25, 6.0, -2.0, 0.2}, {0.5, 0.8, 1.4}, sun);
  const auto veiled = Observe(truth, 1800, 0.01, 4, 6, 2, {0.15, 0.2, 0.3});
  const ModelSelectionResult with = SelectSkyModel(veiled, veiled, sun);
  EXPECT_EQ(with.chosen, "perez+veil") << with.reason;
  EXPECT_TRUE(with.veil_chosen);
  EXPECT_EQ(ScoreOf(with, "perez+veil").parameter_count, 18 + 3 * 2);
  const auto clean = Observe(truth, 1800, 0.01, 4, 6, 2);
  const ModelSelectionResult without = SelectSkyModel(clean, clean, sun);
  EXPECT_EQ(without.chosen, "perez") << without.reason;
  EXPECT_FALSE(without.veil_chosen);
}

TEST(ModelSelection, AVeiledCieSkyChoosesTheCieSkyPlusVeil) {
  // The veil stage corrects the affected images against whichever sky is chosen, so a CIE sky
  // gets its veil candidate too; without it, the veil alone would make Perez's extra freedom pay.
  const Eigen::Vector3d sun = SunAt(35, 200);
  const auto veiled = Observe(CieType1({1.0, 1.2, 1.5}), 1800, 0.02, 10, 6, 2, {0.15, 0.2, 0.3});
  const ModelSelectionResult r = SelectSkyModel(veiled, veiled, sun);
  ASSERT_EQ(r.chosen, "cie:1+veil") << r.reason;
  EXPECT_TRUE(r.veil_chosen);
  EXPECT_EQ(ScoreOf(r, "cie:1+veil").parameter_count, 3 + 3 * 2);
  EXPECT_LT(ScoreOf(r, "cie:1+veil").bic, ScoreOf(r, "perez+veil").bic);
  // Refitted on the reliable images only: the veil does not lift the scale.
  EXPECT_EQ(r.model.kind, SkyModel::Kind::kCie);
  EXPECT_NEAR(r.model.zenith_radiance_rgb[2], 1.5, 1.5 * 0.01);
}

// `per_cell` samples in each of `cells` dome cells (DomeSubsamplingOptions' grid: 16 bands equal
// in cos zenith, 32 sectors), spread inside the cell.
std::vector<SkySample> InCells(int cells, int per_cell) {
  std::vector<SkySample> out;
  for (int c = 0; c < cells; ++c) {
    const int band = 2 + c % 8, sector = 3 * c % 32;
    for (int i = 0; i < per_cell; ++i) {
      const double cz = 1 - (band + (i + 0.5) / per_cell) / 16, sz = std::sqrt(1 - cz * cz);
      const double phi = 2 * kPi * (sector + 0.5) / 32;
      SkySample s;
      s.dir_enu = {sz * std::sin(phi), sz * std::cos(phi), cz};
      s.source_id = static_cast<std::uint32_t>(i % 3);
      s.rgb = Eigen::Vector3f(1.0f, 1.0f, 1.0f) * static_cast<float>(1 + 0.01 * ((i * 7 + c) % 5));
      s.weight = 1;
      out.push_back(s);
    }
  }
  return out;
}

TEST(ModelSelection, HeldBackByDomeCellOrCrossValidatedWhenAsked) {
  constexpr int kCells = 24, kPerCell = 50;
  const auto sky = InCells(kCells, kPerCell);
  ModelSelectionOptions cells;
  cells.holdout_by_cell = true;
  const int held = SelectSkyModel(sky, {}, SunAt(40, 0), cells).scores.front().heldout_count;
  EXPECT_GT(held, 0);
  EXPECT_LT(held, kCells * kPerCell);
  EXPECT_EQ(held % kPerCell, 0) << held << " held back: a cell was split";
  const int scattered = SelectSkyModel(sky, {}, SunAt(40, 0)).scores.front().heldout_count;
  EXPECT_NE(scattered % kPerCell, 0) << scattered;
  // Cross-validated, every sample is held back once.
  ModelSelectionOptions folds = cells;
  folds.cross_validate = true;
  EXPECT_EQ(SelectSkyModel(sky, {}, SunAt(40, 0), folds).scores.front().heldout_count, kCells * kPerCell);
  // One cell only: holding it back would leave nothing to fit, so single samples are held back.
  const auto one = InCells(1, kPerCell);
  const int fallback = SelectSkyModel(one, {}, SunAt(40, 0), cells).scores.front().heldout_count;
  EXPECT_GT(fallback, 0);
  EXPECT_LT(fallback, kPerCell);
}

TEST(ModelSelection, ExactUniformDataChoosesUniformOverItsTwinCieType5) {
  // CIE type 5 is the uniform sky: equal residuals, the simpler candidate (tried first) wins.
  const auto sky = Observe([](const Eigen::Vector3d&) { return Eigen::Vector3d(3, 2, 1); }, 800, 0, 5);
  const ModelSelectionResult r = SelectSkyModel(sky, {}, SunAt(30, 0));
  EXPECT_EQ(r.chosen, "uniform");
  EXPECT_NEAR(r.model.zenith_radiance_rgb[0], 3.0, 1e-6);
  EXPECT_NEAR(ScoreOf(r, "cie:5").heldout_rms_relative, 0.0, 1e-6);
}

TEST(ModelSelection, TheInputOrderDoesNotMatter) {
  const Eigen::Vector3d sun = SunAt(43, 116);
  auto sky = Observe(PerezSky({-0.9, -0.25, 6.0, -2.0, 0.2}, {0.5, 0.8, 1.4}, sun), 1000, 0.02, 6);
  const ModelSelectionResult a = SelectSkyModel(sky, sky, sun);
  std::reverse(sky.begin(), sky.end());
  const ModelSelectionResult b = SelectSkyModel(sky, sky, sun);
  ASSERT_EQ(a.scores.size(), b.scores.size());
  EXPECT_EQ(a.chosen, b.chosen);
  for (std::size_t i = 0; i < a.scores.size(); ++i) {
    EXPECT_EQ(a.scores[i].heldout_count, b.scores[i].heldout_count);
    EXPECT_NEAR(a.scores[i].bic, b.scores[i].bic, 1e-6 * std::abs(a.scores[i].bic) + 1e-6);
  }
}

TEST(ModelSelection, StaysFiniteWithTheSunAtTheZenithTheHorizonAndInTwilight) {
  for (double sun_zenith : {0.0, 89.9, 94.0}) {
    const Eigen::Vector3d sun = SunAt(sun_zenith, 250);
    const auto sky = Observe(MoonSpencer(1.0), 800, 0.02, 7);
    const ModelSelectionResult r = SelectSkyModel(sky, sun_zenith < 90 ? sky : std::vector<SkySample>{}, sun);
    for (const CandidateScore& s : r.scores) EXPECT_TRUE(std::isfinite(s.bic)) << s.name << " " << sun_zenith;
    for (double zen : {0.0, 45.0, 89.0, 90.0}) {
      const Eigen::Vector3d v = r.model.RadianceRgb(SunAt(zen, 10), sun);
      EXPECT_TRUE(v.allFinite());
      EXPECT_GE(v.minCoeff(), 0.0) << r.chosen << " sun " << sun_zenith << " dir " << zen;
    }
  }
}

TEST(ModelSelection, BadInputIsRefusedWithAMessage) {
  auto sky = Observe(MoonSpencer(1.0), 100, 0.0, 8);
  ModelSelectionOptions o;
  o.holdout_every = 1;
  EXPECT_THROW(SelectSkyModel(sky, {}, SunAt(30, 0), o), InputError);
  sky[3].rgb[1] = std::nanf("");
  try {
    SelectSkyModel(sky, {}, SunAt(30, 0));
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SelectSkyModel({}, {}, SunAt(30, 0)), InputError);
  auto unreliable = Observe(MoonSpencer(1.0), 100, 0.0, 9, 6, 6);
  EXPECT_THROW(SelectSkyModel(unreliable, {}, SunAt(30, 0)), InputError);
}

}  // namespace
}  // namespace skydome

namespace skydome {
namespace {

// A split that would hold back fewer than min_split_heldout reliable samples is replaced by the
// folds: every sample is then held back once. A large set keeps its one split.
TEST(ModelSelection, FewHeldBackSamplesTakeTheFolds) {
  ModelSelectionOptions guarded;
  guarded.min_split_heldout = 50;
  const auto few = InCells(4, 30);  // 120 samples: one split holds back about 30
  EXPECT_LT(SelectSkyModel(few, {}, SunAt(40, 0)).scores.front().heldout_count, 120);
  const ModelSelectionResult folded = SelectSkyModel(few, {}, SunAt(40, 0), guarded);
  EXPECT_EQ(folded.scores.front().heldout_count, 120);
  EXPECT_NE(folded.reason.find("4 folds"), std::string::npos) << folded.reason;
  const auto many = InCells(24, 50);  // 1,200 samples: about 300 held back
  EXPECT_EQ(SelectSkyModel(many, {}, SunAt(40, 0), guarded).scores.front().heldout_count,
            SelectSkyModel(many, {}, SunAt(40, 0)).scores.front().heldout_count);
  guarded.min_split_heldout = -1;
  EXPECT_THROW(guarded.Check(), InputError);
}

// The clipped deck's failure in miniature: 28 samples of a CIE type 1 overcast sky with 10 %
// noise. Count how often each scoring finds the truth over 60 draws.
TEST(ModelSelection, FoldsFindAnOvercastSkyFromFewSamplesMoreOften) {
  ModelSelectionOptions guarded;
  guarded.min_split_heldout = 50;
  int split_right = 0, folds_right = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const auto sky = Observe(CieType1({2.0, 2.0, 2.1}), 28, 0.10, seed);
    split_right += SelectSkyModel(sky, {}, SunAt(35, 120)).chosen == "cie:1";
    folds_right += SelectSkyModel(sky, {}, SunAt(35, 120), guarded).chosen == "cie:1";
  }
  std::cout << "cie:1 found: one split " << split_right << " of 60, 4 folds " << folds_right << " of 60\n";
  EXPECT_GT(folds_right, split_right);
}

}  // namespace
}  // namespace skydome
