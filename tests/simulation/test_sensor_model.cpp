// The whole sensor chain against hand-computed DN, the contract's relative radiance identity,
// clipping and the rosy artifact, the noise statistics (bounds from the sampling error), the veil
// the truth records, determinism across seeds and thread counts, and the bad inputs.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/simulation/sensor_model.hpp"

namespace skydome {
namespace {

LinearRadianceImage Constant(int w, int h, std::array<float, 3> rgb) {
  LinearRadianceImage image;
  image.width_px = w;
  image.height_px = h;
  image.rgb.resize(3 * std::size_t(w) * h);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = rgb[i % 3];
  return image;
}

std::uint16_t Dn(const SensorOutput& out, int x, int y, int c) {
  return out.dn[(std::size_t(y) * out.width_px + x) * 3 + c];
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(SensorExpose, ConstantRadianceGivesTheHandComputedDn) {
  SensorOptions o = SensorOptions::Ideal();  // k = 30000 e/(unit s), 4.5 e/DN
  o.white_balance = {1.9, 1.0, 1.6};
  // e = 30000 * 0.002 s * (50, 100, 25) = (3000, 6000, 1500); raw = e * 2 / 4.5 = (1333.3, 2666.7,
  // 666.7) -> (1333, 2667, 667); stored = raw * wb = (2532.7, 2667, 1067.2) -> (2533, 2667, 1067).
  const SensorOutput out = Expose(Constant(5, 4, {50, 100, 25}), 0.002, 2.0, {}, o);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) {
      EXPECT_EQ(Dn(out, x, y, 0), 2533);
      EXPECT_EQ(Dn(out, x, y, 1), 2667);
      EXPECT_EQ(Dn(out, x, y, 2), 1067);
      EXPECT_EQ(out.clipped[y * 5 + x], 0);
    }
}

TEST(SensorExpose, RelativeRadianceTimesTheFactorIsTheRadiance) {
  SensorOptions o = SensorOptions::Ideal();
  o.white_balance = {1.9, 1.0, 1.6};
  o.radiance_to_electrons = {12000, 25000, 17000};
  o.vignetting.enabled = true;
  o.vignetting.channel_scale = {1.1, 1.0, 0.9};
  LinearRadianceImage radiance = Constant(64, 40, {0, 0, 0});
  for (std::size_t i = 0; i < radiance.rgb.size(); ++i)
    radiance.rgb[i] = 20.0f + float((i * 7919) % 1000) / 20.0f;  // 20 .. 70: nothing clips
  const double t = 0.004, gain = 1.5;
  const SensorOutput out = Expose(radiance, t, gain, {}, o);
  for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(out.relative_to_radiance[c], 4.5 / o.radiance_to_electrons[c]);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(out.clipped[y * 64 + x], 0);
        const double flat = out.flat_field.At(x, y, c);
        // CONTRACT.md: DN_c / (white_balance_c * exposure_s * gain * flat_field_c).
        const double relative = Dn(out, x, y, c) / (o.white_balance[c] * t * gain * flat);
        const double bound_dn = 0.5 + 0.5 * o.white_balance[c];  // the stored and the raw rounding
        const double bound = bound_dn / (o.white_balance[c] * t * gain * flat) * out.relative_to_radiance[c];
        ASSERT_NEAR(relative * out.relative_to_radiance[c], radiance.rgb[(y * 64 + x) * 3 + c], bound)
            << x << "," << y << "," << c;
      }
}

TEST(SensorExpose, FlatFieldDivisionMakesAVignettedConstantFlat) {
  SensorOptions o = SensorOptions::Ideal();
  o.vignetting.enabled = true;
  o.vignetting.strength = 1.0;
  const SensorOutput out = Expose(Constant(81, 61, {80, 80, 80}), 0.001, 1.0, {}, o);
  // Centre: 30000 * 0.001 * 80 / 4.5 = 533.3 DN -> 533; the corners cos^4(45°) = 1/4 of it.
  EXPECT_EQ(Dn(out, 40, 30, 1), 533);
  EXPECT_NEAR(Dn(out, 0, 0, 1), 533.33 / 4, 0.5 + 1e-9);
  for (int y = 0; y < 61; ++y)
    for (int x = 0; x < 81; ++x)
      ASSERT_NEAR(Dn(out, x, y, 1) / out.flat_field.At(x, y, 1), 533.333, 1.0 / out.flat_field.At(x, y, 1));
}

TEST(SensorExpose, ClipsAtTwoToTheBitDepthMinusOne) {
  SensorOptions o = SensorOptions::Ideal();
  const SensorOutput out = Expose(Constant(3, 3, {1e6f, 1e6f, 1e6f}), 0.01, 1.0, {}, o);
  for (std::uint16_t v : out.dn) EXPECT_EQ(v, 4095);
  for (std::uint8_t f : out.clipped) EXPECT_EQ(f, 7);
  o.bit_depth = 10;
  const SensorOutput ten = Expose(Constant(3, 3, {1e6f, 1e6f, 1e6f}), 0.01, 1.0, {}, o);
  for (std::uint16_t v : ten.dn) EXPECT_EQ(v, 1023);
  o.bit_depth = 16;
  o.full_well_e = 1e9;
  const SensorOutput sixteen = Expose(Constant(3, 3, {1e6f, 1e6f, 1e6f}), 0.01, 1.0, {}, o);
  for (std::uint16_t v : sixteen.dn) EXPECT_EQ(v, 65535);
}

TEST(SensorExpose, WhiteBalanceClipsRedAndBlueBeforeGreen) {
  // The rosy artifact: a pixel of equal raw values just above the saturation of the channels with
  // the larger gains. raw = 30000 * 0.01 * L / 4.5 = 66.67 L.
  SensorOptions o = SensorOptions::Ideal();
  o.white_balance = {1.9, 1.0, 1.6};
  const float just_above = static_cast<float>(4095 / 1.6 / 66.6667 + 1.0);  // raw 2626: B 4202, R 4990
  const SensorOutput out = Expose(Constant(2, 2, {just_above, just_above, just_above}), 0.01, 1.0, {}, o);
  EXPECT_EQ(out.clipped[0], 1 | 4);  // R and B, not G
  EXPECT_EQ(Dn(out, 0, 0, 0), 4095);
  EXPECT_EQ(Dn(out, 0, 0, 2), 4095);
  EXPECT_EQ(Dn(out, 0, 0, 1), std::round(just_above * 30000 * 0.01 / 4.5));
  EXPECT_LT(Dn(out, 0, 0, 1), 4095);
  // Just below the red clip: nothing clipped.
  const float below = static_cast<float>(4095 / 1.9 / 66.6667 - 1.0);
  EXPECT_EQ(Expose(Constant(2, 2, {below, below, below}), 0.01, 1.0, {}, o).clipped[3], 0);
}

TEST(SensorExpose, FullWellBelowTheAdcRangeIsFlaggedThoughTheValueIsNot4095) {
  SensorOptions o = SensorOptions::Ideal();
  o.gain_e_per_dn = 6.0;  // full well = 3333 DN
  const SensorOutput out = Expose(Constant(2, 2, {1e5f, 1e5f, 1e5f}), 0.01, 1.0, {}, o);
  EXPECT_EQ(Dn(out, 1, 1, 1), 3333);
  EXPECT_EQ(out.clipped[3], 7);
}

TEST(SensorExpose, ShotNoiseVarianceIsTheMeanInElectrons) {
  SensorOptions o = SensorOptions::Ideal();
  o.shot_noise = true;
  o.gain_e_per_dn = 1.0;  // one electron per DN: the DN are the electron counts
  const int w = 256, h = 256;
  const double n = double(w) * h;
  for (const double mean_e : {12.0, 1000.0}) {
    // e = 30000 * 0.001 * L = 30 L
    const SensorOutput out =
        Expose(Constant(w, h, {float(mean_e / 30), float(mean_e / 30), float(mean_e / 30)}), 0.001, 1.0, {}, o);
    double s1 = 0, s2 = 0;
    for (std::size_t i = 1; i < out.dn.size(); i += 3) s1 += out.dn[i], s2 += double(out.dn[i]) * out.dn[i];
    const double mean = s1 / n, var = s2 / n - mean * mean;
    EXPECT_NEAR(mean, mean_e, 5 * std::sqrt(mean_e / n)) << mean_e;
    EXPECT_NEAR(var, mean_e, 5 * std::sqrt((mean_e + 2 * mean_e * mean_e) / n)) << mean_e;
  }
}

TEST(SensorExpose, ReadNoiseHasItsStandardDeviation) {
  SensorOptions o = SensorOptions::Ideal();
  o.read_noise_e = 10.0;
  o.gain_e_per_dn = 1.0;
  const int w = 256, h = 256;
  const double n = double(w) * h;
  const SensorOutput out = Expose(Constant(w, h, {50, 50, 50}), 0.001, 1.0, {}, o);  // 1500 e
  double s1 = 0, s2 = 0;
  for (std::size_t i = 0; i < out.dn.size(); i += 3) s1 += out.dn[i], s2 += double(out.dn[i]) * out.dn[i];
  const double mean = s1 / n, var = s2 / n - mean * mean;
  const double expected_var = 100.0 + 1.0 / 12;  // read noise plus the rounding of the ADC
  EXPECT_NEAR(mean, 1500, 5 * 10 / std::sqrt(n));
  EXPECT_NEAR(var, expected_var, 5 * expected_var * std::sqrt(2.0 / n));
}

TEST(SensorExpose, VeilIsZeroBehindGrowsInFrontAndIsRecorded) {
  SensorOptions o = SensorOptions::Ideal();
  o.flare.veil = {true, 0.03};
  SensorContext context;
  context.sun_irradiance = {300, 300, 300};
  const LinearRadianceImage dark = Constant(8, 6, {10, 10, 10});
  const SensorOutput base = Expose(dark, 0.002, 1.0, context, SensorOptions::Ideal());
  context.sun_direction_camera = Eigen::Vector3d(0, -0.6, -0.8);  // behind
  const SensorOutput behind = Expose(dark, 0.002, 1.0, context, o);
  EXPECT_EQ(behind.dn, base.dn);
  EXPECT_EQ(behind.veil_dn[1], 0.0);
  double previous = 0;
  for (double angle_deg : {85.0, 60.0, 30.0, 0.0}) {
    const double a = angle_deg * std::numbers::pi / 180;
    context.sun_direction_camera = Eigen::Vector3d(std::sin(a), 0, std::cos(a));
    const SensorOutput out = Expose(dark, 0.002, 1.0, context, o);
    // veil radiance = 0.03 * 300 / pi * cos(a); relative = radiance / (4.5 / 30000).
    const double veil_radiance = 0.03 * 300 / std::numbers::pi * std::cos(a);
    EXPECT_NEAR(out.veil_relative[1], veil_radiance * 30000 / 4.5, 1e-9);
    EXPECT_NEAR(out.veil_dn[1], veil_radiance * 30000 / 4.5 * 0.002, 1e-9);
    EXPECT_GT(out.veil_dn[1], previous);
    previous = out.veil_dn[1];
    // The image gains the recorded offset (to the rounding of the two images).
    EXPECT_NEAR(Dn(out, 3, 3, 1) - Dn(base, 3, 3, 1), out.veil_dn[1], 1.0);
  }
}

TEST(SensorExpose, VeilIsOneConstantInRelativeRadianceThroughTheVignetting) {
  SensorOptions o = SensorOptions::Ideal();
  o.vignetting.enabled = true;
  SensorOptions veiled = o;
  veiled.flare.veil = {true, 0.05};
  SensorContext context;
  context.sun_direction_camera = Eigen::Vector3d(0.3, -0.2, 0.9).normalized();
  context.sun_irradiance = {200, 150, 100};
  const LinearRadianceImage image = Constant(40, 30, {30, 30, 30});
  const double t = 0.002;
  const SensorOutput base = Expose(image, t, 1.0, context, o);
  const SensorOutput out = Expose(image, t, 1.0, context, veiled);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(out.veil_relative[c],
                0.05 * context.sun_irradiance[c] / std::numbers::pi * 0.9 / std::sqrt(0.09 + 0.04 + 0.81) * 30000 / 4.5,
                1e-9);
    for (int y = 0; y < 30; y += 7)
      for (int x = 0; x < 40; x += 9) {
        const double flat = out.flat_field.At(x, y, c);
        const double lift = (Dn(out, x, y, c) - Dn(base, x, y, c)) / (t * flat);
        ASSERT_NEAR(lift, out.veil_relative[c], 2.0 / (t * flat)) << x << "," << y << "," << c;
      }
  }
}

