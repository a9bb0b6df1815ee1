// The sky regimes (docs/colour_masks.md, "Sky regimes") on pixels and counts made by hand: the
// neutral rule of eq. 1, the overcast set against the clear set on a warm cloud, a sunlit wall
// and a dim wall, and the switch on the blue-sky share.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "skydome/core/error.hpp"
#include "skydome/segmentation/sky_regime.hpp"

namespace skydome {
namespace {

// A pixel of white-balanced radiance `colour` scaled so its brightest channel is `brightness` of
// full scale 1, the stored values equal to the radiance (scale 1), no grey tolerance.
SkyTestResult EqOne(std::array<float, 3> colour, double brightness, const SkyColourOptions& o) {
  const float top = std::max({colour[0], colour[1], colour[2]});
  for (float& c : colour) c = static_cast<float>(c / top * brightness);
  return EvaluateSkyTest(colour, colour, o.c_min_fraction, o.grey_noise_fraction, o);
}

TEST(NeutralRule, PaleWarmPixelPassesWhateverItsRatio) {
  SkyColourOptions o;
  o.c_b = -0.9;
  o.c_min_fraction = 0.1;
  // (1, 0.95, 0.86): ratio (R - B) / (max - min) = +1, saturation 0.14.
  const std::array<float, 3> cloud{1.0f, 0.95f, 0.86f};
  o.neutral_saturation_max = 0.0;
  EXPECT_EQ(EqOne(cloud, 0.5, o), SkyTestResult::kColour);
  o.neutral_saturation_max = 0.15;
  EXPECT_EQ(EqOne(cloud, 0.5, o), SkyTestResult::kSky);
  o.neutral_saturation_max = 0.13;
  EXPECT_EQ(EqOne(cloud, 0.5, o), SkyTestResult::kColour);
  // c_min is tested first: a dark pale pixel stays dark.
  o.neutral_saturation_max = 0.15;
  EXPECT_EQ(EqOne(cloud, 0.05, o), SkyTestResult::kDark);
  // Saturation is relative: the same colour at any brightness above c_min.
  EXPECT_EQ(EqOne(cloud, 0.99, o), SkyTestResult::kSky);
  EXPECT_EQ(EqOne(cloud, 0.11, o), SkyTestResult::kSky);
}

TEST(NeutralRule, OutOfRangeIsAnError) {
  SkyColourOptions o;
  o.neutral_saturation_max = 1.0;
  EXPECT_THROW(o.Check(), InputError);
  o.neutral_saturation_max = -0.1;
  EXPECT_THROW(o.Check(), InputError);
}

TEST(SkyRegime, OvercastSetTakesTheCloudTheClearSetRejects) {
  const SkyRegimeOptions r;
  const SkyColourOptions& clear = ColourOptionsFor(SkyRegime::kClear, r);
  const SkyColourOptions& overcast = ColourOptionsFor(SkyRegime::kOvercast, r);
  ASSERT_GT(overcast.neutral_saturation_max, 0.14);  // the synthetic deck's saturation
  ASSERT_EQ(clear.neutral_saturation_max, 0.0);
  // The synthetic overcast deck, white-balanced, bright enough for both c_min.
  const std::array<float, 3> deck{1.0f, 0.95f, 0.86f};
  const double bright = std::max(clear.c_min_fraction, overcast.c_min_fraction) + 0.05;
  EXPECT_EQ(EqOne(deck, bright, clear), SkyTestResult::kColour);
  EXPECT_EQ(EqOne(deck, bright, overcast), SkyTestResult::kSky);
  // A sunlit ochre wall (saturation 0.4) is rejected by both sets.
  const std::array<float, 3> wall{1.0f, 0.8f, 0.6f};
  EXPECT_EQ(EqOne(wall, bright, clear), SkyTestResult::kColour);
  EXPECT_EQ(EqOne(wall, bright, overcast), SkyTestResult::kColour);
  // Blue sky passes both.
  const std::array<float, 3> blue{0.52f, 0.69f, 1.0f};
  EXPECT_EQ(EqOne(blue, bright, clear), SkyTestResult::kSky);
  EXPECT_EQ(EqOne(blue, bright, overcast), SkyTestResult::kSky);
  // A pale pixel below the overcast c_min is dark.
  EXPECT_EQ(EqOne(deck, 0.5 * overcast.c_min_fraction, overcast), SkyTestResult::kDark);
}

TEST(SkyRegime, TheSwitchIsOnTheBlueSkyShare) {
  SkyRegimeOptions r;
  r.overcast_below_blue_share = 0.01;
  EXPECT_EQ(ChooseSkyRegime({0, 1000}, r), SkyRegime::kOvercast);
  EXPECT_EQ(ChooseSkyRegime({9, 1000}, r), SkyRegime::kOvercast);
  EXPECT_EQ(ChooseSkyRegime({10, 1000}, r), SkyRegime::kClear);  // at the switch: clear
  EXPECT_EQ(ChooseSkyRegime({500, 1000}, r), SkyRegime::kClear);
  // Nothing lit: no sign of blue sky, so overcast.
  EXPECT_EQ(ChooseSkyRegime({0, 0}, r), SkyRegime::kOvercast);
  EXPECT_DOUBLE_EQ((BlueSkyCount{25, 1000}).Share(), 0.025);
  EXPECT_EQ(ToString(SkyRegime::kClear), "clear");
  EXPECT_EQ(ToString(SkyRegime::kOvercast), "overcast");
}

TEST(SkyRegime, BadCountsAndOptionsThrow) {
  EXPECT_THROW(ChooseSkyRegime({-1, 10}), InputError);
  EXPECT_THROW(ChooseSkyRegime({11, 10}), InputError);
  SkyRegimeOptions r;
  r.overcast_below_blue_share = 1.5;
  EXPECT_THROW(ChooseSkyRegime({0, 10}, r), InputError);
  r.overcast_below_blue_share = 0.01;
  r.overcast.c_min_fraction = 2.0;
  EXPECT_THROW(ChooseSkyRegime({0, 10}, r), InputError);
}

}  // namespace
}  // namespace skydome
