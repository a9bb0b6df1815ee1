// The vertical smear's estimate and removal against images smeared here by the frame-transfer
// law itself (every pixel gains s times its column's true charge), on a street-like scene: a
// smooth sky over buildings whose corners step the column sums.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "skydome/core/error.hpp"
#include "skydome/core/vertical_smear.hpp"

namespace skydome {
namespace {

constexpr int kWidth = 320, kHeight = 240;

struct Scene {
  LinearImage truth;  // radiance without smear
  FlatField flat;
  std::vector<std::uint8_t> sky;
};

// Sky brighter toward one side and the horizon, buildings of stepped heights (a new height every
// 9 to 30 columns), dimmer than the sky; vignetting 0.6 in the corners.
Scene StreetScene(unsigned seed, double glare = 0) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> width(9, 30), height(40, 200);
  std::uniform_real_distribution<double> wall(0.15, 0.45);
  Scene s;
  s.truth = LinearImage(kWidth, kHeight);
  s.flat = {kWidth, kHeight, std::vector<float>(std::size_t(kWidth) * kHeight * 3), "vignetting"};
  s.sky.assign(std::size_t(kWidth) * kHeight, 0);
  int x = 0;
  while (x < kWidth) {
    const int w = width(rng), h = height(rng);
    const double albedo = wall(rng);
    for (int k = x; k < std::min(kWidth, x + w); ++k) {
      for (int y = 0; y < kHeight; ++y) {
        const bool is_sky = y < kHeight - h;
        const double sky = (1.0 + 0.4 * k / kWidth + 0.3 * y / kHeight) * (1.0 + glare * std::exp(-k / 60.0));
        const std::size_t p = s.truth.PixelIndex(k, y);
        for (int c = 0; c < 3; ++c) s.truth.rgb[p * 3 + c] = float((is_sky ? sky : albedo) * (0.8 + 0.2 * c));
        s.sky[p] = is_sky && y < kHeight - h - 2;  // the masks keep off the roofline
        const double r2 = (std::pow((k - kWidth / 2.0) / kWidth, 2) + std::pow((y - kHeight / 2.0) / kWidth, 2)) * 4;
        for (int c = 0; c < 3; ++c) s.flat.rgb[p * 3 + c] = float(1.0 - 0.4 * r2 / 1.25);
      }
    }
    x += w;
  }
  return s;
}

// The frame-transfer law in charge (radiance times flat-field), then back to radiance.
LinearImage Smeared(const Scene& s, double smear_per_pixel, double noise = 0, unsigned seed = 1) {
  LinearImage out = s.truth;
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int x = 0; x < kWidth; ++x) {
    for (int c = 0; c < 3; ++c) {
      double column = 0;
      for (int y = 0; y < kHeight; ++y) {
        const std::size_t p = s.truth.PixelIndex(x, y);
        column += s.truth.rgb[p * 3 + c] * s.flat.rgb[p * 3 + c];
      }
      for (int y = 0; y < kHeight; ++y) {
        const std::size_t p = s.truth.PixelIndex(x, y);
        const double charge = s.truth.rgb[p * 3 + c] * s.flat.rgb[p * 3 + c] + smear_per_pixel * column;
        out.rgb[p * 3 + c] = float(charge * (1 + noise * gauss(rng)) / s.flat.rgb[p * 3 + c]);
      }
    }
  }
  return out;
}

double MaxRelativeDifference(const LinearImage& a, const LinearImage& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) worst = std::max(worst, std::abs(a.rgb[i] / b.rgb[i] - 1.0));
  return worst;
}

TEST(VerticalSmear, AWornSensorsSmearIsMeasuredAndTakenOutExactly) {
  const Scene scene = StreetScene(3);
  const double s = 1e-4;  // the paper's worn sensor (SensorOptions::Worn)
  LinearImage image = Smeared(scene, s);
  EXPECT_GT(MaxRelativeDifference(image, scene.truth), 0.05) << "the smear is visible";
  const VerticalSmearEstimate e = EstimateVerticalSmear(image, &scene.flat, scene.sky);
  const double exact = s / (1 + s * kHeight);  // the observed sum is (1 + s H) times the true one
  EXPECT_NEAR(e.per_column_sum, exact, 0.01 * exact);
  EXPECT_TRUE(e.significant);
  EXPECT_GT(e.column_pairs, 10);
  EXPECT_EQ(RemoveVerticalSmear(image, &scene.flat, e.per_column_sum), 0);
  EXPECT_LT(MaxRelativeDifference(image, scene.truth), 0.01 * s * kHeight * 10);
  // With the exact coefficient the removal is exact to float rounding.
  LinearImage again = Smeared(scene, s);
  RemoveVerticalSmear(again, &scene.flat, exact);
  EXPECT_LT(MaxRelativeDifference(again, scene.truth), 1e-5);
}

