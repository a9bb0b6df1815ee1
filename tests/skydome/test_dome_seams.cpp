// The seam measure against closed forms: images that agree give 0, two images of a constant sky
// with known values and weights give sqrt(w1 w2) / (w1 + w2) |L1 - L2| / |M|, a pixel seen by
// one image is not compared, the sun cap is left out, and the south meridian counts once.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_seams.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

SkySample Sample(const Eigen::Vector3d& dir, const Eigen::Vector3f& rgb, double weight) {
  SkySample s;
  s.dir_enu = dir.normalized();
  s.rgb = rgb;
  s.weight = static_cast<float>(weight);
  return s;
}

// One sample at every pixel centre of rows [y0, y1) (columns 0 .. W-2): a constant sky image.
DomeAccumulator ConstantImage(const DomeGrid& grid, int y0, int y1, const Eigen::Vector3f& rgb,
                              double weight) {
  DomeAccumulator acc(grid);
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x + 1 < grid.width_px; ++x) acc.Add(Sample(grid.DirectionEnu(x, y), rgb, weight));
  }
  return acc;
}

TEST(DomeSeams, ImagesThatAgreeGiveZero) {
  const DomeGrid grid = DomeGrid::FromHeight(32);
  DomeSeamAccumulator seams(grid);
  const Eigen::Vector3f sky(0.3f, 0.5f, 0.9f);
  seams.AddImage(ConstantImage(grid, 1, 10, sky, 0.25));
  seams.AddImage(ConstantImage(grid, 5, 15, sky, 2.0));
  const SeamMeasure m = seams.Measure();
  EXPECT_EQ(m.images, 2);
  // Rows 5 .. 9 overlap, and a splat at a pixel centre may leave a rounding-sized share in the
  // rows next to it (4 and 10).
  EXPECT_GE(m.pixels, std::size_t(5 * (grid.width_px - 1)));
  EXPECT_LE(m.pixels, std::size_t(7 * (grid.width_px - 1)));
  EXPECT_LT(m.rms_relative, 1e-7);
}

TEST(DomeSeams, TwoImagesWithKnownOffsetsGiveTheClosedForm) {
  const DomeGrid grid = DomeGrid::FromHeight(32);
  const Eigen::Vector3d sky(0.2, 0.4, 0.8);
  const double w1 = 1.0, w2 = 3.0;
  const Eigen::Vector3d l1 = 1.1 * sky, l2 = 0.9 * sky;
  DomeSeamAccumulator seams(grid);
  seams.AddImage(ConstantImage(grid, 2, 12, l1.cast<float>(), w1));
  seams.AddImage(ConstantImage(grid, 2, 12, l2.cast<float>(), w2));
  const Eigen::Vector3d mean = (w1 * l1 + w2 * l2) / (w1 + w2);
  const double expected = std::sqrt(w1 * w2) / (w1 + w2) * (l1 - l2).norm() / mean.norm();
  const SeamMeasure m = seams.Measure();
  EXPECT_NEAR(m.rms_relative, expected, 1e-6 * expected);
  // Equal weights, values L (1 +- a): the measure is a.
  DomeSeamAccumulator equal(grid);
  equal.AddImage(ConstantImage(grid, 2, 12, (1.05 * sky).cast<float>(), 1.0));
  equal.AddImage(ConstantImage(grid, 2, 12, (0.95 * sky).cast<float>(), 1.0));
  EXPECT_NEAR(equal.Measure().rms_relative, 0.05, 1e-6);
}

TEST(DomeSeams, ThreeImagesGiveTheWeightedVariance) {
  const DomeGrid grid = DomeGrid::FromHeight(16);
  const double v[3] = {1.0, 2.0, 4.0};
  DomeSeamAccumulator seams(grid);
  for (double value : v) seams.AddImage(ConstantImage(grid, 3, 6, Eigen::Vector3f::Constant(float(value)), 1.0));
  const double mean = 7.0 / 3.0;
  double variance = 0;
  for (double value : v) variance += (value - mean) * (value - mean) / 3.0;
  EXPECT_NEAR(seams.Measure().rms_relative, std::sqrt(variance) / mean, 1e-6);
}

