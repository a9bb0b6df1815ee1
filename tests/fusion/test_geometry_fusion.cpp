// The fusion table of issue 5 on hand-made labels: one pixel per case.
#include <gtest/gtest.h>

#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

struct Case {
  MaskLabel colour_label;
  MaskReason colour_reason;
  GeometryLabel geometry;
  MaskLabel want_label;
  MaskReason want_reason;
};

void ExpectFused(const std::vector<Case>& cases) {
  SkyMask colour;
  colour.width_px = static_cast<int>(cases.size());
  colour.height_px = 1;
  GeometryLabels geometry;
  geometry.width_px = colour.width_px;
  geometry.height_px = 1;
  for (const Case& c : cases) {
    colour.labels.push_back(static_cast<std::uint8_t>(c.colour_label));
    colour.reasons.push_back(static_cast<std::uint8_t>(c.colour_reason));
    geometry.labels.push_back(static_cast<std::uint8_t>(c.geometry));
  }
  FusionCounts counts;
  const SkyMask fused = FuseSkyMask(colour, geometry, &counts);
  std::size_t made_sky = 0, made_not_sky = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i) + ": geometry " + ToString(cases[i].geometry) + ", colour " +
                 ToString(cases[i].colour_label) + "/" + ToString(cases[i].colour_reason));
    EXPECT_EQ(fused.labels[i], static_cast<std::uint8_t>(cases[i].want_label));
    EXPECT_EQ(fused.reasons[i], static_cast<std::uint8_t>(cases[i].want_reason));
    const bool was = IsSky(cases[i].colour_label), is = IsSky(cases[i].want_label);
    made_sky += (!was && is) ? 1 : 0;
    made_not_sky += (was && !is) ? 1 : 0;
  }
  EXPECT_EQ(counts.made_sky, made_sky);
  EXPECT_EQ(counts.made_not_sky, made_not_sky);
  std::size_t total = 0;
  for (auto n : fused.label_counts) total += n;
  EXPECT_EQ(total, cases.size());
}

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

TEST(GeometryFusion, SolidIsNotSkyWhateverTheColourSays) {
  std::vector<Case> cases;
  for (G g : {G::kBuilding, G::kVegetation, G::kGround, G::kOther, G::kMargin}) {
    // In the safety margin the colour's sky is kept in the mask but out of the fit (the default
    // FusionOptions::margin_colour_sky_not_measured; test_geometry_fusion_margin_sky.cpp).
    const L sky_in_solid = g == G::kMargin ? L::kSkyNotMeasured : L::kNotSky;
    cases.push_back({L::kBlueSky, R::kNone, g, sky_in_solid, R::kGeometry});  // a bluish wall
    cases.push_back({L::kCloud, R::kNone, g, sky_in_solid, R::kGeometry});    // a window
    cases.push_back({L::kNotSky, R::kDark, g, L::kNotSky, R::kGeometry});
    cases.push_back({L::kNotSky, R::kOverexposed, g, L::kNotSky, R::kOverexposed});
  }
  ExpectFused(cases);
}

TEST(GeometryFusion, OpenSkyIsSkyEvenWhereEquationOneFails) {
  ExpectFused({
      {L::kNotSky, R::kDark, G::kOpenSky, L::kCloud, R::kNone},        // a dark cloud
      {L::kNotSky, R::kColour, G::kOpenSky, L::kCloud, R::kNone},      // bloom-reddened sky
      {L::kNotSky, R::kMorphology, G::kOpenSky, L::kCloud, R::kNone},  // a small sky patch
      {L::kBlueSky, R::kNone, G::kOpenSky, L::kBlueSky, R::kNone},     // the colour's label stays
      {L::kCloud, R::kNone, G::kOpenSky, L::kCloud, R::kNone},
  });
}

TEST(GeometryFusion, OpenSkyNeverTakesOverexposedPixels) {
  ExpectFused({
      {L::kNotSky, R::kOverexposed, G::kOpenSky, L::kNotSky, R::kOverexposed},
      // The bloom is sky but its values carry the spill: sky not measured, the reason kept.
      {L::kNotSky, R::kBloom, G::kOpenSky, L::kSkyNotMeasured, R::kBloom},
      {L::kNotSky, R::kBelowHorizon, G::kOpenSky, L::kNotSky, R::kBelowHorizon},
      {L::kNotSky, R::kNoRay, G::kOpenSky, L::kNotSky, R::kNoRay},
  });
}

