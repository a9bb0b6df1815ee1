// The colour's sky in the safety margin (FusionOptions::margin_colour_sky_not_measured,
// docs/geometry_masks.md "The colour's sky in the margin"): constructed labels with known answers.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "fusion/fusion_test_row.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

using Row = test::FusionRow;

FusionOptions MarginSky(bool on) {
  FusionOptions options;
  options.margin_colour_sky_not_measured = on;
  return options;
}

TEST(MarginColourSky, TheColoursSkyInTheMarginIsSkyNotMeasured) {
  // x 0: margin the colour calls cloud; 1: margin it calls blue sky; 2: margin it calls dark;
  // 3: a building it calls sky (a solid, not a margin); 4: open sky, the colour's sky.
  Row r(5);
  r.Set(0, G::kMargin, L::kCloud, R::kNone);
  r.Set(1, G::kMargin, L::kBlueSky, R::kNone);
  r.Set(2, G::kMargin, L::kNotSky, R::kDark);
  r.Set(3, G::kBuilding, L::kBlueSky, R::kNone);
  r.Set(4, G::kOpenSky, L::kBlueSky, R::kNone);
  FusionCounts counts;
  const SkyMask on = r.Fuse(MarginSky(true), &counts);
  const auto not_measured = static_cast<std::uint8_t>(L::kSkyNotMeasured);
  const auto not_sky = static_cast<std::uint8_t>(L::kNotSky);
  EXPECT_EQ(on.labels[0], not_measured);
  EXPECT_EQ(on.labels[1], not_measured);
  EXPECT_EQ(on.reasons[0], static_cast<std::uint8_t>(R::kGeometry));
  EXPECT_EQ(on.labels[2], not_sky);  // the colour's failures stay out: the margin is no seed
  EXPECT_EQ(on.labels[3], not_sky);
  EXPECT_EQ(on.labels[4], static_cast<std::uint8_t>(L::kBlueSky));
  EXPECT_EQ(counts.margin_sky_not_measured, 2u);
  EXPECT_EQ(on.label_counts[static_cast<int>(L::kSkyNotMeasured)], 2u);
  // On by default; off, the margin is not sky, whatever the colour says.
  EXPECT_TRUE(FusionOptions{}.margin_colour_sky_not_measured);
  const SkyMask off = r.Fuse(MarginSky(false));
  for (int x = 0; x < 4; ++x) EXPECT_EQ(off.labels[x], not_sky) << x;
  EXPECT_EQ(off.reasons[0], static_cast<std::uint8_t>(R::kGeometry));
}

TEST(MarginColourSky, WithACityModelAloneByItsOwnSwitch) {
  // The city model's margin follows edges it knows: its blue sky is sky not measured as with
  // lidar (session 16), unless CityOnly::margin_colour_sky is off; its cloud (a pale wall passes
  // eq. 1) and the colour's failures stay out.
  Row r(4);
  r.Set(0, G::kMargin, L::kBlueSky, R::kNone);
  r.Set(1, G::kOpenSky, L::kCloud, R::kNone);
  r.Set(2, G::kMargin, L::kNotSky, R::kBloom);
  r.Set(3, G::kMargin, L::kCloud, R::kNone);
  r.geometry.open_sky_city_only = true;
  FusionOptions options = MarginSky(true);
  options.city_only.vote_min_share = 0.0;
  EXPECT_TRUE(options.city_only.margin_colour_sky);
  const SkyMask on = r.Fuse(options);
  EXPECT_EQ(on.labels[0], static_cast<std::uint8_t>(L::kSkyNotMeasured));
  EXPECT_EQ(on.reasons[0], static_cast<std::uint8_t>(R::kGeometry));
  EXPECT_EQ(on.labels[2], static_cast<std::uint8_t>(L::kNotSky));
  EXPECT_EQ(on.labels[3], static_cast<std::uint8_t>(L::kNotSky));
  options.city_only.margin_colour_sky = false;
  EXPECT_EQ(r.Fuse(options).labels[0], static_cast<std::uint8_t>(L::kNotSky));
  // The general switch off turns it off with the city model alone too.
  options.city_only.margin_colour_sky = true;
  options.margin_colour_sky_not_measured = false;
  EXPECT_EQ(r.Fuse(options).labels[0], static_cast<std::uint8_t>(L::kNotSky));
}

TEST(MarginColourSky, TheMarginsSkySeedsNoGrowth) {
  // Margin (colour sky), then unknown bloom and dark sky joined only through it: neither growth
  // pass takes them; beside open sky the same bloom pixel is taken (the control).
  Row r(5);
  r.Set(0, G::kMargin, L::kCloud, R::kNone);
  r.Set(1, G::kUnknown, L::kNotSky, R::kBloom);
  r.Set(2, G::kBuilding, L::kNotSky, R::kDark);
  r.Set(3, G::kUnknown, L::kNotSky, R::kBloom);
  r.Set(4, G::kOpenSky, L::kCloud, R::kNone);
  FusionOptions options = MarginSky(true);
  options.unknown_growth_bloom = true;
  const SkyMask fused = r.Fuse(options);
  EXPECT_EQ(fused.labels[0], static_cast<std::uint8_t>(L::kSkyNotMeasured));
  EXPECT_EQ(fused.labels[1], static_cast<std::uint8_t>(L::kNotSky));
  EXPECT_EQ(fused.labels[3], static_cast<std::uint8_t>(L::kSkyNotMeasured));
}

}  // namespace
}  // namespace skydome
