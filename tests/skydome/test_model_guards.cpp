// CheckModelOnGrid: a sky that goes negative is counted where the closed form says, a physical sky
// meets nothing, and the horizon-guard rows are the ones whose cos zenith is under the guard. The
// grid's directions are written here again from CONTRACT.md, not taken from DomeGrid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tbb/task_arena.h>
#include <limits>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/sky/model_guards.hpp"
#include "skydome/sky/sky_model.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;

// Pixel (x, y) of a W x H lat-long grid: latitude pi/2 - pi y/(H-1), longitude pi - 2 pi x/(W-1),
// EXR (sin lon cos lat, sin lat, cos lon cos lat) = (-east, up, north).
Eigen::Vector3d ContractDirection(int x, int y, int w, int h) {
  const double lat = kPi / 2 - kPi * y / (h - 1), lon = kPi - 2 * kPi * x / (w - 1);
  return {-std::sin(lon) * std::cos(lat), std::cos(lon) * std::cos(lat), std::sin(lat)};
}

TEST(ModelGuards, ASkyNegativeNearTheSunIsCountedWhereTheClosedFormSays) {
  // Perez with a = 0, c = -2, d = -3, e = 0: the indicatrix 1 - 2 exp(-3 gamma) is below zero for
  // gamma < ln(2) / 3 (13.2 deg), and 0.753 at the zenith for a sun 40 deg down from it.
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(40 * kPi / 180, 0.3);
  const SkyModel sky = SkyModel::Perez({0.0, -1.0, -2.0, -3.0, 0.0}, Eigen::Vector3d(1, 2, 3));
  const SkyModelRgb model = [&](const Eigen::Vector3d& d) { return sky.RadianceRgb(d, sun); };
  const int h = 64, w = 128;
  const ModelGridCheck check = CheckModelOnGrid(DomeGrid::FromHeight(h), model);
  const double zenith_value = 1 - 2 * std::exp(-3 * 40 * kPi / 180);
  long long want_pixels = 0;
  double want_lowest = 0;
  for (int y = 0; y <= (h - 1) / 2; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector3d d = ContractDirection(x, y, w, h);
      const double gamma = std::acos(std::clamp(d.dot(sun), -1.0, 1.0));
      const double relative = (1 - 2 * std::exp(-3 * gamma)) / zenith_value;
      if (relative < 0) {
        ++want_pixels;
        want_lowest = std::min(want_lowest, 3 * relative);  // the B channel, Lz 3
      }
    }
  }
  ASSERT_GT(want_pixels, 10);
  EXPECT_EQ(check.pixels, static_cast<long long>(w) * (h / 2));
  EXPECT_EQ(check.negative_pixels, want_pixels);
  EXPECT_EQ(check.negative_values, 3 * want_pixels);
  EXPECT_EQ(check.non_finite_values, 0);
  EXPECT_FALSE(check.Physical());
  EXPECT_NEAR(check.most_negative_value, want_lowest, 1e-9);
  EXPECT_LT(AngleBetweenRad(check.most_negative_dir_enu, sun), std::log(2.0) / 3);
}

TEST(ModelGuards, APhysicalSkyMeetsNothingAndTheHorizonGuardRowsAreCounted) {
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(85 * kPi / 180, 2.0);
  const SkyModel sky = SkyModel::Cie(12);
  const SkyModelRgb model = [&](const Eigen::Vector3d& d) { return sky.RadianceRgb(d, sun); };
  for (int h : {64, 129, 256}) {
    const int w = 2 * h;
    long long guard_rows = 0;
    for (int y = 0; y <= (h - 1) / 2; ++y) guard_rows += std::max(0.0, ContractDirection(0, y, w, h).z()) < 0.01;
    const ModelGridCheck check = CheckModelOnGrid(DomeGrid::FromHeight(h), model);
    EXPECT_TRUE(check.Physical()) << h;
    EXPECT_EQ(check.negative_values, 0) << h;
    EXPECT_EQ(check.most_negative_value, 0.0) << h;
    EXPECT_EQ(check.horizon_guard_pixels, guard_rows * w) << h;
  }
  // 64: the lowest row is 1.4 deg up, above the guard (0.57 deg); 129: the horizon row; 256: the
  // row 0.35 deg up.
  EXPECT_EQ(CheckModelOnGrid(DomeGrid::FromHeight(64), model).horizon_guard_pixels, 0);
  EXPECT_EQ(CheckModelOnGrid(DomeGrid::FromHeight(129), model).horizon_guard_pixels, 258);
  EXPECT_EQ(CheckModelOnGrid(DomeGrid::FromHeight(256), model).horizon_guard_pixels, 512);
}

TEST(ModelGuards, NonFiniteValuesAreCountedAndAnEmptyModelIsRefused) {
  const SkyModelRgb nan_at_zenith = [](const Eigen::Vector3d& d) {
    return d.z() > 0.999 ? Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()) : Eigen::Vector3d::Ones();
  };
  const ModelGridCheck check = CheckModelOnGrid(DomeGrid::FromHeight(32), nan_at_zenith);
  EXPECT_EQ(check.non_finite_values, 3 * 64);  // row 0 is the zenith, one direction 64 times
  EXPECT_FALSE(check.Physical());
  EXPECT_THROW(CheckModelOnGrid(DomeGrid::FromHeight(32), SkyModelRgb{}), InputError);
}

// The rows are checked side by side: the lowest value is still the first met in the grid's scan
// order (row by row, x within a row), whatever the threads. A model at -1 everywhere in rows 3
// and 9 and -0.5 elsewhere below row 2: the first -1 is pixel (0, 3).
TEST(ModelGuards, TheFirstLowestValueInScanOrderIsKeptOnAnyThreads) {
  const int h = 32, w = 64;
  const SkyModelRgb model = [&](const Eigen::Vector3d& d) {
    const double lat = std::asin(std::clamp(d.z(), -1.0, 1.0));
    const int y = static_cast<int>(std::lround((kPi / 2 - lat) * (h - 1) / kPi));
    return Eigen::Vector3d::Constant(y == 3 || y == 9 ? -1.0 : (y > 2 ? -0.5 : 1.0));
  };
  for (int threads : {1, 2, 5}) {
    const ModelGridCheck check =
        tbb::task_arena(threads).execute([&] { return CheckModelOnGrid(DomeGrid::FromHeight(h), model); });
    EXPECT_EQ(check.pixels, 16 * w);
    EXPECT_EQ(check.negative_pixels, 13 * w) << threads;  // rows 3..15
    EXPECT_EQ(check.negative_values, 3 * 13 * w);
    EXPECT_EQ(check.most_negative_value, -1.0);
    EXPECT_LT((check.most_negative_dir_enu - ContractDirection(0, 3, w, h)).norm(), 1e-12) << threads;
  }
}

}  // namespace
}  // namespace skydome
