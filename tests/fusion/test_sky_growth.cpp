// Sky grown from the geometry's open sky into the unknown (FusionOptions::unknown_growth,
// docs/geometry_masks.md "Sky grown into the unknown"): constructed images with known answers,
// and the reachable set checked against OpenCV's connected components.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <random>
#include <thread>
#include <vector>

#include "../../fusion/src/sky_growth.hpp"
#include "fusion/fusion_test_row.hpp"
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

TEST(SkyGrowth, FromOpenSkyThatACityModelAloneVouchesForOnlyWithItsSwitch) {
  Scene s(4, 4);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) s.Set(x, y, y < 2 ? G::kOpenSky : G::kUnknown, 1.0f);
  }
  s.geometry.open_sky_city_only = true;
  FusionOptions options;
  options.city_only.vote_min_share = 0.0;
  EXPECT_TRUE(options.city_only.unknown_growth);  // on since session 16
  const SkyMask fused = s.Fuse(options);
  EXPECT_TRUE(IsSkyAt(fused, s.At(0, 0)));
  EXPECT_TRUE(IsSkyAt(fused, s.At(0, 3)));
  options.city_only.unknown_growth = false;
  EXPECT_FALSE(IsSkyAt(s.Fuse(options), s.At(0, 3)));
}

TEST(SkyGrowth, TheStepBarIsChecked) {
  Scene s(2, 1);
  FusionOptions options;
  options.unknown_growth_max_step = 1.5;
  EXPECT_THROW(s.Fuse(options), InputError);
  options.unknown_growth_max_step = -0.1;
  EXPECT_THROW(s.Fuse(options), InputError);
}

// Dim smooth sky (FusionOptions::unknown_growth_dim, docs/geometry_masks.md "The fusion" and
// "Dim smooth sky and the margin's sky"): rows 0-1 open sky at 1.0 (the image's open-sky median), then unknown sky
// falling 0.021 a row, L(y) = 1 - 0.021 (y - 1): each step under 5 % of the larger (at most
// 0.021 / 0.517 = 4.1 %), the 3x3 spread 0.042 / L(y - 1), at most 0.042 / 0.538 = 7.8 %. Rows
// 2-15 (L >= 0.706) pass the 0.7 floor; rows 16-24 (0.685 down to 0.517) only the dim floor 0.5;
// rows 25-29 (0.496 and below) neither. Under the default smoothness bar 0.07 rows 16-20 pass
// (spread at most 0.042 / 0.622 = 6.75 %), rows from 22 on do not (7.24 % and more). The image's
// 8 open-sky pixels are its reference (the run asks 500).
Scene DimRamp() {
  Scene s(4, 30);
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 4; ++x) s.Set(x, y, y < 2 ? G::kOpenSky : G::kUnknown, y < 2 ? 1.0f : 1.0f - 0.021f * (y - 1));
  }
  return s;
}

FusionOptions Reference(bool dim) {
  FusionOptions options;
  options.open_sky_reference_min_pixels = 8;
  options.unknown_growth_dim = dim;
  return options;
}

TEST(SkyGrowth, DimSmoothSkyIsTakenOnlyWithTheSwitch) {
  const Scene s = DimRamp();
  const SkyMask floor_only = s.Fuse(Reference(false));
  FusionOptions dim = Reference(true);
  dim.unknown_growth_dim_max_spread = 0.1;  // the bar before session 20: the whole ramp to the dim floor
  const SkyMask with_dim = s.Fuse(dim);
  const SkyMask with_default_bar = s.Fuse(Reference(true));
  for (int y = 2; y < 30; ++y) {
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(IsSkyAt(floor_only, s.At(x, y)), y <= 15) << x << "," << y;
      EXPECT_EQ(IsSkyAt(with_dim, s.At(x, y)), y <= 24) << x << "," << y;
      if (y != 21) EXPECT_EQ(IsSkyAt(with_default_bar, s.At(x, y)), y <= 20) << x << "," << y;
    }
  }
  // Dim sky is measured sky (cloud), as any the growth takes.
  EXPECT_EQ(with_dim.labels[s.At(1, 20)], static_cast<std::uint8_t>(L::kCloud));
  // The smoothness bar is what admits it: at 5 % the ramp's 3x3 spread (4-7.8 % below the 0.7
  // floor: 0.042 / 0.706 = 5.9 % at row 16) fails from row 16 on.
  dim.unknown_growth_dim_max_spread = 0.05;
  const SkyMask strict = s.Fuse(dim);
  EXPECT_TRUE(IsSkyAt(strict, s.At(0, 15)));
  EXPECT_FALSE(IsSkyAt(strict, s.At(0, 16)));
}

TEST(SkyGrowth, ADimWallBehindAStepIsNotTakenWithTheSwitch) {
  // The ramp as above down to row 9 (0.832), then a shaded wall at 0.6: smooth (3x3 spread 0
  // inside it) and above the dim floor, but 28 % below the sky in one step.
  Scene s = DimRamp();
  for (int y = 10; y < 30; ++y) {
    for (int x = 0; x < 4; ++x) s.Set(x, y, G::kUnknown, 0.6f);
  }
  FusionOptions dim = Reference(true);
  const SkyMask fused = s.Fuse(dim);
  EXPECT_TRUE(IsSkyAt(fused, s.At(2, 9)));
  for (int y = 10; y < 30; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_FALSE(IsSkyAt(fused, s.At(x, y))) << x << "," << y;
  }
}

