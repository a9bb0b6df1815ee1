// Sky grown from the geometry's open sky into the unknown (FusionOptions::unknown_growth,
// docs/geometry_masks.md "Sky grown into the unknown"): constructed images with known answers,
// and the reachable set checked against OpenCV's connected components.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <random>
#include <vector>

#include "../../fusion/src/sky_growth.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

// A W x H image, every pixel failing eq. 1 as dark, grey radiance `level` per pixel.
struct Scene {
  int w, h;
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance;

  Scene(int width, int height) : w(width), h(height), radiance(width, height) {
    colour.width_px = geometry.width_px = w;
    colour.height_px = geometry.height_px = h;
    colour.labels.assign(w * h, static_cast<std::uint8_t>(L::kNotSky));
    colour.reasons.assign(w * h, static_cast<std::uint8_t>(R::kDark));
    geometry.labels.assign(w * h, static_cast<std::uint8_t>(G::kUnknown));
    radiance.rgb.assign(3 * w * h, 0.5f);
  }
  std::size_t At(int x, int y) const { return static_cast<std::size_t>(y) * w + x; }
  void Set(int x, int y, G g, float level) {
    geometry.labels[At(x, y)] = static_cast<std::uint8_t>(g);
    for (int c = 0; c < 3; ++c) radiance.rgb[3 * At(x, y) + c] = level;
  }
  SkyMask Fuse(const FusionOptions& options = {}) const {
    return FuseSkyMask(colour, geometry, nullptr, &radiance, options);
  }
};

bool IsSkyAt(const SkyMask& m, std::size_t i) { return IsSky(static_cast<L>(m.labels[i])); }

TEST(SkyGrowth, UnknownSkyJoinedSmoothlyToOpenSkyIsSky) {
  // Rows 0-3 open sky at 1.0; rows 4-9 unknown, the sky's gradient falling 2 % a row (each
  // step below the 5 % bar, and the lowest at 0.89 of the sky, above the 0.7 brightness test).
  Scene s(8, 10);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 8; ++x) s.Set(x, y, y < 4 ? G::kOpenSky : G::kUnknown, y < 4 ? 1.0f : 1.0f - 0.02f * (y - 3));
  }
  FusionCounts counts;
  const SkyMask fused = FuseSkyMask(s.colour, s.geometry, &counts, &s.radiance, FusionOptions{});
  for (std::size_t i = 0; i < fused.labels.size(); ++i) {
    EXPECT_EQ(fused.labels[i], static_cast<std::uint8_t>(L::kCloud)) << i;
  }
  EXPECT_EQ(counts.grown_into_unknown, 8u * 6u);
  EXPECT_EQ(counts.made_sky, 8u * 10u);
  FusionOptions off;
  off.unknown_growth = false;
  const SkyMask colour_alone = s.Fuse(off);
  for (int y = 4; y < 10; ++y) EXPECT_FALSE(IsSkyAt(colour_alone, s.At(0, y)));
}

TEST(SkyGrowth, AnEdgeStopsTheGrowthWhereTheColourAlonePasses) {
  // The unknown below the open sky is a roof at 0.8 of the sky: plausible by its colour (grey,
  // above 0.7 of the sky) but 20 % darker in one step, more than the 5 % bar. A ramp of the same
  // depth in 2 % steps (row 4 to 13) is taken: the bar tells an edge from a gradient, not a level.
  Scene s(6, 12);
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 6; ++x) s.Set(x, y, y < 4 ? G::kOpenSky : G::kUnknown, y < 4 ? 1.0f : 0.8f);
  }
  const SkyMask edge = s.Fuse();
  for (int y = 4; y < 12; ++y) {
    for (int x = 0; x < 6; ++x) EXPECT_FALSE(IsSkyAt(edge, s.At(x, y))) << x << "," << y;
  }
  FusionOptions any_step;
  any_step.unknown_growth_max_step = 0.0;
  EXPECT_TRUE(IsSkyAt(s.Fuse(any_step), s.At(0, 11)));
  for (int y = 4; y < 12; ++y) {
    for (int x = 0; x < 6; ++x) s.Set(x, y, G::kUnknown, std::max(0.8f, 1.0f - 0.02f * (y - 3)));
  }
  const SkyMask ramp = s.Fuse();
  for (int y = 4; y < 12; ++y) EXPECT_TRUE(IsSkyAt(ramp, s.At(3, y))) << y;
}

