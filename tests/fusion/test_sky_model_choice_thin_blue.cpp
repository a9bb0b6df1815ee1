// The fit when the reliable images' blue sky is too thin to carry the dome (ReconstructOptions::
// stand_in_thin_reliable_blue; docs/model_selection.md, "Reliable blue sky too thin for the dome"):
// one camera with the sun behind it sees a sliver of sky (a slit between two facades), the others
// see the dome. The sky is a Perez sky whose five coefficients are typed here (between the CIE
// clear types, so no CIE shape is it), L = Lz f(z, gamma) / f(0, z_sun),
// f = (1 + a exp(b / cos z)) (1 + c exp(d gamma) + e cos^2 gamma) (Perez, Seals & Michalsky 1993).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "skydome/fusion/reconstruct_options.hpp"
#include "skydome/fusion/sky_model_choice.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSunZenith = 40 * kPi / 180;
constexpr double kSunAzimuth = 2.0;
const Eigen::Vector3d kSun = EnuFromZenithAzimuth(kSunZenith, kSunAzimuth);

double PerezF(double cos_z, double gamma) {
  constexpr double a = -0.9, b = -0.45, c = 7.0, d = -2.2, e = 0.35;
  return (1 + a * std::exp(b / std::max(cos_z, 0.01))) * (1 + c * std::exp(d * gamma) + e * std::cos(gamma) * std::cos(gamma));
}

Eigen::Vector3d Sky(const Eigen::Vector3d& dir) {
  const Eigen::Vector3d d = dir.normalized();
  const double gamma = std::acos(std::clamp(d.dot(kSun), -1.0, 1.0));
  return Eigen::Vector3d(0.8, 1.1, 1.6) * (PerezF(d.z(), gamma) / PerezF(1.0, kSunZenith));
}

SkySample Sample(const Eigen::Vector3d& dir, bool reliable, std::uint32_t source) {
  SkySample s;
  s.dir_enu = dir;
  s.rgb = Sky(dir).cast<float>();
  s.weight = 1.0f;
  s.reliable = reliable;
  s.source_id = source;
  return s;
}

// `n` samples of the reliable camera (source 1) in a slit: zenith 55-65 deg, 0.25 rad of azimuth
// opposite the sun (a handful of the 512 dome cells).
std::vector<SkySample> Slit(int n) {
  std::vector<SkySample> out;
  for (int i = 0; i < n; ++i) {
    const double zenith = (55.0 + 10.0 * ((i * 7) % n) / n) * kPi / 180;
    const double azimuth = kSunAzimuth + kPi + 0.25 * (double(i) / n - 0.5);
    out.push_back(Sample(EnuFromZenithAzimuth(zenith, azimuth), true, 1));
  }
  return out;
}

// `n` samples of two cameras with the sun in front (sources 2 and 3) on a spiral over zenith
// 0..80 deg.
std::vector<SkySample> Dome(int n) {
  std::vector<SkySample> out;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d =
        EnuFromZenithAzimuth((80.0 * kPi / 180) * std::sqrt((i + 0.5) / n), std::fmod(2.39996323 * i, 2 * kPi));
    out.push_back(Sample(d, false, 2 + static_cast<std::uint32_t>(i % 2)));
  }
  return out;
}

ModelChoiceInputs Inputs(int slit, int dome, double blue_share = 0.9) {
  ModelChoiceInputs in;
  in.sun_dir_enu = kSun;
  in.blue_fit_samples = Slit(slit);
  for (const SkySample& s : Dome(dome)) in.blue_fit_samples.push_back(s);
  in.sky_fit_samples = in.blue_fit_samples;
  in.sky_pixels = 100000;
  in.blue_sky_pixels = static_cast<long long>(blue_share * in.sky_pixels);
  return in;
}

ReconstructOptions On() {
  ReconstructOptions o;
  o.stand_in_thin_reliable_blue = true;
  o.fit_all_starts = true;
  return o;
}

// The largest relative error of the model's green over zenith 0..80 deg (every 10 deg, eight azimuths).
double WorstGreenError(const ChosenSkyModel& m) {
  double worst = 0;
  for (int z = 0; z <= 80; z += 10) {
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d d = EnuFromZenithAzimuth(z * kPi / 180, k * kPi / 4);
      worst = std::max(worst, std::abs(m.radiance(d)[1] / Sky(d)[1] - 1));
    }
  }
  return worst;
}

