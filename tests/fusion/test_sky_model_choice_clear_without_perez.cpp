// ChooseSkyModel without Perez (too few blue-sky samples): the scale models are scored on the
// blue sky where it is at least half of the sky pixels (ReconstructOptions::
// clear_without_perez_min_blue_share), on all sky under broken cloud; docs/model_selection.md,
// "A clear sky too small for Perez". The sky is ISO 15469's type 12, typed here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/fusion/reconstruct_options.hpp"
#include "skydome/fusion/sky_model_choice.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
const Eigen::Vector3d kSun = EnuFromZenithAzimuth(40 * kPi / 180, 2.0);

Eigen::Vector3d Cie12(const Eigen::Vector3d& d) {
  const auto f = [](double cos_z, double gamma) {
    return (1 - std::exp(-0.32 / std::max(cos_z, 0.01))) *
           (1 + 10 * std::exp(-3 * gamma) + 0.45 * std::cos(gamma) * std::cos(gamma));
  };
  const double gamma = std::acos(std::clamp(d.normalized().dot(kSun), -1.0, 1.0));
  return Eigen::Vector3d(1.0, 1.4, 2.0) * (f(d.normalized().z(), gamma) / f(1.0, 40 * kPi / 180));
}

// `n` samples on a spiral over zenith 0..80 deg, `gain` x the sky.
std::vector<SkySample> Spiral(int n, bool reliable, double gain, std::uint32_t source) {
  std::vector<SkySample> out;
  for (int i = 0; i < n; ++i) {
    SkySample s;
    s.dir_enu = EnuFromZenithAzimuth((80.0 * kPi / 180) * std::sqrt((i + 0.5) / n), std::fmod(2.39996323 * i, 2 * kPi));
    s.rgb = (gain * Cie12(s.dir_enu)).cast<float>();
    s.weight = 1.0f;
    s.reliable = reliable;
    s.source_id = source;
    out.push_back(s);
  }
  return out;
}

// 50 reliable blue samples (under Perez's 60), all the sky: those and 400 cloud samples at 3 x
// the sky; `blue_share` of the sky pixels blue.
ModelChoiceInputs FewBlueSamples(double blue_share) {
  ModelChoiceInputs in;
  in.sun_dir_enu = kSun;
  in.blue_fit_samples = Spiral(50, true, 1.0, 1);
  in.sky_fit_samples = in.blue_fit_samples;
  for (const SkySample& s : Spiral(400, true, 3.0, 1)) in.sky_fit_samples.push_back(s);
  in.sky_pixels = 100000;
  in.blue_sky_pixels = static_cast<long long>(blue_share * in.sky_pixels);
  return in;
}

double GreenAtZenith(const ChosenSkyModel& m) { return m.radiance(Eigen::Vector3d::UnitZ())[1]; }

TEST(ClearWithoutPerez, MostlyBlueSkyIsFittedOnTheBlueSky) {
  const ChosenSkyModel m = ChooseSkyModel(FewBlueSamples(0.8), ReconstructOptions{});
  EXPECT_NE(m.report.reason.find("the scale models on the blue sky"), std::string::npos) << m.report.reason;
  EXPECT_EQ(m.report.name, "cie:12") << m.report.reason;
  EXPECT_NEAR(GreenAtZenith(m), 1.4, 1.4 * 0.01) << m.report.reason;
}

TEST(ClearWithoutPerez, BrokenCloudAndTheSwitchOffKeepAllSky) {
  const ChosenSkyModel cloud = ChooseSkyModel(FewBlueSamples(0.3), ReconstructOptions{});
  EXPECT_NE(cloud.report.reason.find("overcast or too little blue sky"), std::string::npos) << cloud.report.reason;
  EXPECT_GT(GreenAtZenith(cloud), 1.4 * 1.5) << cloud.report.reason;  // the clouds set the scale
  ReconstructOptions off;
  off.clear_without_perez = false;
  const ChosenSkyModel clear_off = ChooseSkyModel(FewBlueSamples(0.8), off);
  EXPECT_NE(clear_off.report.reason.find("overcast or too little blue sky"), std::string::npos);
}

TEST(ClearWithoutPerez, TheShareIsChecked) {
  ReconstructOptions o;
  o.clear_without_perez_min_blue_share = 1.5;
  EXPECT_THROW(o.Check(), InputError);
}

}  // namespace
}  // namespace skydome
