// The colour's sky far below the segment's sky where the geometry lets the colour decide
// (FusionOptions::colour_sky_min_segment_share, docs/geometry_masks.md "Walls under an overcast
// deck"), and its texture test (colour_sky_max_spread, "Textured walls under an overcast deck"):
// a constructed overcast street whose radiances follow from closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "fusion/fusion_test_row.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

// A uniform overcast deck of radiance kSky. A vertical Lambertian wall of albedo rho sees the sky
// over half its hemisphere at most (the street's far side hides more): irradiance pi kSky / 2,
// radiance rho E / pi = rho kSky / 2. A 0.3-albedo wall: 0.15 kSky, under the 0.2 share.
constexpr float kSky = 1000.0f;
constexpr float kWall = 0.3f * kSky / 2.0f;
// The CIE overcast sky, L(theta) = Lz (1 + 2 cos theta) / 3, at the horizon: Lz / 3, with the
// segment's sky taken as Lz (above the median an upward camera sees, so the test is the harder).
constexpr float kHorizonDeck = kSky / 3.0f;

using Row = test::FusionRow;

// The second, cloud-accepting pass: the segment's sky is known.
FusionOptions OvercastPass(bool rule) {
  FusionOptions options;
  options.segment_sky_brightness = kSky;
  options.colour_sky_min_segment_share = rule;
  options.colour_sky_max_spread = 0.0;  // the texture test below
  options.unknown_growth = false;       // its own test below
  return options;
}

constexpr auto kNotSky = static_cast<std::uint8_t>(L::kNotSky);
constexpr auto kCloud = static_cast<std::uint8_t>(L::kCloud);

// x 0: a wall above its scanned top (unknown) that the cloud-accepting set calls cloud; 1: the
// deck at the horizon, unknown, cloud; 2: the wall in the margin; 3: the wall behind leaves
// (foliage); 4: a dim pixel under open sky (the geometry vouches: not this rule's).
Row Street() {
  Row r(5);
  r.Set(0, G::kUnknown, L::kCloud, R::kNone, kWall);
  r.Set(1, G::kUnknown, L::kCloud, R::kNone, kHorizonDeck);
  r.Set(2, G::kMargin, L::kCloud, R::kNone, kWall);
  r.Set(3, G::kFoliage, L::kCloud, R::kNone, kWall);
  r.Set(4, G::kOpenSky, L::kCloud, R::kNone, kWall);
  return r;
}

TEST(OvercastWalls, AWallLitByTheDeckIsNotSkyTheDeckAtTheHorizonIs) {
  ASSERT_LT(kWall, 0.2f * kSky);
  ASSERT_GT(kHorizonDeck, 0.2f * kSky);
  FusionCounts counts;
  const SkyMask fused = Street().Fuse(OvercastPass(true), &counts);
  EXPECT_EQ(fused.labels[0], kNotSky);
  EXPECT_EQ(fused.reasons[0], static_cast<std::uint8_t>(R::kDark));
  EXPECT_EQ(fused.labels[1], kCloud);
  EXPECT_EQ(fused.labels[2], kNotSky);  // not sky not measured: the wall is not sky at all
  EXPECT_EQ(fused.labels[3], kNotSky);
  EXPECT_EQ(fused.labels[4], kCloud);
  EXPECT_EQ(counts.colour_sky_below_segment, 3u);
  EXPECT_EQ(fused.label_counts[static_cast<int>(L::kNotSky)], 3u);
}

TEST(OvercastWalls, OffOrInTheClearRegimeTheColourDecides) {
  EXPECT_TRUE(FusionOptions{}.colour_sky_min_segment_share);
  EXPECT_TRUE(std::isnan(FusionOptions{}.segment_sky_brightness));  // the first pass
  const Row r = Street();
  FusionOptions clear = OvercastPass(true);
  clear.segment_sky_brightness = std::nan("");
  for (const FusionOptions& options : {OvercastPass(false), clear}) {
    FusionCounts counts;
    const SkyMask fused = r.Fuse(options, &counts);
    EXPECT_EQ(fused.labels[0], kCloud);
    EXPECT_EQ(fused.labels[1], kCloud);
    EXPECT_EQ(fused.labels[2], static_cast<std::uint8_t>(L::kSkyNotMeasured));
    EXPECT_EQ(fused.labels[3], kCloud);
    EXPECT_EQ(counts.colour_sky_below_segment, 0u);
  }
}