TEST(GeometryFusion, BloomUnderOpenSkyIsSkyNotMeasuredMeasuredOrLeftByTheOption) {
  SkyMask colour;
  colour.width_px = 1;
  colour.height_px = 1;
  colour.labels = {0};
  colour.reasons = {static_cast<std::uint8_t>(R::kBloom)};
  GeometryLabels geometry;
  geometry.width_px = geometry.height_px = 1;
  geometry.labels = {static_cast<std::uint8_t>(G::kOpenSky)};
  FusionOptions o;
  FusionCounts counts;
  const SkyMask by_default = FuseSkyMask(colour, geometry, &counts, nullptr, o);
  EXPECT_EQ(by_default.labels[0], static_cast<std::uint8_t>(L::kSkyNotMeasured));
  EXPECT_EQ(by_default.reasons[0], static_cast<std::uint8_t>(R::kBloom));
  EXPECT_EQ(by_default.label_counts[static_cast<int>(L::kSkyNotMeasured)], 1u);
  EXPECT_EQ(by_default.SkyCount(), 0u);  // not measured sky
  EXPECT_EQ(counts.made_sky, 1u);
  EXPECT_EQ(counts.made_sky_not_measured, 1u);
  o.open_sky_bloom = FusionOptions::Bloom::kNotSky;
  EXPECT_EQ(FuseSkyMask(colour, geometry, nullptr, nullptr, o).labels[0], 0);
  o.open_sky_bloom = FusionOptions::Bloom::kSky;
  const SkyMask fused = FuseSkyMask(colour, geometry, nullptr, nullptr, o);
  EXPECT_EQ(fused.labels[0], static_cast<std::uint8_t>(L::kCloud));
  EXPECT_EQ(fused.reasons[0], static_cast<std::uint8_t>(R::kNone));
}

TEST(GeometryFusion, UnknownFoliageAndNotCastLeaveTheColourAsItIs) {
  std::vector<Case> cases;
  for (G g : {G::kUnknown, G::kFoliage, G::kNotCast}) {
    cases.push_back({L::kBlueSky, R::kNone, g, L::kBlueSky, R::kNone});
    cases.push_back({L::kCloud, R::kNone, g, L::kCloud, R::kNone});
    cases.push_back({L::kNotSky, R::kDark, g, L::kNotSky, R::kDark});
    cases.push_back({L::kNotSky, R::kColour, g, L::kNotSky, R::kColour});
  }
  ExpectFused(cases);
}

// n pixels of open sky, every one failing eq. 1 for `reason`, with the given radiances.
struct OpenSkyRow {
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance;
};

OpenSkyRow MakeOpenSkyRow(const std::vector<std::array<float, 3>>& rgb, R reason) {
  OpenSkyRow row;
  const int n = static_cast<int>(rgb.size());
  row.colour.width_px = row.geometry.width_px = n;
  row.colour.height_px = row.geometry.height_px = 1;
  row.colour.labels.assign(n, 0);
  row.colour.reasons.assign(n, static_cast<std::uint8_t>(reason));
  row.geometry.labels.assign(n, static_cast<std::uint8_t>(G::kOpenSky));
  row.radiance = LinearImage(n, 1);
  row.radiance.rgb.clear();
  for (const auto& p : rgb) row.radiance.rgb.insert(row.radiance.rgb.end(), p.begin(), p.end());
  return row;
}

