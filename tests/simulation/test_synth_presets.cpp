#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/simulation/synth_presets.hpp"

namespace {

using skydome::InputError;
using skydome::SynthOptions;
using skydome::SynthSize;

TEST(SynthPresets, EveryContractPresetIsValid) {
  // The contract's list, written out here independently of SynthPresetNames().
  const std::vector<std::string> contract{"clear",    "cloudy", "overcast",    "low-sun",
                                          "high-sun", "canyon", "worn-sensor", "glass-facades"};
  EXPECT_EQ(skydome::SynthPresetNames(), contract);
  for (const auto& name : contract) {
    for (const SynthSize size : {SynthSize::kSmall, SynthSize::kFull}) {
      const SynthOptions o = SynthOptions::FromPreset(name, size, 7);
      EXPECT_NO_THROW(o.Check()) << name;
      EXPECT_EQ(o.preset, name);
    }
  }
}

TEST(SynthPresets, UnknownPresetNamesTheValidOnes) {
  try {
    SynthOptions::FromPreset("foggy");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("foggy"), std::string::npos) << m;
    EXPECT_NE(m.find("clear, cloudy, overcast, low-sun, high-sun, canyon, worn-sensor, glass-facades"), std::string::npos) << m;
  }
  EXPECT_THROW(SynthOptions::FromPreset(""), InputError);
  EXPECT_THROW(SynthOptions::FromPreset("Clear"), InputError);
}

TEST(SynthPresets, PresetsChangeWhatTheyName) {
  const SynthOptions clear = SynthOptions::FromPreset("clear");
  EXPECT_FALSE(clear.sky.clouds.has_value());
  const SynthOptions cloudy = SynthOptions::FromPreset("cloudy");
  ASSERT_TRUE(cloudy.sky.clouds.has_value());
  EXPECT_GT(cloudy.sky.clouds->cover, 0.1);
  EXPECT_LT(cloudy.sky.clouds->cover, 0.9);
  const SynthOptions overcast = SynthOptions::FromPreset("overcast");
  ASSERT_TRUE(overcast.sky.clouds.has_value());
  EXPECT_DOUBLE_EQ(overcast.sky.clouds->cover, 1.0);
  EXPECT_GT(overcast.sky.clouds->optical_depth_floor, 5.0);
  // A canyon: narrow and tall (the street scene's own Canyon() preset: 11 m, 18-40 m).
  const SynthOptions canyon = SynthOptions::FromPreset("canyon");
  EXPECT_DOUBLE_EQ(canyon.street.street_width_m, 11.0);
  EXPECT_GE(canyon.street.min_building_height_m, 18.0);
  EXPECT_LT(canyon.street.street_width_m, clear.street.street_width_m);
  // The worn sensor has more read noise and veil than the default one.
  const SynthOptions worn = SynthOptions::FromPreset("worn-sensor");
  EXPECT_GT(worn.sensor.read_noise_e, clear.sensor.read_noise_e);
  EXPECT_TRUE(worn.sensor.smear.artifact.enabled);
  // Same response in both: the relative-radiance factor differs only through the sensor's gain.
  EXPECT_EQ(worn.sensor.radiance_to_electrons, clear.sensor.radiance_to_electrons);
  // Low sun in the evening, high sun at the June solstice's noon (UTC): times differ.
  EXPECT_NE(SynthOptions::FromPreset("low-sun").time.unix_seconds, clear.time.unix_seconds);
  EXPECT_NE(SynthOptions::FromPreset("high-sun").time.unix_seconds, clear.time.unix_seconds);
}

TEST(SynthPresets, SizesDiffer) {
  const SynthOptions small = SynthOptions::FromPreset("clear", SynthSize::kSmall);
  const SynthOptions full = SynthOptions::FromPreset("clear", SynthSize::kFull);
  EXPECT_LE(small.rig.width_px * small.rig.height_px, 1024 * 768);
  EXPECT_GE(small.rig.width_px * small.rig.height_px, 640 * 480);
  EXPECT_GE(full.rig.width_px * full.rig.height_px, 2'000'000);
  EXPECT_LE(full.rig.width_px * full.rig.height_px, 5'000'000);
  EXPECT_EQ(skydome::ParseSynthSize("small"), SynthSize::kSmall);
  EXPECT_EQ(skydome::ParseSynthSize("full"), SynthSize::kFull);
  EXPECT_THROW(skydome::ParseSynthSize("medium"), InputError);
}

TEST(SynthPresets, SeedReachesEverySubModel) {
  const SynthOptions a = SynthOptions::FromPreset("cloudy", SynthSize::kSmall, 1);
  const SynthOptions b = SynthOptions::FromPreset("cloudy", SynthSize::kSmall, 2);
  const SynthOptions a2 = SynthOptions::FromPreset("cloudy", SynthSize::kSmall, 1);
  EXPECT_NE(a.street.seed, b.street.seed);
  EXPECT_NE(a.trajectory.seed, b.trajectory.seed);
  EXPECT_NE(a.shots.seed, b.shots.seed);
  EXPECT_NE(a.shots.pose_errors.seed, b.shots.pose_errors.seed);
  EXPECT_NE(a.lidar.seed, b.lidar.seed);
  EXPECT_NE(a.given.seed, b.given.seed);
  EXPECT_NE(a.sky.clouds->seed, b.sky.clouds->seed);
  EXPECT_EQ(a.street.seed, a2.street.seed);
  EXPECT_EQ(a.sky.clouds->seed, a2.sky.clouds->seed);
  EXPECT_NE(a.street.seed, a.lidar.seed);  // distinct streams within one segment
}

TEST(SynthPresets, SiteIsChecked) {
  SynthOptions o = SynthOptions::FromPreset("clear");
  EXPECT_THROW(o.SetSite(95.0, 2.0), InputError);
  EXPECT_THROW(o.SetSite(-90.5, 2.0), InputError);
  EXPECT_THROW(o.SetSite(45.0, 181.0), InputError);
  EXPECT_THROW(o.SetSite(std::nan(""), 2.0), InputError);
  EXPECT_NO_THROW(o.SetSite(90.0, -180.0));
  EXPECT_DOUBLE_EQ(o.origin.lat_deg, 90.0);
  o.origin.height_m = std::nan("");
  EXPECT_THROW(o.Check(), InputError);
}

TEST(SynthPresets, NightIsRefused) {
  SynthOptions o = SynthOptions::FromPreset("clear");
  // Paris at 23:00 UTC in July: the sun is ~15 deg below the horizon (solar midnight ~23:50 UTC).
  o.time = skydome::ParseIso8601("2011-07-19T23:00:00Z");
  EXPECT_THROW(o.Check(), InputError);
  // The low-sun preset's evening sun is still up.
  EXPECT_NO_THROW(SynthOptions::FromPreset("low-sun").Check());
}

TEST(SynthPresets, CheckRejectsBadNumbers) {
  SynthOptions o = SynthOptions::FromPreset("clear");
  o.exposure_quantile = 1.0;
  EXPECT_THROW(o.Check(), InputError);
  o = SynthOptions::FromPreset("clear");
  o.samples_per_pixel = 0;
  EXPECT_THROW(o.Check(), InputError);
  o = SynthOptions::FromPreset("clear");
  o.street.min_building_height_m = -3.0;  // impossible geometry
  EXPECT_THROW(o.Check(), InputError);
}

}  // namespace
