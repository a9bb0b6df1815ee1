// Mask measures of `skydome eval` on fabricated labels with counts worked out by hand
// (tests/fusion/evaluation_test_segment.hpp draws the 8 x 6 case).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fusion/evaluation_test_segment.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/evaluation_masks.hpp"

namespace skydome {
namespace {

using test::kSegH;
using test::kSegW;

// The true pose looks north, level, through a pinhole with cy = 2.5: rows 0-2 are above the
// horizon. Elevations here are stand-ins with that sign; row 5's corners have no ray.
std::vector<float> Elevations() {
  std::vector<float> e(kSegW * kSegH);
  for (int y = 0; y < kSegH; ++y) {
    for (int x = 0; x < kSegW; ++x) e[y * kSegW + x] = float(2.5 - y) * 10.0f;
  }
  e[5 * kSegW + 0] = e[5 * kSegW + 7] = std::numeric_limits<float>::quiet_NaN();
  return e;
}

std::vector<std::uint8_t> Overexposed() {
  std::vector<std::uint8_t> o(kSegW * kSegH, 0);
  for (const auto& p : test::kClippedPixels) o[p[1] * kSegW + p[0]] = 1;
  return o;
}

TEST(EvaluationMasks, LabelNamesAndContractSky) {
  EXPECT_EQ(TruthLabelName(0), "none");
  EXPECT_EQ(TruthLabelName(3), "sun");
  EXPECT_EQ(TruthLabelName(8), "other");
  const bool sky[9] = {false, true, true, true, false, false, false, false, false};
  for (int label = 0; label < 9; ++label) EXPECT_EQ(TruthLabelIsSky(label), sky[label]) << label;
  EXPECT_THROW(TruthLabelName(9), InputError);
  EXPECT_THROW(TruthLabelIsSky(-1), InputError);
}

TEST(EvaluationMasks, HandCountedImage) {
  const std::vector<std::uint8_t> truth(test::kTruthLabels.begin(), test::kTruthLabels.end());
  const std::vector<std::uint8_t> mask(test::kResultMask.begin(), test::kResultMask.end());
  const MaskCounts c = CountMaskAgreement(truth, mask, Elevations(), Overexposed());
  // Rows 3-5 (24 pixels, one of them clipped) are below the horizon or have no ray; of the 24
  // above, (0,0) and (6,1) are clipped: 22 counted. Truth sky among them: 6 in row 0 (x 1-6),
  // 6 in row 1 (x 0-5), 2 in row 2 (x 3, 4). Missed: (3,0) sky, (6,0) sun, (5,1) cloud. False:
  // (0,2), a window taken as blue sky.
  EXPECT_EQ(c.pixels, 48);
  EXPECT_EQ(c.below_horizon, 24);
  EXPECT_EQ(c.overexposed, 2);
  EXPECT_EQ(c.counted, 22);
  EXPECT_EQ(c.truth_sky, 14);
  EXPECT_EQ(c.truth_not_sky(), 8);
  EXPECT_EQ(c.missed_sky, 3);
  EXPECT_EQ(c.false_sky, 1);
  EXPECT_EQ(c.errors(), 4);
  // Confusion, [taken not sky, taken sky]: sky 9 counted (1 missed), cloud 4 (1 missed), sun 1
  // (missed), building 4 (one more clipped), window 1 (false), vegetation 2, other 1.
  const std::int64_t expected[9][2] = {{0, 0}, {1, 8}, {1, 3}, {1, 0}, {4, 0},
                                       {0, 1}, {2, 0}, {0, 0}, {1, 0}};
  for (int label = 0; label < 9; ++label) {
    EXPECT_EQ(c.confusion[label][0], expected[label][0]) << label;
    EXPECT_EQ(c.confusion[label][1], expected[label][1]) << label;
  }
  const MaskRates r = RatesOf(c);
  EXPECT_DOUBLE_EQ(*r.error_rate, 4.0 / 22);
  EXPECT_DOUBLE_EQ(*r.false_sky, 1.0 / 22);
  EXPECT_DOUBLE_EQ(*r.missed_sky, 3.0 / 22);
  EXPECT_DOUBLE_EQ(*r.false_sky_within_truth_not_sky, 1.0 / 8);
  EXPECT_DOUBLE_EQ(*r.missed_sky_within_truth_sky, 3.0 / 14);
}

TEST(EvaluationMasks, PoolingAddsCountsNotRates) {
  // Image a: 2 counted, 1 wrong (50 %); image b: 8 counted, none wrong. Pooled: 1 / 10, not the
  // mean of the rates (25 %).
  MaskCounts a = CountMaskAgreement(std::vector<std::uint8_t>{1, 1}, std::vector<std::uint8_t>{0, 2},
                                    std::vector<float>{5, 5}, std::vector<std::uint8_t>{0, 0});
  const MaskCounts b =
      CountMaskAgreement(std::vector<std::uint8_t>(8, 4), std::vector<std::uint8_t>(8, 0),
                         std::vector<float>(8, 5.0f), std::vector<std::uint8_t>(8, 0));
  EXPECT_DOUBLE_EQ(*RatesOf(a).error_rate, 0.5);
  a.Add(b);
  EXPECT_EQ(a.counted, 10);
  EXPECT_DOUBLE_EQ(*RatesOf(a).error_rate, 0.1);
  EXPECT_DOUBLE_EQ(*RatesOf(a).missed_sky_within_truth_sky, 0.5);
  EXPECT_DOUBLE_EQ(*RatesOf(a).false_sky_within_truth_not_sky, 0.0);
  EXPECT_EQ(a.confusion[4][0], 8);
}

TEST(EvaluationMasks, NothingCountedHasNoRates) {
  // All below the horizon (elevation exactly 0 is not above it) or overexposed.
  const MaskCounts c =
      CountMaskAgreement(std::vector<std::uint8_t>{1, 1}, std::vector<std::uint8_t>{2, 2},
                         std::vector<float>{0.0f, 3.0f}, std::vector<std::uint8_t>{0, 1});
  EXPECT_EQ(c.counted, 0);
  EXPECT_EQ(c.below_horizon, 1);
  EXPECT_EQ(c.overexposed, 1);
  const MaskRates r = RatesOf(c);
  EXPECT_FALSE(r.error_rate.has_value());
  EXPECT_FALSE(r.missed_sky_within_truth_sky.has_value());
}

TEST(EvaluationMasks, BadInputsThrow) {
  const std::vector<std::uint8_t> two{1, 1};
  const std::vector<float> e2{5, 5};
  EXPECT_THROW(CountMaskAgreement(two, std::vector<std::uint8_t>{1}, e2, two), InputError);
  EXPECT_THROW(CountMaskAgreement(two, two, std::vector<float>{5}, two), InputError);
  EXPECT_THROW(CountMaskAgreement(std::vector<std::uint8_t>{1, 9}, two, e2, two), InputError);
}

}  // namespace
}  // namespace skydome