TEST(SkyGrowth, ATexturedDimWallIsNotTakenWithTheSwitch) {
  // Below row 15 (the last row above the 0.7 floor) a dim wall whose brightness alternates
  // 0.68 / 0.60 column by column: plausible and above the dim floor, but every pixel's 3x3
  // spread is 0.08 / 0.68 = 11.8 %, over the 7 % bar; the step bar alone (any step) would let
  // it in.
  Scene s = DimRamp();
  for (int y = 16; y < 30; ++y) {
    for (int x = 0; x < 4; ++x) s.Set(x, y, G::kUnknown, x % 2 == 0 ? 0.68f : 0.60f);
  }
  FusionOptions dim = Reference(true);
  dim.unknown_growth_max_step = 0.0;
  const SkyMask fused = s.Fuse(dim);
  for (int y = 17; y < 30; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_FALSE(IsSkyAt(fused, s.At(x, y))) << x << "," << y;
  }
  // The smoothness bar is what keeps it out: at 20 % (above the junction's 0.106 / 0.706 = 15 %)
  // it comes in.
  dim.unknown_growth_dim_max_spread = 0.2;
  EXPECT_TRUE(IsSkyAt(s.Fuse(dim), s.At(1, 29)));
}

TEST(SkyGrowth, LocalSpreadIsTheNeighbourhoodsRange) {
  // A step from 1.0 (x < 3) to 0.6 (x >= 3): pixels within one of the edge see both (spread
  // 0.4), the others none; an all-dark image is 1 everywhere.
  LinearImage step(6, 3);
  step.rgb.assign(3 * 6 * 3, 0.0f);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 6; ++x) {
      for (int c = 0; c < 3; ++c) step.rgb[3 * step.PixelIndex(x, y) + c] = x < 3 ? 1.0f : 0.6f;
    }
  }
  step.rgb[3 * step.PixelIndex(0, 0) + 2] = 0.5f;  // not the brightest channel: no effect
  const std::vector<float> spread = fusion_internal::LocalSpread(step);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 6; ++x) {
      EXPECT_NEAR(spread[step.PixelIndex(x, y)], x == 2 || x == 3 ? 0.4f : 0.0f, 1e-6f) << x << "," << y;
    }
  }
  LinearImage dark(2, 2);
  dark.rgb.assign(12, 0.0f);
  for (float v : fusion_internal::LocalSpread(dark)) EXPECT_EQ(v, 1.0f);
}

TEST(SkyGrowth, DimGrowthIsTheSameWhateverTheThreads) {
  // Eight copies of the ramp with the wall of the test above, fused one after the other and on
  // eight threads at once: the same masks.
  Scene s = DimRamp();
  for (int y = 16; y < 30; ++y) s.Set(1, y, G::kUnknown, 0.62f);
  FusionOptions dim = Reference(true);
  const SkyMask serial = s.Fuse(dim);
  std::vector<SkyMask> parallel(8);
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < parallel.size(); ++k) threads.emplace_back([&, k] { parallel[k] = s.Fuse(dim); });
  for (std::thread& t : threads) t.join();
  for (const SkyMask& m : parallel) {
    EXPECT_EQ(m.labels, serial.labels);
    EXPECT_EQ(m.reasons, serial.reasons);
  }
}

TEST(SkyGrowth, TheDimBarsAreChecked) {
  Scene s(2, 1);
  FusionOptions options;
  options.unknown_growth_dim_max_spread = 1.5;
  EXPECT_THROW(s.Fuse(options), InputError);
  options = {};
  options.unknown_growth_dim_min_relative_brightness = -0.1;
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

TEST(CityAloneGrowth, TheUnknownJoinedByEvenStepsToTheCitysOpenSkyIsSky) {
  // City model alone: x 0-4 open sky the colour calls cloud (1.0); x 5-7 unknown dark sky falling
  // 3 % a pixel (steps under the 5 % bar, above the 0.7 share); x 8 a 35 % step (0.59), x 9 sky
  // beyond it; x 10 unknown bloom beside x 9 (the bloom pass does not run with the model alone).
  test::FusionRow r(11);
  for (int x = 0; x < 5; ++x) r.Set(x, G::kOpenSky, L::kCloud, R::kNone, 1.0f);
  r.Set(5, G::kUnknown, L::kNotSky, R::kDark, 0.97f);
  r.Set(6, G::kUnknown, L::kNotSky, R::kDark, 0.94f);
  r.Set(7, G::kUnknown, L::kNotSky, R::kDark, 0.91f);
  r.Set(8, G::kUnknown, L::kNotSky, R::kDark, 0.59f);
  r.Set(9, G::kUnknown, L::kNotSky, R::kDark, 0.90f);
  r.Set(10, G::kUnknown, L::kNotSky, R::kBloom, 0.90f);
  r.geometry.open_sky_city_only = true;
  FusionOptions options;
  options.city_only.vote_min_share = 0.0;
  options.unknown_growth_bloom = true;
  EXPECT_TRUE(options.city_only.unknown_growth);
  const SkyMask on = r.Fuse(options);
  for (int x = 5; x <= 7; ++x) EXPECT_EQ(on.labels[x], static_cast<std::uint8_t>(L::kCloud)) << x;
  for (int x = 8; x <= 10; ++x) EXPECT_EQ(on.labels[x], static_cast<std::uint8_t>(L::kNotSky)) << x;
  options.city_only.unknown_growth = false;
  const SkyMask off = r.Fuse(options);
  for (int x = 5; x <= 10; ++x) EXPECT_EQ(off.labels[x], static_cast<std::uint8_t>(L::kNotSky)) << x;
  // With lidar in the scene the same row grows as before, bloom pass included.
  r.geometry.open_sky_city_only = false;
  const SkyMask lidar = r.Fuse(options);
  for (int x = 5; x <= 7; ++x) EXPECT_EQ(lidar.labels[x], static_cast<std::uint8_t>(L::kCloud)) << x;
}

}  // namespace
}  // namespace skydome
