// The model choice: Perez on enough blue sky, the CIE overcast sky's scale otherwise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/fusion/reconstruction.hpp"
#include "skydome/fusion/sky_model_choice.hpp"
#include "skydome/sky/model_guards.hpp"
#include "skydome/sky/cie_standard_skies.hpp"
#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/sky_model.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;

// Samples of `radiance` on a spiral over the upper hemisphere (zenith 0..85 deg).
std::vector<SkySample> SpiralSamples(int n, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& radiance) {
  std::vector<SkySample> samples;
  for (int i = 0; i < n; ++i) {
    const double zenith = (85.0 * kPi / 180) * std::sqrt((i + 0.5) / n);
    const double azimuth = 2.39996323 * i;
    SkySample s;
    s.dir_enu = EnuFromZenithAzimuth(zenith, std::fmod(azimuth, 2 * kPi));
    s.rgb = radiance(s.dir_enu).cast<float>();
    s.weight = 1.0f;
    samples.push_back(s);
  }
  return samples;
}

// A clear segment: 600 samples of `radiance`, all blue sky, 90 % of the sky pixels blue.
ModelChoiceInputs ClearInputs(const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& radiance,
                              const Eigen::Vector3d& sun) {
  ModelChoiceInputs in;
  in.blue_fit_samples = SpiralSamples(600, radiance);
  in.sky_fit_samples = in.blue_fit_samples;
  in.sky_pixels = 1000;
  in.blue_sky_pixels = 900;
  in.sun_dir_enu = sun;
  return in;
}

ReconstructOptions FewStarts() {
  ReconstructOptions options;
  options.fit_all_starts = false;
  return options;
}

TEST(ChooseSkyModel, AnExactCieSkyGetsThatCieTypeNotPerez) {
  // Type 12 is also a Perez sky; both fit exactly, and the selection prefers the 3 parameters.
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(40 * kPi / 180, 120 * kPi / 180);
  const SkyModel truth = SkyModel::Cie(12, Eigen::Vector3d(0.3, 0.5, 0.9));
  const auto radiance = [&](const Eigen::Vector3d& d) -> Eigen::Vector3d { return truth.RadianceRgb(d, sun); };
  const ChosenSkyModel model = ChooseSkyModel(ClearInputs(radiance, sun), FewStarts());
  EXPECT_EQ(model.report.name, "cie:12") << model.report.reason;
  EXPECT_EQ(model.report.scored_on, "blue sky");
  EXPECT_EQ(model.report.candidates.size(), 17u);  // uniform, 15 CIE skies, Perez
  EXPECT_NEAR(model.report.channels[2].values[0], 0.9, 1e-5);
  const Eigen::Vector3d d(1, 0, 0.3);
  EXPECT_NEAR(model.radiance(d.normalized())[1], radiance(d.normalized())[1], 1e-5);
}

TEST(ChooseSkyModel, ClearSkyGivesPerezThatReproducesIt) {
  // A Perez sky between the CIE types (Perez 1993's formula typed here).
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(40 * kPi / 180, 120 * kPi / 180);
  const auto f = [](double cos_zenith, double gamma) {
    return (1 - 0.9 * std::exp(-0.25 / std::max(cos_zenith, 0.01))) *
           (1 + 6 * std::exp(-2 * gamma) + 0.2 * std::cos(gamma) * std::cos(gamma));
  };
  const auto radiance = [&](const Eigen::Vector3d& d) -> Eigen::Vector3d {
    const Eigen::Vector3d u = d.normalized();
    const double gamma = std::acos(std::clamp(u.dot(sun), -1.0, 1.0));
    return Eigen::Vector3d(0.3, 0.5, 0.9) * (f(u.z(), gamma) / f(1.0, std::acos(sun.z())));
  };
  const ChosenSkyModel model = ChooseSkyModel(ClearInputs(radiance, sun), FewStarts());
  EXPECT_EQ(model.report.name, "perez") << model.report.reason;
  EXPECT_EQ(model.report.channels[0].names.size(), 6u);
  EXPECT_EQ(model.report.channels[0].covariance.size(), 36u);
  for (const Eigen::Vector3d d : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0.3).normalized(),
                                  Eigen::Vector3d(-0.5, 0.5, 0.5).normalized()}) {
    const Eigen::Vector3d want = radiance(d), got = model.radiance(d);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 0.01 * want[c]);
  }
  EXPECT_EQ(model.radiance(Eigen::Vector3d(0, 1, -0.2)), Eigen::Vector3d::Zero());
}

