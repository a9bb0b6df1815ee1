// Eq. 1 and eq. 2 against pixels worked by hand, with the standard HSV formulas written here
// independently of OpenCV (which the library uses).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "skydome/core/error.hpp"
#include "skydome/segmentation/colour_tests.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome {
namespace {

struct Hsv {
  double hue_deg, saturation;
};

// The textbook RGB -> HSV (Smith 1978): V = max, S = (max - min) / max, H by the max channel.
Hsv HandHsv(double r, double g, double b) {
  const double mx = std::max({r, g, b});
  const double mn = std::min({r, g, b});
  const double d = mx - mn;
  if (mx <= 0.0 || d <= 0.0) return {0.0, 0.0};
  double h = 0.0;
  if (mx == r) {
    h = 60.0 * std::fmod((g - b) / d + 6.0, 6.0);
  } else if (mx == g) {
    h = 60.0 * ((b - r) / d + 2.0);
  } else {
    h = 60.0 * ((r - g) / d + 4.0);
  }
  return {h, d / mx};
}

// sRGB (IEC 61966-2-1), written again here.
double HandSrgb(double x) { return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055; }

TEST(BlueSkyTest, PureBlueLinearPixelByHand) {
  // (0.2, 0.4, 0.9): max B, d = 0.7, H = 60 (4 + (0.2 - 0.4) / 0.7) = 222.857, S = 0.7 / 0.9.
  const std::array<float, 3> sky{0.2f, 0.4f, 0.9f};
  const HueSaturation linear = BlueSkyHueSaturation(sky, false);
  EXPECT_NEAR(linear.hue_deg, 60.0 * (4.0 - 0.2 / 0.7), 1e-3);
  EXPECT_NEAR(linear.saturation, 0.7 / 0.9, 1e-5);
  const Hsv hand = HandHsv(0.2, 0.4, 0.9);
  EXPECT_NEAR(linear.hue_deg, hand.hue_deg, 1e-3);

  // Display-encoded: divided by 0.9, then sRGB: (0.5087, 0.6971, 1.0) -> H 217.0, S 0.491.
  const Hsv encoded = HandHsv(HandSrgb(0.2 / 0.9), HandSrgb(0.4 / 0.9), 1.0);
  EXPECT_NEAR(encoded.hue_deg, 217.0, 0.1);
  EXPECT_NEAR(encoded.saturation, 0.491, 0.001);
  const HueSaturation display = BlueSkyHueSaturation(sky, true);
  EXPECT_NEAR(display.hue_deg, encoded.hue_deg, 1e-3);
  EXPECT_NEAR(display.saturation, encoded.saturation, 1e-5);

  EXPECT_TRUE(PassesBlueSkyTest(sky, BlueSkyOptions{}));
  BlueSkyOptions linear_options;
  linear_options.display_encoded = false;
  EXPECT_TRUE(PassesBlueSkyTest(sky, linear_options));
}

TEST(BlueSkyTest, ExposureDoesNotChangeTheDisplayEncodedTest) {
  const std::array<float, 3> dim{0.002f, 0.004f, 0.009f};
  const std::array<float, 3> bright{200.0f, 400.0f, 900.0f};
  const HueSaturation a = BlueSkyHueSaturation(dim, true);
  const HueSaturation b = BlueSkyHueSaturation(bright, true);
  EXPECT_NEAR(a.hue_deg, b.hue_deg, 1e-3);
  EXPECT_NEAR(a.saturation, b.saturation, 1e-5);
}

TEST(BlueSkyTest, RejectsWhiteGreenRedAndPaleSky) {
  const BlueSkyOptions options;
  EXPECT_FALSE(PassesBlueSkyTest({0.8f, 0.8f, 0.8f}, options));  // S = 0
  EXPECT_FALSE(PassesBlueSkyTest({0.0f, 0.0f, 0.0f}, options));  // black
  EXPECT_FALSE(PassesBlueSkyTest({0.1f, 0.5f, 0.1f}, options));  // H = 120
  EXPECT_FALSE(PassesBlueSkyTest({0.6f, 0.3f, 0.2f}, options));  // H = 15
  // Cyan: H = 180 by hand, below 190.
  EXPECT_NEAR(HandHsv(0.2, 0.9, 0.9).hue_deg, 180.0, 1e-9);
  EXPECT_FALSE(PassesBlueSkyTest({0.2f, 0.9f, 0.9f}, options));
  // Violet: R above G, H = 60 (4 + 0.3 / 0.7) = 265.7 by hand, above 240.
  EXPECT_FALSE(PassesBlueSkyTest({0.5f, 0.2f, 0.9f}, options));
  // Pale horizon sky (0.7, 0.8, 1.0): linear S = 0.3 passes, encoded S by hand is below 0.2.
  const Hsv pale = HandHsv(HandSrgb(0.7), HandSrgb(0.8), 1.0);
  EXPECT_LT(pale.saturation, 0.2);
  EXPECT_FALSE(PassesBlueSkyTest({0.7f, 0.8f, 1.0f}, options));
  BlueSkyOptions linear;
  linear.display_encoded = false;
  EXPECT_TRUE(PassesBlueSkyTest({0.7f, 0.8f, 1.0f}, linear));
}

TEST(BlueSkyTest, HueBoundsAreStrict) {
  // B max, R min: H = 240 - 60 (G - R) / (B - R). G - R = 5/6 d gives exactly 190.
  BlueSkyOptions options;
  options.display_encoded = false;
  EXPECT_NEAR(HandHsv(0.0, 0.75, 0.9).hue_deg, 190.0, 1e-9);
  EXPECT_FALSE(PassesBlueSkyTest({0.0f, 0.76f, 0.9f}, options));   // 189.3
  EXPECT_TRUE(PassesBlueSkyTest({0.0f, 0.74f, 0.9f}, options));    // 190.7
  EXPECT_FALSE(PassesBlueSkyTest({0.0f, 0.0f, 0.9f}, options));    // exactly 240
  EXPECT_TRUE(PassesBlueSkyTest({0.0f, 0.01f, 0.9f}, options));    // 239.3
}

TEST(SkyTest, RatioByHand) {
  const SkyColourOptions options;  // c_b 0.2
  const double c_min = 10.0;
  // Blue sky: (R - B) / (max - min) = (0.2 - 0.9) / 0.7 = -1.
  EXPECT_EQ(EvaluateSkyTest({0.2f, 0.4f, 0.9f}, {20, 40, 90}, c_min, 0.0, options),
            SkyTestResult::kSky);
  // Brick wall (0.6, 0.3, 0.2): (0.4) / 0.4 = 1 >= 0.2.
  EXPECT_EQ(EvaluateSkyTest({0.6f, 0.3f, 0.2f}, {60, 30, 20}, c_min, 0.0, options),
            SkyTestResult::kColour);
  // Green leaves (0.2, 0.5, 0.1): 0.1 / 0.4 = 0.25 >= 0.2.
  EXPECT_EQ(EvaluateSkyTest({0.2f, 0.5f, 0.1f}, {20, 50, 10}, c_min, 0.0, options),
            SkyTestResult::kColour);
  // Warm-white cloud (0.82, 0.8, 0.8): 0.02 / 0.02 = 1: rejected by the ratio (paper's choice).
  EXPECT_EQ(EvaluateSkyTest({0.82f, 0.8f, 0.8f}, {82, 80, 80}, c_min, 0.0, options),
            SkyTestResult::kColour);
  // (0.5, 0.6, 0.45): 0.05 / 0.15 = 0.333 fails c_b = 0.2, passes c_b = 0.4.
  SkyColourOptions loose;
  loose.c_b = 0.4;
  EXPECT_EQ(EvaluateSkyTest({0.5f, 0.6f, 0.45f}, {50, 60, 45}, c_min, 0.0, options),
            SkyTestResult::kColour);
  EXPECT_EQ(EvaluateSkyTest({0.5f, 0.6f, 0.45f}, {50, 60, 45}, c_min, 0.0, loose),
            SkyTestResult::kSky);
}

TEST(SkyTest, CMinIsStrictAndOnStoredValues) {
  const SkyColourOptions options;
  // max DN = 10 is not > c_min = 10, whatever the radiance.
  EXPECT_EQ(EvaluateSkyTest({200.f, 400.f, 900.f}, {2, 4, 10}, 10.0, 0.0, options),
            SkyTestResult::kDark);
  EXPECT_EQ(EvaluateSkyTest({0.002f, 0.004f, 0.009f}, {2, 4, 10.5f}, 10.0, 0.0, options),
            SkyTestResult::kSky);
}

TEST(SkyTest, GreyRule) {
  const SkyColourOptions options;
  // R = G = B: 0/0. Stated rule: grey passes the ratio, so bright grey is sky, dark grey is not.
  EXPECT_EQ(EvaluateSkyTest({0.5f, 0.5f, 0.5f}, {128, 128, 128}, 5.0, 0.0, options),
            SkyTestResult::kSky);
  EXPECT_EQ(EvaluateSkyTest({0.01f, 0.01f, 0.01f}, {3, 3, 3}, 5.0, 0.0, options),
            SkyTestResult::kDark);
  // Red above blue by less than the noise: grey, sky, though the ratio alone is 1.
  EXPECT_EQ(EvaluateSkyTest({0.501f, 0.5f, 0.5f}, {128, 128, 128}, 5.0, 0.002, options),
            SkyTestResult::kSky);
  EXPECT_EQ(EvaluateSkyTest({0.501f, 0.5f, 0.5f}, {128, 128, 128}, 5.0, 0.0005, options),
            SkyTestResult::kColour);
}

TEST(SkyTest, CMinScalesWithBitDepth) {
  EXPECT_DOUBLE_EQ(FullScaleDn(8, std::nullopt), 255.0);
  EXPECT_DOUBLE_EQ(FullScaleDn(12, std::nullopt), 4095.0);
  EXPECT_DOUBLE_EQ(FullScaleDn(16, std::nullopt), 65535.0);
  EXPECT_DOUBLE_EQ(FullScaleDn(12, 4000.0), 4000.0);
  EXPECT_DOUBLE_EQ(FullScaleDn(0, std::nullopt), 1.0);
  EXPECT_DOUBLE_EQ(FullScaleDn(32, std::nullopt), 1.0);
  SkyColourOptions options;
  options.c_min_fraction = 0.02;  // c_min = 2 % of full scale: 5.1 (8 bit), 81.9 (12 bit)
  const std::array<float, 3> blue{0.2f, 0.4f, 0.9f};
  const double c_min_8 = options.c_min_fraction * FullScaleDn(8, std::nullopt);
  const double c_min_12 = options.c_min_fraction * FullScaleDn(12, std::nullopt);
  EXPECT_NEAR(c_min_8, 5.1, 1e-12);
  EXPECT_NEAR(c_min_12, 81.9, 1e-12);
  // The same brightness (3.9 % of full scale) passes at both depths ...
  EXPECT_EQ(EvaluateSkyTest(blue, {4, 6, 10}, c_min_8, 0.0, options), SkyTestResult::kSky);
  EXPECT_EQ(EvaluateSkyTest(blue, {64, 96, 160}, c_min_12, 0.0, options), SkyTestResult::kSky);
  // ... while 60 DN, bright for 8 bits, is dark for 12.
  EXPECT_EQ(EvaluateSkyTest(blue, {20, 30, 60}, c_min_12, 0.0, options), SkyTestResult::kDark);
}

TEST(Options, OutOfRangeValuesNameTheField) {
  SkyColourOptions sky;
  sky.c_b = 1.5;
  try {
    sky.Check();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c_b"), std::string::npos);
  }
  sky = {};
  sky.c_min_fraction = std::nan("");
  EXPECT_THROW(sky.Check(), InputError);
  BlueSkyOptions blue;
  blue.hue_min_deg = 250.0;
  EXPECT_THROW(blue.Check(), InputError);
  blue = {};
  blue.saturation_min = -0.1;
  EXPECT_THROW(blue.Check(), InputError);
  EXPECT_NO_THROW(SkyColourOptions{}.Check());
  EXPECT_NO_THROW(BlueSkyOptions{}.Check());
  EXPECT_THROW(FullScaleDn(40, std::nullopt), InputError);
  EXPECT_THROW(FullScaleDn(12, -1.0), InputError);
  EXPECT_THROW(FullScaleDn(12, std::numeric_limits<double>::infinity()), InputError);
}

TEST(Srgb, KnownValues) {
  EXPECT_DOUBLE_EQ(SrgbEncode(0.0), 0.0);
  EXPECT_NEAR(SrgbEncode(1.0), 1.0, 1e-12);
  EXPECT_NEAR(SrgbEncode(0.18), 0.4614, 1e-4);  // middle grey
  EXPECT_NEAR(SrgbEncode(0.002), 0.02584, 1e-5);  // linear segment: 12.92 x
  EXPECT_DOUBLE_EQ(SrgbEncode(2.0), SrgbEncode(1.0));
}

}  // namespace
}  // namespace skydome