TEST(DomeSeams, PixelsSeenByOneImageAreNotCompared) {
  const DomeGrid grid = DomeGrid::FromHeight(32);
  DomeSeamAccumulator seams(grid);
  seams.AddImage(ConstantImage(grid, 1, 5, Eigen::Vector3f(1, 1, 1), 1.0));
  seams.AddImage(ConstantImage(grid, 8, 12, Eigen::Vector3f(5, 5, 5), 1.0));
  const SeamMeasure m = seams.Measure();
  EXPECT_EQ(m.pixels, 0u);
  EXPECT_EQ(m.rms_relative, 0.0);
  EXPECT_EQ(m.solid_angle_sr, 0.0);
}

TEST(DomeSeams, TheSunCapIsLeftOut) {
  const DomeGrid grid = DomeGrid::FromHeight(64);
  // Two images agree everywhere but within 10 deg of the sun, where they differ by a factor 2.
  const Eigen::Vector3d sun(std::sin(40 * kDeg), 0.0, std::cos(40 * kDeg));
  DomeAccumulator a(grid), b(grid);
  int near_sun = 0;
  for (int y = 1; y < 25; ++y) {
    for (int x = 0; x + 1 < grid.width_px; ++x) {
      const Eigen::Vector3d d = grid.DirectionEnu(x, y);
      const bool near = d.dot(sun) > std::cos(10 * kDeg);
      near_sun += near;
      a.Add(Sample(d, Eigen::Vector3f(1, 1, 1), 1.0));
      b.Add(Sample(d, Eigen::Vector3f::Constant(near ? 2.0f : 1.0f), 1.0));
    }
  }
  ASSERT_GT(near_sun, 0);
  DomeSeamAccumulator seams(grid);
  seams.AddImage(a);
  seams.AddImage(b);
  SeamOptions options;
  options.sun_dir_enu = sun;
  options.sun_exclusion_deg = 11.0;  // the cap covers every pixel that differs
  EXPECT_LT(seams.Measure(options).rms_relative, 1e-7);
  options.sun_exclusion_deg = 0.0;
  EXPECT_GT(seams.Measure(options).rms_relative, 0.01);
}

TEST(DomeSeams, SolidAngleOfTheWholeHemisphereIsTwoPi) {
  for (int h : {16, 17}) {
    const DomeGrid grid = DomeGrid::FromHeight(h);
    DomeSeamAccumulator seams(grid);
    for (int k = 0; k < 2; ++k) {
      DomeAccumulator acc(grid);
      for (int y = 0; y < grid.height_px; ++y) {
        if (grid.UpperHemisphereShare(y) == 0) continue;
        for (int x = 0; x < grid.width_px; ++x) {
          Eigen::Vector3d d = grid.DirectionEnu(x, y);
          d.z() = std::max(d.z(), 0.0);
          if (d.squaredNorm() == 0) continue;
          acc.Add(Sample(d, Eigen::Vector3f(1, 1, 1), 1.0));
        }
      }
      seams.AddImage(acc);
    }
    const SeamMeasure m = seams.Measure();
    EXPECT_NEAR(m.solid_angle_sr, 2 * std::numbers::pi, 1e-9) << "H = " << h;
    // Every sky row but the zenith's one point (its pixels may share one direction).
    EXPECT_GE(m.pixels, std::size_t((grid.width_px - 1) * ((h - 1) / 2)));
  }
}

TEST(DomeSeams, BadInputThrows) {
  DomeSeamAccumulator seams(DomeGrid::FromHeight(16));
  EXPECT_THROW(seams.AddImage(DomeAccumulator(DomeGrid::FromHeight(8))), InputError);
  SeamOptions options;
  options.sun_exclusion_deg = -1;
  EXPECT_THROW(seams.Measure(options), InputError);
  options.sun_exclusion_deg = 3;
  options.sun_dir_enu = Eigen::Vector3d(std::nan(""), 0, 1);
  EXPECT_THROW(seams.Measure(options), InputError);
  EXPECT_THROW(DomeSeamAccumulator(DomeGrid{10, 3}), InputError);
}

}  // namespace
}  // namespace skydome