TEST(GeometryFusion, OpenSkyLeavesStronglyColouredPixelsOut) {
  // Pixels failing eq. 1 under open sky: a yellow crane (chroma 0.9), a warm grey cloud (0.1),
  // one at the threshold ((1 - 0.6) / 1 = 0.4 passes), and a red one failing on darkness.
  for (R reason : {R::kColour, R::kDark, R::kBloom}) {
    SCOPED_TRACE(ToString(reason));
    OpenSkyRow row = MakeOpenSkyRow({{1.0f, 0.9f, 0.1f}, {1.0f, 0.95f, 0.9f}, {1.0f, 0.8f, 0.6f}, {0.5f, 0.0f, 0.0f}},
                                    reason);
    FusionOptions options;
    options.open_sky_min_relative_brightness = 0.0;
    options.open_sky_max_ratio = 1.0;  // the chroma rule alone
    options.open_sky_max_warmth = 1.0;
    options.open_sky_bloom = FusionOptions::Bloom::kSky;
    const SkyMask fused = FuseSkyMask(row.colour, row.geometry, nullptr, &row.radiance, options);
    EXPECT_EQ(fused.labels[0], 0);
    EXPECT_EQ(fused.reasons[0], static_cast<std::uint8_t>(reason));
    EXPECT_EQ(fused.labels[1], static_cast<std::uint8_t>(L::kCloud));
    EXPECT_EQ(fused.labels[2], static_cast<std::uint8_t>(L::kCloud));
    EXPECT_EQ(fused.labels[3], 0);
    // Without the radiance there is no plausibility test.
    EXPECT_EQ(FuseSkyMask(row.colour, row.geometry, nullptr, nullptr, options).labels[0],
              static_cast<std::uint8_t>(L::kCloud));
  }
  OpenSkyRow row = MakeOpenSkyRow({{1, 1, 1}}, R::kColour);
  LinearImage wrong(3, 1);
  EXPECT_THROW(FuseSkyMask(row.colour, row.geometry, nullptr, &wrong), InputError);
}

TEST(GeometryFusion, ABrightPixelFailingTheRatioIsOverturnedOnlyBelowTheRelaxedRatio) {
  // Bright enough for c_min, failed eq. 1's ratio: a grey cloud (ratio 0), a bluish-grey one
  // ((0.8 - 0.9) / (0.9 - 0.8) = -1), a warm lit wall ((1 - 0.7) / 0.3 = 1), a slightly warm one
  // ((0.9 - 0.85) / (0.9 - 0.85) = 1, chroma 0.06). Relaxed bar 0 (at most): the two clouds only.
  OpenSkyRow row = MakeOpenSkyRow({{0.9f, 0.9f, 0.9f}, {0.8f, 0.85f, 0.9f}, {1.0f, 0.8f, 0.7f}, {0.9f, 0.85f, 0.85f}},
                                  R::kColour);
  FusionOptions options;
  options.open_sky_min_relative_brightness = 0.0;
  options.open_sky_max_warmth = 1.0;  // the relaxed ratio alone
  options.open_sky_pale_ratio_failures = false;  // (on, the warmth bar would decide instead)
  const SkyMask fused = FuseSkyMask(row.colour, row.geometry, nullptr, &row.radiance, options);
  EXPECT_EQ(fused.labels[0], static_cast<std::uint8_t>(L::kCloud));
  EXPECT_EQ(fused.labels[1], static_cast<std::uint8_t>(L::kCloud));
  EXPECT_EQ(fused.labels[2], 0);
  EXPECT_EQ(fused.labels[3], 0);
  // The bar does not apply to failures on darkness (their ratio was never tested).
  OpenSkyRow dark = MakeOpenSkyRow({{1.0f, 0.8f, 0.7f}}, R::kDark);
  EXPECT_EQ(FuseSkyMask(dark.colour, dark.geometry, nullptr, &dark.radiance, options).labels[0],
            static_cast<std::uint8_t>(L::kCloud));
}

TEST(GeometryFusion, PaleSunlitCloudFailingTheRatioIsSkyWithTheSwitchWhereTheWarmthBarHolds) {
  // Bright, failed eq. 1's ratio: a pale sunlit cloud (1, 0.95, 0.86): ratio (1 - 0.86) / (1 -
  // 0.86) = +1, warmth 0.14; a sunlit wall (1, 0.8, 0.65): ratio +1, warmth 0.35; a grey cloud
  // (0.9, 0.9, 0.9): ratio 0, warmth 0. Default bars (ratio 0, warmth 0.15).
  OpenSkyRow row = MakeOpenSkyRow({{1.0f, 0.95f, 0.86f}, {1.0f, 0.8f, 0.65f}, {0.9f, 0.9f, 0.9f}}, R::kColour);
  FusionOptions options;
  options.open_sky_min_relative_brightness = 0.0;
  EXPECT_TRUE(options.open_sky_pale_ratio_failures);  // on by default since session 13
  options.open_sky_pale_ratio_failures = false;
  const SkyMask off = FuseSkyMask(row.colour, row.geometry, nullptr, &row.radiance, options);
  EXPECT_EQ(off.labels[0], 0);  // the ratio refuses it
  EXPECT_EQ(off.labels[1], 0);
  EXPECT_EQ(off.labels[2], static_cast<std::uint8_t>(L::kCloud));
  options.open_sky_pale_ratio_failures = true;
  const SkyMask on = FuseSkyMask(row.colour, row.geometry, nullptr, &row.radiance, options);
  EXPECT_EQ(on.labels[0], static_cast<std::uint8_t>(L::kCloud));
  EXPECT_EQ(on.reasons[0], static_cast<std::uint8_t>(R::kNone));
  EXPECT_EQ(on.labels[1], 0);  // the warmth bar refuses the wall
  EXPECT_EQ(on.labels[2], static_cast<std::uint8_t>(L::kCloud));
  // Open sky the city model alone vouches for keeps the ratio.
  row.geometry.open_sky_city_only = true;
  EXPECT_EQ(FuseSkyMask(row.colour, row.geometry, nullptr, &row.radiance, options).labels[0], 0);
}