TEST(OvercastWalls, TheGrowthDoesNotTakeTheWallBack) {
  // Open sky as dim as the wall beside it (one step of 2 %, under the growth's bar): the wall is
  // refused and the growth does not take it; a second wall pixel beyond, the colour's failure,
  // neither. With the rule off the wall stays the colour's cloud.
  Row r(3);
  r.Set(0, G::kOpenSky, L::kCloud, R::kNone, kWall * 1.02f);
  r.Set(1, G::kUnknown, L::kCloud, R::kNone, kWall);
  r.Set(2, G::kUnknown, L::kNotSky, R::kDark, kWall);
  FusionOptions options = OvercastPass(true);
  options.unknown_growth = true;
  const SkyMask on = r.Fuse(options);
  EXPECT_EQ(on.labels[0], kCloud);
  EXPECT_EQ(on.labels[1], kNotSky);
  EXPECT_EQ(on.labels[2], kNotSky);
  options.colour_sky_min_segment_share = false;
  EXPECT_EQ(r.Fuse(options).labels[1], kCloud);
}

// FusionOptions::colour_sky_max_spread: a pale wall above its scanned top, as bright as the deck
// (over the 0.2 floor), but with its windows and balconies: 0.9 and 0.6 of the deck pixel by pixel.
// The deck is smooth: 1 % apart. x 0-2 the deck, 3-5 the wall, both unknown and cloud by colour;
// x 6 a dark window the colour refused; x 7 the deck beside it.
Row PaleWallBesideTheDeck() {
  Row r(8);
  const float deck[3] = {1.00f * kSky, 1.01f * kSky, 0.99f * kSky};
  const float wall[3] = {0.9f * kSky, 0.6f * kSky, 0.9f * kSky};
  for (int x = 0; x < 3; ++x) r.Set(x, G::kUnknown, L::kCloud, R::kNone, deck[x]);
  for (int x = 3; x < 6; ++x) r.Set(x, G::kUnknown, L::kCloud, R::kNone, wall[x - 3]);
  r.Set(6, G::kUnknown, L::kNotSky, R::kDark, 0.05f * kSky);
  r.Set(7, G::kUnknown, L::kCloud, R::kNone, kSky);
  return r;
}

TEST(OvercastWalls, ATexturedWallAsBrightAsTheDeckIsNotSky) {
  FusionOptions options = OvercastPass(true);
  options.colour_sky_max_spread = FusionOptions{}.colour_sky_max_spread;
  ASSERT_DOUBLE_EQ(options.colour_sky_max_spread, 0.15);
  FusionCounts counts;
  const SkyMask fused = PaleWallBesideTheDeck().Fuse(options, &counts);
  // The deck pixel beside the wall: spread (1.01 - 0.9) / 1.01 = 0.109 over its sky neighbours.
  for (int x : {0, 1, 2, 7}) EXPECT_EQ(fused.labels[x], kCloud) << x;
  // The wall: (0.99 - 0.6) / 0.99 = 0.39 at x 3, (0.9 - 0.6) / 0.9 = 0.33 at x 4 and 5.
  for (int x : {3, 4, 5}) {
    EXPECT_EQ(fused.labels[x], kNotSky) << x;
    EXPECT_EQ(fused.reasons[x], static_cast<std::uint8_t>(R::kDark)) << x;
  }
  // x 7 sits beside the dark window: judged by its sky neighbours (none), not by the window.
  EXPECT_EQ(counts.colour_sky_textured, 3u);
  EXPECT_EQ(counts.colour_sky_below_segment, 3u);
}

TEST(OvercastWalls, ADeckPixelBetweenDimWallsTheColourTookIsLostToo) {
  // The street of the first test with the texture test on: the deck at the horizon (x 1) has the
  // dim walls the colour called cloud on both sides, spread (1/3 - 0.15) / (1/3) = 0.55.
  FusionOptions options = OvercastPass(true);
  options.colour_sky_max_spread = 0.15;
  FusionCounts counts;
  const SkyMask fused = Street().Fuse(options, &counts);
  EXPECT_EQ(fused.labels[1], kNotSky);
  EXPECT_EQ(counts.colour_sky_textured, 1u);
  EXPECT_EQ(fused.labels[4], kCloud);  // open sky: the geometry's, not this rule's
}

TEST(OvercastWalls, TheSpreadTestIsOffAtZeroAndInTheClearRegime) {
  FusionOptions off = OvercastPass(true);
  off.colour_sky_max_spread = 0.0;
  FusionOptions clear = OvercastPass(true);
  clear.colour_sky_max_spread = 0.15;
  clear.segment_sky_brightness = std::nan("");
  for (const FusionOptions& options : {off, clear}) {
    FusionCounts counts;
    const SkyMask fused = PaleWallBesideTheDeck().Fuse(options, &counts);
    for (int x : {3, 4, 5}) EXPECT_EQ(fused.labels[x], kCloud) << x;
    EXPECT_EQ(counts.colour_sky_textured, 0u);
  }
}

}  // namespace
}  // namespace skydome