TEST(SkyGrowth, OnlyWhatJoinsTheOpenSkyThroughUnknownIsTaken) {
  // Open sky on top, a building row (solid) across the image at row 3 but for a gap at x = 0,
  // unknown sky below it; an unknown island at right walled off by the building on every side.
  Scene s(10, 8);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 10; ++x) {
      G g = y < 3 ? G::kOpenSky : G::kUnknown;
      if (y == 3 && x > 0) g = G::kBuilding;
      if (x >= 6 && y >= 3 && (x == 6 || y == 3 || y == 7 || x == 9)) g = G::kBuilding;
      s.Set(x, y, g, 1.0f);
    }
  }
  const SkyMask fused = s.Fuse();
  EXPECT_TRUE(IsSkyAt(fused, s.At(0, 3)));   // the gap
  EXPECT_TRUE(IsSkyAt(fused, s.At(4, 6)));   // reached through it
  EXPECT_FALSE(IsSkyAt(fused, s.At(7, 5)));  // the walled island
  EXPECT_FALSE(IsSkyAt(fused, s.At(5, 3)));  // the building
  // Without the gap nothing below the row is sky: margins and solids stop the growth.
  s.Set(0, 3, G::kMargin, 1.0f);
  const SkyMask closed = s.Fuse();
  for (int y = 4; y < 8; ++y) {
    for (int x = 0; x < 6; ++x) EXPECT_FALSE(IsSkyAt(closed, s.At(x, y))) << x << "," << y;
  }
}

TEST(SkyGrowth, ImplausiblePixelsAndTheBloomAreNotGrownInto) {
  // One row: open sky, then unknown pixels: grey sky, a warm wall ((R - B) / max 0.3), grey
  // sky behind it (reached only through the wall), and a bloom pixel after a grey one.
  Scene s(6, 1);
  s.Set(0, 0, G::kOpenSky, 1.0f);
  s.Set(1, 0, G::kUnknown, 1.0f);
  s.Set(2, 0, G::kUnknown, 1.0f);
  s.radiance.rgb[3 * 2 + 2] = 0.7f;  // the wall: warm, so not plausibly sky
  s.Set(3, 0, G::kUnknown, 1.0f);
  s.Set(4, 0, G::kOpenSky, 1.0f);
  s.Set(5, 0, G::kUnknown, 1.0f);
  s.colour.reasons[5] = static_cast<std::uint8_t>(R::kBloom);
  const SkyMask fused = s.Fuse();
  EXPECT_TRUE(IsSkyAt(fused, 1));
  EXPECT_FALSE(IsSkyAt(fused, 2));
  EXPECT_TRUE(IsSkyAt(fused, 3));  // reached from the open sky at x = 4
  EXPECT_FALSE(IsSkyAt(fused, 5));  // the bloom: not by default
  FusionOptions bloom;
  bloom.unknown_growth_bloom = true;
  const SkyMask with_bloom = s.Fuse(bloom);
  EXPECT_EQ(with_bloom.labels[5], static_cast<std::uint8_t>(L::kSkyNotMeasured));
  EXPECT_EQ(with_bloom.reasons[5], static_cast<std::uint8_t>(R::kBloom));
  // Overexposed pixels never.
  s.colour.reasons[1] = static_cast<std::uint8_t>(R::kOverexposed);
  EXPECT_FALSE(IsSkyAt(s.Fuse(), 1));
}