TEST(SensorExpose, SmearThroughTheChainIsTheColumnSumInDn) {
  SensorOptions o = SensorOptions::Ideal();
  o.smear.artifact = {true, 1e-3};
  LinearRadianceImage image = Constant(6, 50, {1, 1, 1});
  for (int y = 10; y < 14; ++y)
    for (int c = 0; c < 3; ++c) image.rgb[(y * 6 + 2) * 3 + c] = 100;  // a bright patch in column 2
  const double t = 0.001;                                              // e = 30 L
  const SensorOutput out = Expose(image, t, 1.0, {}, o);
  // Column 2: 46 pixels of 30 e and 4 of 3000 e: 13380 e, smear 13.38 e = 2.97 DN on every pixel.
  // Other columns: 50 * 30 e = 1500 e, smear 1.5 e = 0.33 DN.
  EXPECT_EQ(Dn(out, 2, 40, 1), std::round((30 + 13.38) / 4.5));
  EXPECT_EQ(Dn(out, 2, 11, 1), std::round((3000 + 13.38) / 4.5));
  EXPECT_EQ(Dn(out, 0, 40, 1), std::round((30 + 1.5) / 4.5));
}

TEST(SensorExpose, SameSeedSameBitsWhateverTheThreadsOtherSeedsDiffer) {
  const SensorOptions o;  // the default camera: all noise on
  LinearRadianceImage image = Constant(97, 53, {1, 2, 3});
  SensorContext context;
  context.seed = 7;
  context.image_index = 3;
  const SensorOutput a = Expose(image, 0.001, 1.0, context, o);
  SensorOutput one_thread;
  tbb::task_arena arena(1);
  arena.execute([&] { one_thread = Expose(image, 0.001, 1.0, context, o); });
  EXPECT_EQ(a.dn, one_thread.dn);
  EXPECT_EQ(a.dn, Expose(image, 0.001, 1.0, context, o).dn);
  context.seed = 8;
  EXPECT_NE(a.dn, Expose(image, 0.001, 1.0, context, o).dn);
  context.seed = 7;
  context.image_index = 4;
  EXPECT_NE(a.dn, Expose(image, 0.001, 1.0, context, o).dn);
}