// 48 reliable blue-sky samples over more than 12 cells: what fast's 4 samples per cell keep where
// balanced's 16 keep about 4 times as many. Perez is offered at 4 per cell (12 cells hold 48) and
// not with the fixed bar of 60; at 16 per cell the bar stays 60.
TEST(ChooseSkyModel, FastsFourSamplesPerCellOfferPerezWhereTwelveCellsAreCovered) {
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(40 * kPi / 180, 120 * kPi / 180);
  const auto radiance = [&](const Eigen::Vector3d& d) -> Eigen::Vector3d {
    const double cz = std::max(d.normalized().z(), 0.01), gamma = std::acos(std::clamp(d.normalized().dot(sun), -1.0, 1.0));
    return Eigen::Vector3d(0.3, 0.5, 0.9) * (1 - 0.9 * std::exp(-0.25 / cz)) * (1 + 6 * std::exp(-2 * gamma));
  };
  ModelChoiceInputs in = ClearInputs(radiance, sun);
  in.blue_fit_samples = SpiralSamples(48, radiance);
  in.sky_fit_samples = in.blue_fit_samples;
  ReconstructOptions fast = FewStarts();
  fast.fit_max_per_cell = 4;
  EXPECT_EQ(PerezMinFitSamples(fast), 48);
  const ChosenSkyModel offered = ChooseSkyModel(in, fast);
  EXPECT_EQ(offered.report.reason.find("Perez not offered"), std::string::npos) << offered.report.reason;
  fast.perez_samples_within_cells_cap = false;
  EXPECT_EQ(PerezMinFitSamples(fast), 60);
  const ChosenSkyModel fixed_bar = ChooseSkyModel(in, fast);
  EXPECT_NE(fixed_bar.report.reason.find("Perez not offered: 48 blue-sky fit samples (need 60)"), std::string::npos)
      << fixed_bar.report.reason;
  ReconstructOptions balanced = FewStarts();
  EXPECT_EQ(PerezMinFitSamples(balanced), 60);
  EXPECT_NE(ChooseSkyModel(in, balanced).report.reason.find("Perez not offered"), std::string::npos);
}

// fit_sparse_samples (session 20): the cap per cell rises to ceil(N / covered cells), between
// fit_max_per_cell and 16. Fast's 1024: a canyon's 55 cells get 16 (19 asked), 128 cells 8, 200
// cells 6, half the dome and more fast's own 4.
TEST(FitMaxPerCell, ASparseSkyRaisesFastsCapToWhatTheSamplesWant) {
  ReconstructOptions fast = ReconstructOptions::FromPreset(Preset::kFast);
  EXPECT_EQ(fast.fit_sparse_samples, 1024);
  EXPECT_EQ(FitMaxPerCell(fast, 55), 16);
  EXPECT_EQ(FitMaxPerCell(fast, 64), 16);
  EXPECT_EQ(FitMaxPerCell(fast, 100), 11);
  EXPECT_EQ(FitMaxPerCell(fast, 128), 8);
  EXPECT_EQ(FitMaxPerCell(fast, 200), 6);
  EXPECT_EQ(FitMaxPerCell(fast, 256), 4);
  EXPECT_EQ(FitMaxPerCell(fast, 400), 4);
  EXPECT_EQ(FitMaxPerCell(fast, 0), 4);  // no sky: the preset's own cap
  EXPECT_EQ(PerImageMaxPerCell(fast), 16);
  fast.fit_sparse_samples = 0;
  EXPECT_EQ(FitMaxPerCell(fast, 20), 4);
  EXPECT_EQ(PerImageMaxPerCell(fast), 4);
  const ReconstructOptions balanced = ReconstructOptions::FromPreset(Preset::kBalanced);
  EXPECT_EQ(balanced.fit_sparse_samples, 0);
  EXPECT_EQ(FitMaxPerCell(balanced, 20), 16);
  EXPECT_EQ(PerImageMaxPerCell(balanced), 16);
  ReconstructOptions dense = balanced;  // a cap above 16 is never lowered
  dense.fit_max_per_cell = 32;
  dense.fit_sparse_samples = 512;
  EXPECT_EQ(FitMaxPerCell(dense, 10), 32);
  EXPECT_EQ(PerImageMaxPerCell(dense), 32);
}