TEST(VerticalSmear, UnderOnePercentNoiseTheEstimateIsWithinItsStandardErrors) {
  const Scene scene = StreetScene(5);
  const double s = 1e-4, exact = s / (1 + s * kHeight);
  int within = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const VerticalSmearEstimate e = EstimateVerticalSmear(Smeared(scene, s, 0.01, seed), &scene.flat, scene.sky);
    EXPECT_TRUE(e.significant) << seed;
    within += std::abs(e.per_column_sum - exact) <= 3 * e.standard_error;
  }
  EXPECT_GE(within, 9);
}

TEST(VerticalSmear, ACleanSensorIsLeftAlone) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Scene scene = StreetScene(seed);
    const VerticalSmearEstimate e = EstimateVerticalSmear(Smeared(scene, 0.0, 0.01, seed), &scene.flat, scene.sky);
    EXPECT_FALSE(e.significant) << seed << ": " << e.per_column_sum << " +- " << e.standard_error;
  }
}

// Glare brightens whole columns near the sun: the sky and the column sums rise together, which a
// plain regression would read as smear (here 3 times the sky at the left edge, falling over 60
// columns). The high pass leaves it out.
TEST(VerticalSmear, TheSunsGlareAcrossColumnsIsNotTakenForSmear) {
  const Scene scene = StreetScene(7, 3.0);
  const VerticalSmearEstimate e = EstimateVerticalSmear(Smeared(scene, 0.0, 0.01), &scene.flat, scene.sky);
  EXPECT_FALSE(e.significant) << e.per_column_sum << " +- " << e.standard_error;
  const double s = 1e-4, exact = s / (1 + s * kHeight);
  const VerticalSmearEstimate worn = EstimateVerticalSmear(Smeared(scene, s, 0.01), &scene.flat, scene.sky);
  EXPECT_NEAR(worn.per_column_sum, exact, 4 * worn.standard_error);
}

// The sun in a column: clipped over its whole height, its true charge unknown. Its columns and
// their neighbours are left out; the rest still give the smear.
TEST(VerticalSmear, ClippedColumnsAreLeftOut) {
  const Scene scene = StreetScene(9);
  const double s = 1e-4, exact = s / (1 + s * kHeight);
  LinearImage image = Smeared(scene, s);
  for (int x = 150; x < 156; ++x) {
    for (int y = 0; y < kHeight; ++y) {
      const std::size_t p = image.PixelIndex(x, y);
      image.saturated[p] = kSaturatedR | kSaturatedG | kSaturatedB;
      for (int c = 0; c < 3; ++c) image.rgb[p * 3 + c] = 50.0f;  // the well's ceiling, not the sun
    }
  }
  const VerticalSmearEstimate e = EstimateVerticalSmear(image, &scene.flat, scene.sky);
  EXPECT_NEAR(e.per_column_sum, exact, 0.01 * exact);
}

// A noise-free sky curved across the columns over a flat dark ground (the horizon level): the
// rows that are sky in both columns share the sky's curvature with the sky step, so they are left
// out of the sums' step; there is nothing else to step the sums, hence no estimate.
TEST(VerticalSmear, ANoiseFreeCurvedSkyOverFlatGroundIsNotSmear) {
  Scene s;
  s.truth = LinearImage(kWidth, kHeight);
  s.flat = {kWidth, kHeight, std::vector<float>(std::size_t(kWidth) * kHeight * 3, 1.0f), "none"};
  s.sky.assign(std::size_t(kWidth) * kHeight, 0);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const double u = (x - kWidth / 2.0) / kWidth;
      const bool is_sky = y < kHeight / 2;
      const std::size_t p = s.truth.PixelIndex(x, y);
      for (int c = 0; c < 3; ++c) s.truth.rgb[p * 3 + c] = float(is_sky ? 1.0 + 2.0 * u * u + 0.5 * u * u * u : 0.01);
      s.sky[p] = is_sky;
    }
  }
  const VerticalSmearEstimate e = EstimateVerticalSmear(s.truth, &s.flat, s.sky);
  EXPECT_FALSE(e.significant) << e.per_column_sum << " +- " << e.standard_error;
  EXPECT_EQ(e.per_column_sum, 0.0);
}

TEST(VerticalSmear, BadInputIsRefusedWithItsSizes) {
  const Scene scene = StreetScene(1);
  LinearImage image = scene.truth;
  const std::vector<std::uint8_t> short_mask(10, 1);
  EXPECT_THROW(EstimateVerticalSmear(image, &scene.flat, short_mask), InputError);
  FlatField small{2, 2, std::vector<float>(12, 1.0f), "small"};
  EXPECT_THROW(EstimateVerticalSmear(image, &small, scene.sky), InputError);
  EXPECT_THROW(RemoveVerticalSmear(image, nullptr, -1e-4), InputError);
  EXPECT_THROW(RemoveVerticalSmear(image, nullptr, std::nan("")), InputError);
  // No sky: nothing to measure on, no estimate.
  const std::vector<std::uint8_t> no_sky(image.PixelCount(), 0);
  const VerticalSmearEstimate e = EstimateVerticalSmear(image, nullptr, no_sky);
  EXPECT_FALSE(e.significant);
  EXPECT_EQ(e.column_pairs, 0);
}

}  // namespace
}  // namespace skydome