TEST(SkyGrowth, NoMeasuredSkyIsReachedThroughTheBloom) {
  // One row: open sky, a bloom pixel, dark sky behind it (reached only through the bloom), then
  // grey unknown sky joined to the open sky at the far end, a bloom pixel beside that and one
  // more bloom pixel beyond: the bloom pass takes both bloom runs (each joined to the sky, the
  // first to the open sky, the second through the measured growth), as sky not measured, but
  // not the dark pixel, which only the bloom joins.
  Scene s(7, 1);
  s.Set(0, 0, G::kOpenSky, 1.0f);
  s.Set(1, 0, G::kUnknown, 1.0f);
  s.colour.reasons[1] = static_cast<std::uint8_t>(R::kBloom);
  s.Set(2, 0, G::kUnknown, 1.0f);  // dark: reason kDark, plausible, joined only through x = 1
  s.Set(3, 0, G::kUnknown, 1.0f);
  s.colour.reasons[3] = static_cast<std::uint8_t>(R::kBloom);
  s.Set(4, 0, G::kUnknown, 1.0f);
  s.Set(5, 0, G::kUnknown, 1.0f);
  s.Set(6, 0, G::kOpenSky, 1.0f);
  FusionOptions bloom;
  bloom.unknown_growth_bloom = true;
  FusionCounts counts;
  const SkyMask fused = FuseSkyMask(s.colour, s.geometry, &counts, &s.radiance, bloom);
  const std::uint8_t not_measured = static_cast<std::uint8_t>(L::kSkyNotMeasured);
  const std::uint8_t cloud = static_cast<std::uint8_t>(L::kCloud);
  EXPECT_EQ(fused.labels[1], not_measured);
  EXPECT_EQ(fused.labels[3], not_measured);  // between the dark pixel and the grown sky at x = 4
  EXPECT_EQ(fused.labels[4], cloud);
  EXPECT_EQ(fused.labels[5], cloud);
  // The dark pixel touches only bloom: the single pass of session 9 took it as measured sky.
  EXPECT_EQ(fused.labels[2], static_cast<std::uint8_t>(L::kNotSky));
  EXPECT_EQ(counts.grown_into_unknown, 4u);
  // Without the bloom pass the measured growth is the same.
  const SkyMask measured_only = s.Fuse();
  for (int x : {2, 4, 5}) EXPECT_EQ(measured_only.labels[x], fused.labels[x]) << x;
  EXPECT_FALSE(IsSkyAt(measured_only, 1));
  EXPECT_FALSE(IsSkyAt(measured_only, 3));
}

TEST(SkyGrowth, NotFromOpenSkyThatACityModelAloneVouchesFor) {
  Scene s(4, 4);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) s.Set(x, y, y < 2 ? G::kOpenSky : G::kUnknown, 1.0f);
  }
  s.geometry.open_sky_city_only = true;
  FusionOptions options;
  options.city_only.vote_min_share = 0.0;
  const SkyMask fused = s.Fuse(options);
  EXPECT_TRUE(IsSkyAt(fused, s.At(0, 0)));
  EXPECT_FALSE(IsSkyAt(fused, s.At(0, 3)));
}

TEST(SkyGrowth, TheStepBarIsChecked) {
  Scene s(2, 1);
  FusionOptions options;
  options.unknown_growth_max_step = 1.5;
  EXPECT_THROW(s.Fuse(options), InputError);
  options.unknown_growth_max_step = -0.1;
  EXPECT_THROW(s.Fuse(options), InputError);
}

TEST(SkyGrowth, TheReachableSetIsOpenCvsConnectedComponents) {
  // Random roles on a 64 x 48 grid, no step test: a candidate is grown exactly when its
  // 4-connected component of seeds and candidates (OpenCV) holds a seed.
  std::mt19937 rng(7);
  std::discrete_distribution<int> pick({55, 35, 10});  // none, candidate, seed
  const int w = 64, h = 48;
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<fusion_internal::GrowthRole> roles(w * h);
    cv::Mat open(h, w, CV_8U);
    for (int i = 0; i < w * h; ++i) {
      roles[i] = static_cast<fusion_internal::GrowthRole>(pick(rng));
      open.data[i] = roles[i] == fusion_internal::GrowthRole::kNone ? 0 : 255;
    }
    cv::Mat components;
    const int n = cv::connectedComponents(open, components, 4, CV_32S);
    std::vector<bool> seeded(n, false);
    for (int i = 0; i < w * h; ++i) {
      if (roles[i] == fusion_internal::GrowthRole::kSeed) seeded[components.at<int>(i / w, i % w)] = true;
    }
    const std::vector<std::uint8_t> grown = fusion_internal::GrowFromSeeds(roles, w, h, nullptr, 0.0);
    for (int i = 0; i < w * h; ++i) {
      const bool want = roles[i] == fusion_internal::GrowthRole::kCandidate && seeded[components.at<int>(i / w, i % w)];
      ASSERT_EQ(grown[i] != 0, want) << "trial " << trial << " pixel " << i;
    }
  }
}

}  // namespace
}  // namespace skydome
