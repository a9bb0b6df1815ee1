// The all-sky fit with few reliable samples (ReconstructOptions::stand_in_few_reliable,
// docs/geometry_masks.md "Walls under an overcast deck"): constructed samples of a known sky.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "skydome/fusion/reconstruct_options.hpp"
#include "skydome/fusion/sky_model_choice.hpp"
#include "skydome/sky/dome_grid.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;

// ISO 15469's type 1 (gradation I: a = 4, b = -0.7) times (2, 3, 4), written here again.
Eigen::Vector3d Overcast(const Eigen::Vector3d& d) {
  const double cz = std::max(d.normalized().z(), 1e-9);
  return Eigen::Vector3d(2, 3, 4) * ((1 + 4 * std::exp(-0.7 / cz)) / (1 + 4 * std::exp(-0.7)));
}

// `n` samples of the sky on a spiral over the upper hemisphere (zenith 0..85 deg), unreliable
// (the sun in front of their cameras), of radiance `gain` x the sky.
std::vector<SkySample> Spiral(int n, bool reliable, double gain = 1.0) {
  std::vector<SkySample> samples;
  for (int i = 0; i < n; ++i) {
    SkySample s;
    s.dir_enu = EnuFromZenithAzimuth((85.0 * kPi / 180) * std::sqrt((i + 0.5) / n), std::fmod(2.39996323 * i, 2 * kPi));
    s.rgb = (gain * Overcast(s.dir_enu)).cast<float>();
    s.weight = 1.0f;
    s.reliable = reliable;
    samples.push_back(s);
  }
  return samples;
}

// 300 unreliable samples of the sky and four reliable ones on a wall at 0.15 of the sky's
// radiance there (a wall under the deck, at most albedo / 2 of it), in one direction.
ModelChoiceInputs SkyAndFourWallPixels() {
  ModelChoiceInputs in;
  in.sky_fit_samples = Spiral(300, /*reliable=*/false);
  const Eigen::Vector3d wall_dir = EnuFromZenithAzimuth(70 * kPi / 180, 1.0);
  for (int k = 0; k < 4; ++k) {
    SkySample s;
    s.dir_enu = wall_dir;
    s.rgb = (0.15 * Overcast(wall_dir)).cast<float>();
    s.weight = 1.0f;
    s.reliable = true;
    in.sky_fit_samples.push_back(s);
  }
  in.sky_pixels = 1000;
  in.overcast_regime = true;
  return in;
}

double GreenScaleAtZenith(const ChosenSkyModel& m) { return m.radiance(Eigen::Vector3d::UnitZ())[1]; }

TEST(FewReliableSkySamples, FourWallPixelsDoNotSetTheScaleOfTheSky) {
  ReconstructOptions on;
  EXPECT_TRUE(on.stand_in_few_reliable);
  const ChosenSkyModel with_rule = ChooseSkyModel(SkyAndFourWallPixels(), on);
  // Fitted on all 304: the four walls pull the scale down by at most 4/304 x 0.85 (1.1 %).
  EXPECT_NEAR(GreenScaleAtZenith(with_rule), 3.0, 3.0 * 0.012) << with_rule.report.reason;
  EXPECT_NE(with_rule.report.reason.find("too few reliable sky samples"), std::string::npos);
  ReconstructOptions off;
  off.stand_in_few_reliable = false;
  const ChosenSkyModel without = ChooseSkyModel(SkyAndFourWallPixels(), off);
  EXPECT_LT(GreenScaleAtZenith(without), 0.5 * 3.0) << without.report.reason;  // the walls' scale
  // Under a clear sky the unreliable samples carry the sun's glare: kept apart, the rule on.
  ModelChoiceInputs clear = SkyAndFourWallPixels();
  clear.overcast_regime = false;
  const ChosenSkyModel clear_sky = ChooseSkyModel(clear, on);
  EXPECT_LT(GreenScaleAtZenith(clear_sky), 0.5 * 3.0) << clear_sky.report.reason;
  EXPECT_EQ(clear_sky.report.reason.find("too few reliable"), std::string::npos);
}

TEST(FewReliableSkySamples, EnoughReliableSamplesAreKeptApart) {
  // 100 reliable samples of the sky over the dome and 300 unreliable ones: no stand-in. Of the
  // same sky, the scale is the sky's; twice as bright (a veil), the same model with the rule on
  // or off (the reliable ones set the scale either way).
  const auto inputs = [](double unreliable_gain) {
    ModelChoiceInputs in;
    in.sky_fit_samples = Spiral(300, /*reliable=*/false, unreliable_gain);
    const std::vector<SkySample> reliable = Spiral(100, /*reliable=*/true);
    in.sky_fit_samples.insert(in.sky_fit_samples.end(), reliable.begin(), reliable.end());
    in.sky_pixels = 1000;
    in.overcast_regime = true;
    return in;
  };
  const ChosenSkyModel same = ChooseSkyModel(inputs(1.0), ReconstructOptions{});
  EXPECT_NEAR(GreenScaleAtZenith(same), 3.0, 3e-4) << same.report.reason;
  ReconstructOptions off;
  off.stand_in_few_reliable = false;
  const ChosenSkyModel on_veil = ChooseSkyModel(inputs(2.0), ReconstructOptions{});
  const ChosenSkyModel off_veil = ChooseSkyModel(inputs(2.0), off);
  EXPECT_EQ(on_veil.report.name, off_veil.report.name);
  EXPECT_EQ(GreenScaleAtZenith(on_veil), GreenScaleAtZenith(off_veil));
  EXPECT_EQ(on_veil.report.reason.find("too few reliable"), std::string::npos) << on_veil.report.reason;
}

}  // namespace
}  // namespace skydome
