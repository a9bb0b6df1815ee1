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
    cases.push_back({L::kBlueSky, R::kNone, g, L::kNotSky, R::kGeometry});   // a bluish wall
    cases.push_back({L::kCloud, R::kNone, g, L::kNotSky, R::kGeometry});     // a window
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

TEST(GeometryFusion, OpenSkyNeverTakesOverexposedOrBloomPixels) {
  ExpectFused({
      {L::kNotSky, R::kOverexposed, G::kOpenSky, L::kNotSky, R::kOverexposed},
      {L::kNotSky, R::kBloom, G::kOpenSky, L::kNotSky, R::kBloom},
      {L::kNotSky, R::kBelowHorizon, G::kOpenSky, L::kNotSky, R::kBelowHorizon},
      {L::kNotSky, R::kNoRay, G::kOpenSky, L::kNotSky, R::kNoRay},
  });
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

TEST(GeometryFusion, OpenSkyLeavesStronglyColouredPixelsOut) {
  // Three pixels failing eq. 1 on the ratio under open sky: a yellow crane (chroma 0.9), a warm
  // grey cloud (chroma 0.1), and one at the threshold; a fourth fails on darkness with chroma 1.
  SkyMask colour;
  colour.width_px = 4;
  colour.height_px = 1;
  colour.labels = {0, 0, 0, 0};
  colour.reasons = {static_cast<std::uint8_t>(R::kColour), static_cast<std::uint8_t>(R::kColour),
                    static_cast<std::uint8_t>(R::kColour), static_cast<std::uint8_t>(R::kDark)};
  GeometryLabels geometry;
  geometry.width_px = 4;
  geometry.height_px = 1;
  geometry.labels.assign(4, static_cast<std::uint8_t>(G::kOpenSky));
  LinearImage radiance(4, 1);
  radiance.rgb = {1.0f, 0.9f, 0.1f, 1.0f, 0.95f, 0.9f, 1.0f, 0.8f, 0.6f, 0.01f, 0.0f, 0.0f};
  FusionOptions options;  // chroma threshold 0.4: (1 - 0.6) / 1 = 0.4 is at it, so it passes
  const SkyMask fused = FuseSkyMask(colour, geometry, nullptr, &radiance, options);
  EXPECT_EQ(fused.labels[0], 0);
  EXPECT_EQ(fused.reasons[0], static_cast<std::uint8_t>(R::kColour));
  EXPECT_EQ(fused.labels[1], static_cast<std::uint8_t>(L::kCloud));
  EXPECT_EQ(fused.labels[2], static_cast<std::uint8_t>(L::kCloud));
  EXPECT_EQ(fused.labels[3], static_cast<std::uint8_t>(L::kCloud));
  // Without the radiance there is no chroma rule.
  EXPECT_EQ(FuseSkyMask(colour, geometry).labels[0], static_cast<std::uint8_t>(L::kCloud));
  LinearImage wrong(3, 1);
  EXPECT_THROW(FuseSkyMask(colour, geometry, nullptr, &wrong), InputError);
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
