// Thin dark lines in the sky (FusionOptions::thin_dark_lines, docs/geometry_masks.md "Thin dark
// lines in the sky, session 17"): constructed images whose answers follow from the rule's
// definition (a pixel darker than the brightest pixel within 2 px on both sides, along one of four
// directions, by 25 % of it), not from the code's output.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

/// A w x h image of open sky that the colour calls blue sky, its radiance a smooth grey ramp
/// falling 1 % a column from 1.0 (sky's gradient), and what Paint sets on top.
struct Scene {
  int w, h;
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance;
  Scene(int width, int height) : w(width), h(height), radiance(width, height) {
    colour.width_px = geometry.width_px = w;
    colour.height_px = geometry.height_px = h;
    colour.labels.assign(static_cast<std::size_t>(w) * h, static_cast<std::uint8_t>(L::kBlueSky));
    colour.reasons.assign(colour.labels.size(), static_cast<std::uint8_t>(R::kNone));
    geometry.labels.assign(colour.labels.size(), static_cast<std::uint8_t>(G::kOpenSky));
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) Grey(x, y, 1.0f - 0.01f * static_cast<float>(x));
    }
  }
  std::size_t I(int x, int y) const { return static_cast<std::size_t>(y) * w + x; }
  void Grey(int x, int y, float v) {
    for (int c = 0; c < 3; ++c) radiance.rgb[3 * I(x, y) + c] = v;
  }
  /// The colour refuses (x, y) for `reason`, and its radiance is `share` of the ramp there.
  void Refused(int x, int y, R reason, float share) {
    colour.labels[I(x, y)] = static_cast<std::uint8_t>(L::kNotSky);
    colour.reasons[I(x, y)] = static_cast<std::uint8_t>(reason);
    Grey(x, y, share * (1.0f - 0.01f * static_cast<float>(x)));
  }
  SkyMask Fuse(bool thin_dark, FusionCounts* counts = nullptr) const {
    FusionOptions options;
    options.thin_dark_lines = thin_dark;
    options.open_sky_min_relative_brightness = 0.0;  // the overturn takes any grey pixel
    return FuseSkyMask(colour, geometry, counts, &radiance, options);
  }
};

bool Sky(const SkyMask& m, std::size_t i) { return IsSky(static_cast<MaskLabel>(m.labels[i])); }

TEST(ThinDarkLines, AOnePixelCableTheColourRefusedStaysOut) {
  // A diagonal cable 1 px wide at half the sky's brightness, refused as bloom (it crosses a
  // clip's ring): open sky overturns it without the rule; with it, each cable pixel is darker
  // than its diagonal neighbours' side by 50 % > 25 %, and goes back to the colour's verdict.
  Scene s(30, 30);
  for (int k = 3; k < 27; ++k) s.Refused(k, k, R::kBloom, 0.5f);
  const SkyMask off = s.Fuse(false);
  FusionCounts counts;
  const SkyMask on = s.Fuse(true, &counts);
  for (int k = 3; k < 27; ++k) {
    EXPECT_TRUE(Sky(off, s.I(k, k))) << k;
    EXPECT_FALSE(Sky(on, s.I(k, k))) << k;
    EXPECT_EQ(on.reasons[s.I(k, k)], static_cast<std::uint8_t>(R::kBloom)) << k;
  }
  EXPECT_EQ(counts.thin_dark_reverted, 24u);
  // Nothing else moves: the sky beside the cable is the colour's.
  for (std::size_t i = 0; i < on.labels.size(); ++i) {
    if (s.colour.labels[i] != static_cast<std::uint8_t>(L::kNotSky)) EXPECT_EQ(on.labels[i], off.labels[i]) << i;
  }
  EXPECT_FALSE(FusionOptions{}.thin_dark_lines);
}

TEST(ThinDarkLines, TwoPixelsWideWholeThreeItsMiddleFourNone) {
  // Vertical dark bands (refused as dark, at 0.5 of the sky) of width 2, 3 and 4 px in rows of
  // their own columns: each side is read 1-2 px out, so a pixel is on a line where both sides
  // reach past the band within 2 px: widths 1-2 wholly, the middle pixel of 3, none of 4 (a
  // dark cloud's band, not a thing).
  Scene s(40, 10);
  const int starts[3] = {5, 15, 26};
  const int widths[3] = {2, 3, 4};
  for (int b = 0; b < 3; ++b) {
    for (int y = 0; y < 10; ++y) {
      for (int x = starts[b]; x < starts[b] + widths[b]; ++x) s.Refused(x, y, R::kDark, 0.5f);
    }
  }
  const SkyMask on = s.Fuse(true);
  const int y = 5;
  EXPECT_FALSE(Sky(on, s.I(5, y)));
  EXPECT_FALSE(Sky(on, s.I(6, y)));
  EXPECT_TRUE(Sky(on, s.I(15, y)));
  EXPECT_FALSE(Sky(on, s.I(16, y)));
  EXPECT_TRUE(Sky(on, s.I(17, y)));
  for (int x = 26; x < 30; ++x) EXPECT_TRUE(Sky(on, s.I(x, y))) << x;
}

