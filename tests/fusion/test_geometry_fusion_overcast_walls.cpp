// The colour's sky far below the segment's sky where the geometry lets the colour decide
// (FusionOptions::colour_sky_min_segment_share, docs/geometry_masks.md "Walls under an overcast
// deck"): a constructed overcast street whose radiances follow from closed forms.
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
  options.unknown_growth = false;  // its own test below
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

}  // namespace
}  // namespace skydome
