// The artifacts alone, against closed forms written here: smear as strength * column sum, bloom as
// OpenCV's own Gaussian kernels applied by hand and as charge conservation, veil and glare curves.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>

#include "skydome/core/error.hpp"
#include "skydome/simulation/sensor_artifacts.hpp"
#include "skydome/simulation/sensor_model.hpp"

namespace skydome {
namespace {

double Sum(const ChargeImage& image, int c) {
  double s = 0;
  for (std::size_t i = c; i < image.electrons.size(); i += 3) s += image.electrons[i];
  return s;
}

TEST(Smear, AddsStrengthTimesEachColumnsSumToTheWholeColumn) {
  ChargeImage incident(9, 7);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> e(0, 5000);
  for (double& v : incident.electrons) v = e(gen);
  ChargeImage charge = incident;
  SmearOptions o;
  o.artifact = {true, 1e-3};
  ApplySmear(incident, o, charge);
  for (int x = 0; x < 9; ++x)
    for (int c = 0; c < 3; ++c) {
      double column = 0;
      for (int y = 0; y < 7; ++y) column += incident.At(x, y, c);
      for (int y = 0; y < 7; ++y) EXPECT_NEAR(charge.At(x, y, c) - incident.At(x, y, c), 1e-3 * column, 1e-9);
    }
  o.artifact.enabled = false;
  ChargeImage off = incident;
  ApplySmear(incident, o, off);
  EXPECT_EQ(off.electrons, incident.electrons);
}

TEST(FullWell, ClampsAndReportsTheOverflowWithoutBloom) {
  ChargeImage charge(4, 3);
  charge.At(1, 1, 0) = 25000;
  charge.At(2, 2, 2) = 20500;
  charge.At(0, 0, 1) = 19999;
  BloomOptions o;
  o.artifact.enabled = false;
  const auto over = ApplyFullWellAndBloom(20000, o, charge);
  EXPECT_EQ(over[0], 5000);
  EXPECT_EQ(over[1], 0);
  EXPECT_EQ(over[2], 500);
  EXPECT_EQ(charge.At(1, 1, 0), 20000);
  EXPECT_EQ(charge.At(2, 2, 2), 20000);
  EXPECT_EQ(charge.At(0, 0, 1), 19999);
}

TEST(Bloom, SpillsTheThreeGaussiansOfOpenCVsKernels) {
  const int n = 161, cx = 80, cy = 80;
  ChargeImage charge(n, n);
  for (double& v : charge.electrons) v = 1000;
  charge.At(cx, cy, 1) = 20000 + 90000;  // 90000 e over a full well of 20000
  BloomOptions o;
  o.artifact = {true, 0.3};
  o.sigma_px = 2.0;
  ApplyFullWellAndBloom(20000, o, charge);
  // The spill at (cx + dx, cy + dy) is strength / 3 * sum_s k_s(dx) k_s(dy), k_s OpenCV's kernel.
  for (const auto& [dx, dy] : std::vector<std::pair<int, int>>{{1, 0}, {3, 4}, {10, 0}, {0, 25}, {40, 40}}) {
    double expected = 0;
    for (double s : {1.0, 3.0, 9.0}) {
      const int reach = static_cast<int>(std::ceil(4 * s * o.sigma_px));
      if (std::abs(dx) > reach || std::abs(dy) > reach) continue;
      const cv::Mat k = cv::getGaussianKernel(2 * reach + 1, s * o.sigma_px, CV_64F);
      expected += k.at<double>(reach + dx) * k.at<double>(reach + dy);
    }
    expected *= 0.3 / 3 * 90000;
    EXPECT_NEAR(charge.At(cx + dx, cy + dy, 1) - 1000, expected, 1e-9 * 90000) << dx << "," << dy;
    EXPECT_EQ(charge.At(cx + dx, cy + dy, 0), 1000);  // the other channels had no overflow
  }
}

TEST(Bloom, ConservesTheSpilledChargeAndTouchesNothingFarAway) {
  const int n = 301;
  ChargeImage charge(n, n);
  for (double& v : charge.electrons) v = 500;
  // A small over-full spot whose spill stays under the full well around it.
  for (int y = 148; y <= 152; ++y)
    for (int x = 148; x <= 152; ++x) charge.At(x, y, 2) = 20000 + 4000;
  ChargeImage clamped = charge;
  for (double& v : clamped.electrons) v = std::min(v, 20000.0);
  BloomOptions o;
  o.artifact = {true, 0.25};
  o.sigma_px = 3.0;
  const auto over = ApplyFullWellAndBloom(20000, o, charge);
  EXPECT_DOUBLE_EQ(over[2], 25 * 4000.0);
  // Everything the spill left in the well is strength * overflow (the spot itself is full: its
  // own share of the spill is lost to the clamp, so count it separately).
  double lost_in_spot = 0;
  const double added = Sum(charge, 2) - Sum(clamped, 2);
  for (int y = 148; y <= 152; ++y)
    for (int x = 148; x <= 152; ++x) EXPECT_EQ(charge.At(x, y, 2), 20000.0);
  // The spot's own share: the kernel's weight on the 5x5 spot, summed by hand with OpenCV's kernels.
  for (double s : {1.0, 3.0, 9.0}) {
    const int reach = static_cast<int>(std::ceil(4 * s * o.sigma_px));
    const cv::Mat k = cv::getGaussianKernel(2 * reach + 1, s * o.sigma_px, CV_64F);
    double share = 0;  // sum over source and target pixels of the spot
    for (int sy = -2; sy <= 2; ++sy)
      for (int sx = -2; sx <= 2; ++sx)
        for (int ty = -2; ty <= 2; ++ty)
          for (int tx = -2; tx <= 2; ++tx) share += k.at<double>(reach + tx - sx) * k.at<double>(reach + ty - sy);
    lost_in_spot += 0.25 / 3 * 4000 * share;
  }
  EXPECT_NEAR(added + lost_in_spot, 0.25 * over[2], 1e-6 * over[2]);
  // Beyond the widest kernel's reach (4 * 9 * 3 = 108 px) from the spot: untouched.
  EXPECT_EQ(charge.At(150, 148 - 109, 2), 500);
  EXPECT_GT(charge.At(150, 148 - 100, 2), 500);
  EXPECT_EQ(charge.At(10, 10, 2), 500);
  EXPECT_EQ(charge.At(150, 140, 0), 500);
}

TEST(Bloom, NothingHappensBelowTheFullWell) {
  ChargeImage charge(50, 40);
  for (double& v : charge.electrons) v = 19999.5;
  const ChargeImage before = charge;
  BloomOptions o;
  o.artifact = {true, 1.0};
  const auto over = ApplyFullWellAndBloom(20000, o, charge);
  EXPECT_EQ(over[0] + over[1] + over[2], 0);
  EXPECT_EQ(charge.electrons, before.electrons);
}

TEST(Veil, ZeroBehindGrowingAsTheSunComesInFront) {
  FlareOptions o;
  o.veil = {true, 0.04};
  const std::array<double, 3> sun{100, 90, 80};
  EXPECT_EQ(VeilRadiance(sun, -0.5, o)[0], 0.0);
  EXPECT_EQ(VeilRadiance(sun, 0.0, o)[1], 0.0);
  double previous = 0;
  for (double cos_axis : {0.1, 0.3, 0.6, 0.9, 1.0}) {
    const auto veil = VeilRadiance(sun, cos_axis, o);
    EXPECT_GT(veil[0], previous);
    previous = veil[0];
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(veil[c], 0.04 * sun[c] / std::numbers::pi * cos_axis);
  }
  o.veil.enabled = false;
  EXPECT_EQ(VeilRadiance(sun, 1.0, o)[2], 0.0);
}

TEST(Veil, TheBaseVeilIsItsStrengthTimesTheMedianRadianceWhateverTheSun) {
  FlareOptions o;
  o.veil_scene = {true, 0.004};
  const auto base = SceneVeilRadiance({2.0, 5.0, 0.0}, o);
  EXPECT_DOUBLE_EQ(base[0], 0.008);
  EXPECT_DOUBLE_EQ(base[1], 0.02);
  EXPECT_EQ(base[2], 0.0);
  o.veil_scene.enabled = false;
  EXPECT_EQ(SceneVeilRadiance({2.0, 5.0, 1.0}, o)[1], 0.0);
  // Through the sensor: a sun behind the camera leaves the base veil, on the median (not the
  // mean, which a few very bright pixels would lift).
  SensorOptions s = SensorOptions::Ideal();
  s.flare.veil = {true, 0.05};
  s.flare.veil_scene = {true, 0.01};
  LinearRadianceImage image{10, 10, std::vector<float>(300, 4.0f)};
  for (int i = 0; i < 3 * 10; ++i) image.rgb[i] = 1e4f;  // a bright first row
  SensorContext behind;
  behind.sun_direction_camera = Eigen::Vector3d(0, 0, -1);
  behind.sun_irradiance = {500, 500, 500};
  const SensorOutput out = Expose(image, 0.001, 1.0, behind, s);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(out.veil_relative[c], 0.01 * 4.0 * 30000 / 4.5, 1e-9);
  s.flare.veil_scene.strength = 1.5;
  try {
    s.Check();
    ADD_FAILURE() << "no error for a base veil strength of 1.5";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flare.veil_scene.strength"), std::string::npos) << e.what();
  }
}

TEST(Glare, FallsAsTheCubeOfTheDistanceFarOut) {
  FlareOptions o;
  o.glare = {true, 0.5};
  o.glare_radius_px = 10;
  EXPECT_DOUBLE_EQ(GlareRadiance(60, 0, o), 0.5 * 60 / std::numbers::pi);
  EXPECT_DOUBLE_EQ(GlareRadiance(60, 10, o), 0.5 * 60 / std::numbers::pi * std::pow(2.0, -1.5));
  EXPECT_NEAR(GlareRadiance(60, 1000, o) / GlareRadiance(60, 2000, o), 8.0, 1e-3);
  o.glare.enabled = false;
  EXPECT_EQ(GlareRadiance(60, 0, o), 0.0);
}

}  // namespace
}  // namespace skydome