TEST(ThinDarkLines, ContrastBelowTheBarStepsAndRampsAreSky) {
  // A 1 px line at 0.8 of the sky (20 % darker: under the 25 % bar), a step to a region at 0.5
  // (a cloud's edge: one side is as dark as the pixel), and a ramp falling 5 % of the clip's level a pixel to the border (the
  // bloom's falloff from a clip: the darker side is the next pixel down the ramp) are all sky.
  Scene s(40, 10);
  for (int y = 0; y < 10; ++y) s.Refused(5, y, R::kDark, 0.8f);
  for (int y = 0; y < 10; ++y) {
    for (int x = 12; x < 20; ++x) s.Refused(x, y, R::kDark, 0.5f);
  }
  for (int y = 0; y < 10; ++y) {
    for (int x = 25; x < 40; ++x) {
      s.Refused(x, y, R::kBloom, 1.0f);
      s.Grey(x, y, 1.0f - 0.05f * static_cast<float>(x - 25));
    }
  }
  const SkyMask on = s.Fuse(true);
  for (std::size_t i = 0; i < on.labels.size(); ++i) {
    const int x = static_cast<int>(i % 40);
    if (x >= 2 && x <= 37) EXPECT_TRUE(Sky(on, i)) << x << "," << i / 40;
  }
}

TEST(ThinDarkLines, TheColoursOwnSkyAndSolidsAreLeftAlone) {
  // The rule takes back only sky the fusion made against the colour: a line the colour itself
  // calls sky stays sky (the colour's verdict), and a line under a solid stays not sky with the
  // geometry's reason.
  Scene s(20, 10);
  for (int y = 0; y < 10; ++y) {
    s.Grey(5, y, 0.4f);                   // the colour's sky
    s.Refused(12, y, R::kDark, 0.4f);     // a solid
    s.geometry.labels[s.I(12, y)] = static_cast<std::uint8_t>(G::kOther);
  }
  const SkyMask on = s.Fuse(true);
  for (int y = 0; y < 10; ++y) {
    EXPECT_EQ(on.labels[s.I(5, y)], static_cast<std::uint8_t>(L::kBlueSky));
    EXPECT_EQ(on.labels[s.I(12, y)], static_cast<std::uint8_t>(L::kNotSky));
    EXPECT_EQ(on.reasons[s.I(12, y)], static_cast<std::uint8_t>(R::kGeometry));
  }
}

TEST(ThinDarkLines, TheColoursSkyOnALineOnlyWithItsSwitch) {
  // thin_dark_colour_sky (off by default): the colour's own sky on a line, under open sky, is
  // not sky, reason morphology (a shape the colour tests do not see); beside it nothing moves.
  Scene s(20, 10);
  for (int y = 0; y < 10; ++y) s.Grey(5, y, 0.4f);
  FusionOptions options;
  options.thin_dark_lines = true;
  EXPECT_FALSE(options.thin_dark_colour_sky);
  options.thin_dark_colour_sky = true;
  FusionCounts counts;
  const SkyMask on = FuseSkyMask(s.colour, s.geometry, &counts, &s.radiance, options);
  for (int y = 0; y < 10; ++y) {
    EXPECT_EQ(on.labels[s.I(5, y)], static_cast<std::uint8_t>(L::kNotSky)) << y;
    EXPECT_EQ(on.reasons[s.I(5, y)], static_cast<std::uint8_t>(R::kMorphology)) << y;
    EXPECT_EQ(on.labels[s.I(8, y)], static_cast<std::uint8_t>(L::kBlueSky)) << y;
  }
  EXPECT_EQ(counts.thin_dark_colour_sky, 10u);
  EXPECT_EQ(counts.thin_dark_reverted, 0u);
}

TEST(ThinDarkLines, OptionsOutOfRangeAreRefused) {
  FusionOptions options;
  options.thin_dark_min_contrast = 0.0;
  EXPECT_THROW(options.Check(), InputError);
  options.thin_dark_min_contrast = 0.25;
  options.thin_dark_max_half_width_px = 0;
  EXPECT_THROW(options.Check(), InputError);
}

}  // namespace
}  // namespace skydome