TEST(GeometryFusion, OpenSkyOverturnsNoWarmPixel) {
  // (R - B) / max of: blue sky (0.5, 0.75, 1) -0.5, a grey cloud 0, a dark grey one with noise
  // (0.0625, 0.0615, 0.0605) 0.032, a sunlit wall (1, 0.875, 0.75) 0.25, a pixel at a bar of
  // 0.125 (1, 0.9375, 0.875) 0.125. Bar 0.125 (at most): all but the wall, whatever the reason;
  // the bloom becomes sky not measured.
  for (R reason : {R::kDark, R::kColour, R::kMorphology, R::kBloom}) {
    SCOPED_TRACE(ToString(reason));
    OpenSkyRow row = MakeOpenSkyRow({{0.5f, 0.75f, 1.0f}, {0.8f, 0.8f, 0.8f}, {0.0625f, 0.0615f, 0.0605f},
                                     {1.0f, 0.875f, 0.75f}, {1.0f, 0.9375f, 0.875f}},
                                    reason);
    FusionOptions options;
    options.open_sky_min_relative_brightness = 0.0;
    options.open_sky_max_ratio = 1.0;  // the warmth rule alone
    options.open_sky_max_warmth = 0.125;
    options.open_sky_pale_ratio_failures = false;  // the open sky's own bar (the deep one: test_geometry_fusion_warm_cloud.cpp)
    const SkyMask fused = FuseSkyMask(row.colour, row.geometry, nullptr, &row.radiance, options);
    const auto sky = static_cast<std::uint8_t>(reason == R::kBloom ? L::kSkyNotMeasured : L::kCloud);
    EXPECT_EQ(fused.labels[0], sky);
    EXPECT_EQ(fused.labels[1], sky);
    EXPECT_EQ(fused.labels[2], sky);
    EXPECT_EQ(fused.labels[3], 0);
    EXPECT_EQ(fused.reasons[3], static_cast<std::uint8_t>(reason));
    EXPECT_EQ(fused.labels[4], sky);
    options.open_sky_max_warmth = 0.1;  // a lower bar: the last one is too warm now
    EXPECT_EQ(FuseSkyMask(row.colour, row.geometry, nullptr, &row.radiance, options).labels[4], 0);
    options.open_sky_max_warmth = FusionOptions{}.open_sky_max_warmth;
    const SkyMask by_default = FuseSkyMask(row.colour, row.geometry, nullptr, &row.radiance, options);
    EXPECT_EQ(by_default.labels[3], 0);  // the default 0.15: the wall stays out, the rest is sky
    EXPECT_EQ(by_default.labels[4], sky);
  }
  // Read in white-balanced radiance: (0.6, 1, 0.7), -0.1 as stored, is (1.2, 1, 0.84), 0.3, for
  // gains (2, 1, 1.2) (chroma 0.4 and 0.3: that rule passes both).
  OpenSkyRow grey = MakeOpenSkyRow({{0.6f, 1.0f, 0.7f}}, R::kDark);
  FusionOptions options;
  options.open_sky_min_relative_brightness = 0.0;
  EXPECT_EQ(FuseSkyMask(grey.colour, grey.geometry, nullptr, &grey.radiance, options).labels[0],
            static_cast<std::uint8_t>(L::kCloud));
  options.white_balance = {2.0, 1.0, 1.2};
  EXPECT_EQ(FuseSkyMask(grey.colour, grey.geometry, nullptr, &grey.radiance, options).labels[0], 0);
  options.open_sky_max_warmth = 1.5;
  EXPECT_THROW(FuseSkyMask(grey.colour, grey.geometry, nullptr, &grey.radiance, options), InputError);
}