TEST(ThinReliableBlue, TheTestFollowsItsBars) {
  // 40 slit samples: under 60 and in a handful of cells; the dome's 600 meet both.
  EXPECT_TRUE(ThinReliableBlueStandsIn(Inputs(40, 600), On()));
  EXPECT_TRUE(ThinReliableBlueStandsIn(Inputs(40, 600), ReconstructOptions{}));  // on by default
  ReconstructOptions off;
  off.stand_in_thin_reliable_blue = false;
  EXPECT_FALSE(ThinReliableBlueStandsIn(Inputs(40, 600), off));
  // The reliable camera sees the dome (200 samples over zenith 0..80 deg): enough for Perez.
  ModelChoiceInputs wide = Inputs(0, 600);
  for (SkySample s : Dome(200)) {
    s.reliable = true;
    s.source_id = 1;
    wide.blue_fit_samples.push_back(s);
  }
  EXPECT_FALSE(ThinReliableBlueStandsIn(wide, On()));
  // The pool is thin as well (40 + 15 samples: under 60), or the blue sky under min_blue_share
  // (0.1): Perez would not be offered on it either, so the reliable sliver keeps the fit. Under
  // broken cloud (blue 30 %, under thin_blue_min_blue_share) the clouds are the sky: no pool.
  EXPECT_FALSE(ThinReliableBlueStandsIn(Inputs(40, 15), On()));
  EXPECT_FALSE(ThinReliableBlueStandsIn(Inputs(40, 600, 0.05), On()));
  EXPECT_FALSE(ThinReliableBlueStandsIn(Inputs(40, 600, 0.3), On()));
  ReconstructOptions any_share = On();
  any_share.thin_blue_min_blue_share = 0.2;
  EXPECT_TRUE(ThinReliableBlueStandsIn(Inputs(40, 600, 0.3), any_share));
  // The bar in cells is a knob: 40 slit samples in a handful of cells pass a bar of 3.
  ReconstructOptions three = On();
  three.thin_blue_min_cells = 3;
  three.min_fit_samples = 30;
  EXPECT_FALSE(ThinReliableBlueStandsIn(Inputs(40, 600), three));
  // No reliable sample: the older rule (every image stands in) decides, not this one.
  EXPECT_FALSE(ThinReliableBlueStandsIn(Inputs(0, 600), On()));
}

TEST(ThinReliableBlue, TheSliverNoLongerSetsTheDome) {
  ReconstructOptions off;
  off.stand_in_thin_reliable_blue = false;
  off.fit_all_starts = true;
  const ChosenSkyModel sliver = ChooseSkyModel(Inputs(40, 600), off);
  EXPECT_NE(sliver.report.reason.find("Perez not offered"), std::string::npos) << sliver.report.reason;
  EXPECT_NE(sliver.report.reason.find("40 blue-sky fit samples"), std::string::npos) << sliver.report.reason;
  EXPECT_NE(sliver.report.name, "perez");

  const ChosenSkyModel pooled = ChooseSkyModel(Inputs(40, 600), On());
  EXPECT_NE(pooled.report.reason.find("reliable blue sky too thin to carry the dome"), std::string::npos)
      << pooled.report.reason;
  EXPECT_EQ(pooled.report.name, "perez") << pooled.report.reason;
  EXPECT_GE(pooled.report.fit_cells, 12);
  // Exact data of a Perez sky: the fit on the pool gives it back over the dome.
  EXPECT_LT(WorstGreenError(pooled), 0.02) << pooled.report.reason;
  EXPECT_GT(WorstGreenError(sliver), 3 * WorstGreenError(pooled)) << sliver.report.name;
}

TEST(ThinReliableBlue, TheWarmRefitTakesThePoolToo) {
  const ChosenSkyModel first = ChooseSkyModel(Inputs(40, 600), On());
  ASSERT_EQ(first.report.name, "perez");
  const std::optional<ChosenSkyModel> warm = RefitPerezWarm(first, Inputs(40, 600), On());
  ASSERT_TRUE(warm.has_value());
  // On the other images' 600 samples (the default, as with no reliable image), not the slit's 40.
  EXPECT_EQ(warm->report.channels[1].sample_count, 600);
  EXPECT_LT(WorstGreenError(*warm), 0.02);
  // With the sliver kept in the pool: 40 + 600.
  ReconstructOptions pool = On();
  pool.thin_blue_keep_reliable = true;
  const ChosenSkyModel pooled = ChooseSkyModel(Inputs(40, 600), pool);
  ASSERT_EQ(pooled.report.name, "perez");
  EXPECT_EQ(pooled.report.channels[1].sample_count, 640);
  EXPECT_LT(WorstGreenError(pooled), 0.02);
}

}  // namespace
}  // namespace skydome