TEST(SensorExpose, ChooseExposurePutsTheQuantileAtTheTarget) {
  SensorOptions o;
  const LinearRadianceImage image = Constant(10, 10, {0.5f, 0.8f, 1.2f});
  const double t = ChooseExposure(image, 2.0, o, 0.5, 1500.0);
  EXPECT_NEAR(t, 1500.0 * 4.5 / (30000 * double(0.8f) * 2.0 * 1.0), 1e-12);
  EXPECT_NEAR(Dn(Expose(image, t, 2.0, {}, SensorOptions::Ideal()), 5, 5, 1), 1500, 0.5);
  EXPECT_THROW(ChooseExposure(image, 2.0, o, 1.0, 1500.0), InputError);
  EXPECT_THROW(ChooseExposure(Constant(2, 2, {0, 0, 0}), 1.0, o), InputError);
}

TEST(SensorExpose, BadInputsNameWhatIsWrong) {
  const LinearRadianceImage image = Constant(6, 4, {1, 1, 1});
  SensorOptions o;
  o.bloom.artifact.strength = -0.1;
  EXPECT_NE(ErrorOf([&] { Expose(image, 0.001, 1.0, {}, o); }).find("SensorOptions.bloom.strength"), std::string::npos);
  o = SensorOptions{};
  o.smear.artifact.strength = std::nan("");
  EXPECT_NE(ErrorOf([&] { Expose(image, 0.001, 1.0, {}, o); }).find("smear.strength"), std::string::npos);
  o = SensorOptions{};
  o.flare.veil.strength = -1;
  EXPECT_NE(ErrorOf([&] { Expose(image, 0.001, 1.0, {}, o); }).find("flare.veil.strength"), std::string::npos);
  for (int bits : {0, 17}) {
    o = SensorOptions{};
    o.bit_depth = bits;
    EXPECT_NE(ErrorOf([&] { Expose(image, 0.001, 1.0, {}, o); }).find("bit_depth"), std::string::npos) << bits;
  }
  o = SensorOptions{};
  o.white_balance[2] = 0;
  EXPECT_NE(ErrorOf([&] { Expose(image, 0.001, 1.0, {}, o); }).find("white_balance[2]"), std::string::npos);
  o = SensorOptions{};
  o.vignetting.strength = -2;
  EXPECT_NE(ErrorOf([&] { Expose(image, 0.001, 1.0, {}, o); }).find("vignetting.strength"), std::string::npos);
  LinearRadianceImage bad = image;
  bad.rgb[(2 * 6 + 3) * 3 + 1] = std::numeric_limits<float>::infinity();
  EXPECT_NE(ErrorOf([&] { Expose(bad, 0.001, 1.0, {}, SensorOptions{}); }).find("pixel (3, 2) channel 1"),
            std::string::npos);
  bad.rgb[(2 * 6 + 3) * 3 + 1] = -1.0f;
  EXPECT_THROW(Expose(bad, 0.001, 1.0, {}, SensorOptions{}), InputError);
  EXPECT_NE(ErrorOf([&] { Expose(image, 0.0, 1.0, {}, SensorOptions{}); }).find("exposure_s"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { Expose(image, 0.001, std::nan(""), {}, SensorOptions{}); }).find("gain"), std::string::npos);
  LinearRadianceImage short_image = image;
  short_image.rgb.pop_back();
  EXPECT_THROW(Expose(short_image, 0.001, 1.0, {}, SensorOptions{}), InputError);
  SensorContext context;
  context.sun_irradiance[0] = -5;
  EXPECT_NE(ErrorOf([&] { Expose(image, 0.001, 1.0, context, SensorOptions{}); }).find("sun_irradiance[0]"),
            std::string::npos);
}

}  // namespace
}  // namespace skydome