TEST(FitMaxPerCell, CoveredDomeCellsCountsTheCellsAboveTheHorizon) {
  std::vector<SkySample> samples(4);
  samples[0].dir_enu = Eigen::Vector3d(0, 0, 1);
  samples[1].dir_enu = Eigen::Vector3d(0, 0.001, 1);  // the zenith's cell again
  samples[2].dir_enu = Eigen::Vector3d(1, 0, 0.1);
  samples[3].dir_enu = Eigen::Vector3d(1, 0, -0.1);  // below the horizon: no cell
  EXPECT_EQ(CoveredDomeCells(samples), 2);
  EXPECT_EQ(CoveredDomeCells({}), 0);
}

TEST(ChooseSkyModel, LittleBlueSkyGivesTheScaledCieOvercastSky) {
  // Observed: 2, 3, 4 times ISO 15469's type 1 (gradation I: a = 4, b = -0.7), written here again.
  const auto radiance = [](const Eigen::Vector3d& d) -> Eigen::Vector3d {
    const double cz = std::max(d.normalized().z(), 1e-9);
    return Eigen::Vector3d(2, 3, 4) * ((1 + 4 * std::exp(-0.7 / cz)) / (1 + 4 * std::exp(-0.7)));
  };
  ModelChoiceInputs in;
  in.sky_fit_samples = SpiralSamples(300, radiance);
  in.blue_fit_samples = {in.sky_fit_samples.begin(), in.sky_fit_samples.begin() + 10};
  in.sky_pixels = 1000;
  in.blue_sky_pixels = 10;
  const ChosenSkyModel model = ChooseSkyModel(in, ReconstructOptions{});
  EXPECT_EQ(model.report.name, "cie:1") << model.report.reason;
  EXPECT_NE(model.report.reason.find("Perez not offered"), std::string::npos) << model.report.reason;
  EXPECT_EQ(model.report.scored_on, "all sky");
  EXPECT_EQ(model.report.candidates.size(), 16u);
  EXPECT_NEAR(model.report.channels[1].values[0], 3.0, 3e-5);  // float samples
  const Eigen::Vector3d horizon = model.radiance(Eigen::Vector3d(1, 0, 0));
  EXPECT_NEAR(horizon.z(), 4.0 / (1 + 4 * std::exp(-0.7)), 3e-5);
}

TEST(ChooseSkyModel, BlueShareBelowTheThresholdMeansNoPerez) {
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(40 * kPi / 180, 120 * kPi / 180);
  const SkyModel truth = SkyModel::Cie(12);
  ModelChoiceInputs in;
  in.blue_fit_samples = SpiralSamples(600, [&](const Eigen::Vector3d& d) { return truth.RadianceRgb(d, sun); });
  in.sky_fit_samples = in.blue_fit_samples;
  in.sky_pixels = 1000;
  in.blue_sky_pixels = 50;  // 5 % < 10 %
  in.sun_dir_enu = sun;
  const ChosenSkyModel model = ChooseSkyModel(in, ReconstructOptions{});
  EXPECT_NE(model.report.name, "perez");
  EXPECT_NE(model.report.reason.find("blue sky 5"), std::string::npos) << model.report.reason;
}

