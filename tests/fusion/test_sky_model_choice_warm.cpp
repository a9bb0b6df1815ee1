// The chosen Perez sky refitted from its own parameters (RefitPerezWarm), on closed forms: the
// Perez family is closed under scaling, so samples of a Perez sky times s (a veil offset taken off
// that leaves the sky's shape, the round's typical move) must give the same shape with Lz times
// s, from the one warm start, bags included; and a second Perez sky of another shape must be
// reached from the first's parameters. Extremes: no Perez sky, bags too small, no samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "skydome/fusion/sky_model_choice.hpp"
#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/sky_model.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
using Radiance = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

// Perez 1993's formula, typed here: (1 + a e^(b / cos z)) (1 + c e^(d gamma) + e cos^2 gamma),
// relative to the zenith, times `zenith_rgb`.
Radiance PerezSky(double a, double b, double c, double d, double e, const Eigen::Vector3d& zenith_rgb,
                  const Eigen::Vector3d& sun) {
  return [=](const Eigen::Vector3d& dir) -> Eigen::Vector3d {
    const auto f = [&](double cos_zenith, double gamma) {
      return (1 + a * std::exp(b / std::max(cos_zenith, 0.01))) *
             (1 + c * std::exp(d * gamma) + e * std::cos(gamma) * std::cos(gamma));
    };
    const Eigen::Vector3d u = dir.normalized();
    const double gamma = std::acos(std::clamp(u.dot(sun), -1.0, 1.0));
    return zenith_rgb * (f(u.z(), gamma) / f(1.0, std::acos(sun.z())));
  };
}

// `n` directions on a spiral over the upper hemisphere (zenith 0..85 deg), each seen by 4
// images (so that every dome cell deals a sample to each of 4 bags), none reliable (the veil
// rounds run only then), all blue sky.
ModelChoiceInputs Inputs(int n, const Radiance& radiance, const Eigen::Vector3d& sun) {
  ModelChoiceInputs in;
  for (int i = 0; i < n; ++i) {
    SkySample s;
    const double zenith = (85.0 * kPi / 180) * std::sqrt((i + 0.5) / n);
    s.dir_enu = EnuFromZenithAzimuth(zenith, std::fmod(2.39996323 * i, 2 * kPi));
    s.rgb = radiance(s.dir_enu).cast<float>();
    s.weight = 1.0f;
    s.reliable = false;
    for (std::uint32_t image = 0; image < 4; ++image) {
      s.source_id = image;
      in.blue_fit_samples.push_back(s);
    }
  }
  in.sky_fit_samples = in.blue_fit_samples;
  in.sky_pixels = 1000;
  in.blue_sky_pixels = 900;
  in.sun_dir_enu = sun;
  return in;
}

ReconstructOptions Bagged() {
  ReconstructOptions o;
  o.fit_all_starts = false;
  o.fit_bags = 4;
  return o;
}

const Eigen::Vector3d kSun = EnuFromZenithAzimuth(40 * kPi / 180, 120 * kPi / 180);
const Eigen::Vector3d kZenith(0.3, 0.5, 0.9);
const std::vector<Eigen::Vector3d> kDirs = {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0.3).normalized(),
                                            Eigen::Vector3d(-0.5, 0.5, 0.5).normalized(), kSun};

void ExpectReproduces(const ChosenSkyModel& model, const Radiance& truth, double tolerance) {
  for (const Eigen::Vector3d& d : kDirs) {
    const Eigen::Vector3d want = truth(d), got = model.radiance(d);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], tolerance * want[c]) << "channel " << c;
  }
}