TEST(GeometryFusion, ChromaIsReadInWhiteBalancedRadiance) {
  // Relative radiance (0.5, 1, 0.4) is a grey wall for a camera with gains (2, 1, 2.5): chroma
  // 0.6 as stored, 0 balanced.
  OpenSkyRow row = MakeOpenSkyRow({{0.5f, 1.0f, 0.4f}}, R::kDark);
  FusionOptions options;
  options.open_sky_min_relative_brightness = 0.0;
  EXPECT_EQ(FuseSkyMask(row.colour, row.geometry, nullptr, &row.radiance, options).labels[0], 0);
  options.white_balance = {2.0, 1.0, 2.5};
  EXPECT_EQ(FuseSkyMask(row.colour, row.geometry, nullptr, &row.radiance, options).labels[0],
            static_cast<std::uint8_t>(L::kCloud));
}

TEST(GeometryFusion, OpenSkyMuchDarkerThanTheImagesOpenSkyIsNotTaken) {
  // Ten grey open-sky pixels of brightness 1..10: median (the 6th smallest) 6. With the share
  // 0.7 the bar is 4.2: brightness 5 and above are taken, 1 to 4 are not (a wall in shadow, glass
  // mirroring the sky at 0.35-0.6 of it); at 0.5 the bar is 3, exactly met by 3.
  std::vector<std::array<float, 3>> rgb;
  for (int k = 1; k <= 10; ++k) rgb.push_back({float(k), float(k), float(k)});
  OpenSkyRow row = MakeOpenSkyRow(rgb, R::kDark);
  FusionOptions options;
  options.open_sky_reference_min_pixels = 10;
  FusionCounts counts;
  const SkyMask fused = FuseSkyMask(row.colour, row.geometry, &counts, &row.radiance, options);
  for (int k = 1; k <= 10; ++k) EXPECT_EQ(IsSky(static_cast<L>(fused.labels[k - 1])), k >= 5) << k;
  EXPECT_EQ(counts.made_sky, 6u);
  FusionOptions half = options;
  half.open_sky_min_relative_brightness = 0.5;
  const SkyMask fused_half = FuseSkyMask(row.colour, row.geometry, nullptr, &row.radiance, half);
  for (int k = 1; k <= 10; ++k) EXPECT_EQ(IsSky(static_cast<L>(fused_half.labels[k - 1])), k >= 3) << k;
  // Overexposed pixels do not count in the reference: two more, bright, change nothing.
  rgb.push_back({100, 100, 100});
  rgb.push_back({100, 100, 100});
  OpenSkyRow with_sun = MakeOpenSkyRow(rgb, R::kDark);
  with_sun.colour.reasons[10] = with_sun.colour.reasons[11] = static_cast<std::uint8_t>(R::kOverexposed);
  const SkyMask fused2 = FuseSkyMask(with_sun.colour, with_sun.geometry, nullptr, &with_sun.radiance, options);
  for (int k = 1; k <= 10; ++k) EXPECT_EQ(IsSky(static_cast<L>(fused2.labels[k - 1])), k >= 5) << k;
  // Too few open-sky pixels for a reference: no brightness test.
  options.open_sky_reference_min_pixels = 11;
  EXPECT_EQ(FuseSkyMask(row.colour, row.geometry, nullptr, &row.radiance, options).SkyCount(), 10u);
  options.open_sky_min_relative_brightness = -1;
  EXPECT_THROW(FuseSkyMask(row.colour, row.geometry, nullptr, &row.radiance, options), InputError);
}

TEST(GeometryFusion, SizesMustAgree) {
  SkyMask colour;
  colour.width_px = 2;
  colour.height_px = 1;
  colour.labels = {0, 0};
  colour.reasons = {0, 0};
  GeometryLabels geometry;
  geometry.width_px = 1;
  geometry.height_px = 1;
  geometry.labels = {0};
  EXPECT_THROW(FuseSkyMask(colour, geometry), InputError);
}

}  // namespace
}  // namespace skydome