// A sky that goes negative near the sun (Perez with c = -2, d = -3: 1 - 2 exp(-3 gamma) < 0 for
// gamma < 13.2 deg) as the chosen model: refused, its negative values counted in the guards, and
// report.json's model.guards carries the counts.
TEST(ChooseSkyModel, AModelThatGoesNegativeOnTheDomeIsRefusedAndCounted) {
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(40 * kPi / 180, 0.3);
  const SkyModel negative = SkyModel::Perez({0.0, -1.0, -2.0, -3.0, 0.0});
  ChosenSkyModel chosen{[&](const Eigen::Vector3d& d) { return negative.RadianceRgb(d, sun); }, {}};
  chosen.report.name = "perez";
  const DomeGrid grid = DomeGrid::FromHeight(64);
  ModelGuardReport guards;
  EXPECT_FALSE(PassesDomeGridCheck(chosen, grid, guards));
  // The count of the directions within 13.2 deg of the sun (the closed form of
  // tests/skydome/test_model_guards.cpp), on the same grid.
  long long want = 0;
  for (int y = 0; y <= (grid.height_px - 1) / 2; ++y)
    for (int x = 0; x < grid.width_px; ++x)
      want += 1 - 2 * std::exp(-3 * AngleBetweenRad(grid.DirectionEnu(x, y), sun)) < 0;
  ASSERT_GT(want, 10);
  EXPECT_EQ(guards.negative_model_pixels, want);
  EXPECT_EQ(guards.negative_model_values, 3 * want);
  EXPECT_LT(guards.most_negative_model_value, -1.0);
  ASSERT_EQ(guards.refused.size(), 1u);
  EXPECT_NE(guards.refused[0].find("perez refused"), std::string::npos) << guards.refused[0];
  EXPECT_NE(guards.refused[0].find(std::to_string(3 * want) + " negative values"), std::string::npos) << guards.refused[0];

  // A physical sky passes and leaves the counts as they were.
  const SkyModel clear = SkyModel::Cie(12);
  ChosenSkyModel physical{[&](const Eigen::Vector3d& d) { return clear.RadianceRgb(d, sun); }, {}};
  physical.report.name = "cie:12";
  EXPECT_TRUE(PassesDomeGridCheck(physical, grid, guards));
  EXPECT_EQ(guards.negative_model_values, 3 * want);

  ReconstructionReport report;
  report.model.name = "cie:12";
  report.model.guards = guards;
  const nlohmann::json j = nlohmann::json::parse(ReportJson(report));
  const nlohmann::json& g = j["model"]["guards"];
  EXPECT_EQ(g["negative_model_values"], 3 * want);
  EXPECT_EQ(g["negative_model_pixels"], want);
  EXPECT_EQ(g["refused"].size(), 1u);
  EXPECT_EQ(g["parameters_at_bound"]["R"].size(), 0u);
}

// A clean clear sky: Perez or CIE chosen, nothing negative met, the Perez guards carried.
TEST(ChooseSkyModel, ACleanSkyMeetsNoNegativeValueAndCountsTheHorizonGuardPixels) {
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(40 * kPi / 180, 120 * kPi / 180);
  const SkyModel truth = SkyModel::Cie(12, Eigen::Vector3d(0.3, 0.5, 0.9));
  const auto radiance = [&](const Eigen::Vector3d& d) -> Eigen::Vector3d { return truth.RadianceRgb(d, sun); };
  ReconstructOptions options = FewStarts();
  options.dome_height_px = 256;  // its lowest sky row is 0.35 deg up, inside the guard
  const ChosenSkyModel model = ChooseSkyModel(ClearInputs(radiance, sun), options);
  EXPECT_EQ(model.report.name, "cie:12");
  EXPECT_EQ(model.report.guards.negative_model_values, 0);
  EXPECT_TRUE(model.report.guards.refused.empty());
  EXPECT_EQ(model.report.guards.horizon_guard_pixels, 512);
}

// Sky samples without light (black images the fused masks took as sky where the geometry sees
// open sky): no model, a ProcessingError that says so, rather than a uniform sky of zero.
TEST(ChooseSkyModel, SkySamplesWithoutLightAreAProcessingError) {
  ModelChoiceInputs in;
  in.sky_fit_samples = SpiralSamples(300, [](const Eigen::Vector3d&) { return Eigen::Vector3d::Zero(); });
  in.sky_pixels = 300;
  try {
    ChooseSkyModel(in, ReconstructOptions{});
    FAIL() << "no throw";
  } catch (const ProcessingError& e) {
    EXPECT_NE(std::string(e.what()).find("no usable sky model"), std::string::npos) << e.what();
  }
}

TEST(ChooseSkyModel, NoSampleIsAProcessingError) {
  EXPECT_THROW(ChooseSkyModel(ModelChoiceInputs{}, ReconstructOptions{}), ProcessingError);
}

}  // namespace
}  // namespace skydome