TEST(RefitPerezWarm, ScaledSamplesGiveTheSameShapeAndLzTimesTheScale) {
  const Radiance sky = PerezSky(-0.9, -0.25, 6, -2, 0.2, kZenith, kSun);
  const ChosenSkyModel first = ChooseSkyModel(Inputs(400, sky, kSun), Bagged());
  ASSERT_EQ(first.report.name, "perez") << first.report.reason;
  ASSERT_EQ(first.perez_fits.size(), 5u) << first.report.reason;  // the fit on all, then 4 bags
  for (double s : {0.5, 0.97, 1.3}) {
    const Radiance scaled = [&](const Eigen::Vector3d& d) -> Eigen::Vector3d { return s * sky(d); };
    const std::optional<ChosenSkyModel> warm = RefitPerezWarm(first, Inputs(400, scaled, kSun), Bagged());
    ASSERT_TRUE(warm) << "scale " << s;
    EXPECT_EQ(warm->report.name, "perez");
    EXPECT_EQ(warm->report.fit_bags, 4);
    EXPECT_EQ(warm->perez_fits.size(), 5u);
    EXPECT_EQ(warm->report.candidates.size(), first.report.candidates.size());  // the choice kept
    EXPECT_EQ(warm->report.reason, first.report.reason);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(warm->report.channels[c].start_name, "warm");
      EXPECT_NEAR(warm->report.channels[c].values[0], s * first.report.channels[c].values[0],
                  2e-3 * s * first.report.channels[c].values[0]);
      for (int k = 1; k < 6; ++k)  // the shape a..e unchanged
        EXPECT_NEAR(warm->report.channels[c].values[k], first.report.channels[c].values[k], 2e-3);
    }
    ExpectReproduces(*warm, scaled, 0.01);
  }
}

TEST(RefitPerezWarm, AnotherShapeIsReachedFromThePreviousParameters) {
  const Radiance before = PerezSky(-0.9, -0.25, 6, -2, 0.2, kZenith, kSun);
  const Radiance after = PerezSky(-1.0, -0.35, 9, -2.6, 0.35, 1.1 * kZenith, kSun);
  const ChosenSkyModel first = ChooseSkyModel(Inputs(400, before, kSun), Bagged());
  ASSERT_EQ(first.report.name, "perez") << first.report.reason;
  const std::optional<ChosenSkyModel> warm = RefitPerezWarm(first, Inputs(400, after, kSun), Bagged());
  ASSERT_TRUE(warm);
  ExpectReproduces(*warm, after, 0.01);
}

TEST(RefitPerezWarm, NoPerezSkyTooSmallBagsOrNoSamplesGiveNothing) {
  const Radiance sky = PerezSky(-0.9, -0.25, 6, -2, 0.2, kZenith, kSun);
  const ChosenSkyModel first = ChooseSkyModel(Inputs(400, sky, kSun), Bagged());
  ASSERT_EQ(first.report.name, "perez");
  // A CIE sky chosen: nothing to warm-start, the caller takes the full choice.
  const SkyModel cie = SkyModel::Cie(12, kZenith);
  const ChosenSkyModel scale = ChooseSkyModel(
      Inputs(400, [&](const Eigen::Vector3d& d) { return cie.RadianceRgb(d, kSun); }, kSun), Bagged());
  ASSERT_EQ(scale.report.name, "cie:12") << scale.report.reason;
  EXPECT_FALSE(RefitPerezWarm(scale, Inputs(400, sky, kSun), Bagged()));
  // 50 directions seen 4 times in 4 bags: 50 a bag, under the selection's 60.
  EXPECT_FALSE(RefitPerezWarm(first, Inputs(50, sky, kSun), Bagged()));
  // No sample at all, or 4 (under the fit's 6).
  EXPECT_FALSE(RefitPerezWarm(first, Inputs(0, sky, kSun), Bagged()));
  ReconstructOptions one = Bagged();
  ChosenSkyModel unbagged = first;
  unbagged.perez_fits.resize(1);
  EXPECT_FALSE(RefitPerezWarm(unbagged, Inputs(1, sky, kSun), one));
  // Unbagged stays unbagged, whatever fit_bags says.
  const std::optional<ChosenSkyModel> warm = RefitPerezWarm(unbagged, Inputs(400, sky, kSun), one);
  ASSERT_TRUE(warm);
  EXPECT_EQ(warm->perez_fits.size(), 1u);
  EXPECT_EQ(warm->report.fit_bags, 0);
  ExpectReproduces(*warm, sky, 0.01);
}

}  // namespace
}  // namespace skydome
