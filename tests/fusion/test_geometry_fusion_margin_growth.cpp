// With lidar and a city model (FusionOptions::margin_growth, session 17): the safety margin's
// colour failures that are plausibly sky and join the fused sky through steps of at most
// unknown_growth_max_step are sky not measured. Hand-made 21 x 21 images: rows 0-9 the unknown,
// which the colour calls cloud (grey, 1.0); rows 10-12 the margin over a roofline, which the colour
// refuses (dark unless said), grey at 0.98 (a 2 % step: the sky's own); rows 13-20 the building.
// The answers are counted from the rows, not from the code.
#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

constexpr int kSize = 21, kMarginTop = 10, kMarginBottom = 12;
constexpr std::size_t kMarginPixels = 3 * kSize;

bool InMargin(int y) { return y >= kMarginTop && y <= kMarginBottom; }

struct Scene {
  // The margin's pixels: their colour reason, brightness and whether warm like a lit wall.
  std::function<R(int, int)> reason = [](int, int) { return R::kDark; };
  std::function<float(int, int)> value = [](int, int) { return 0.98f; };
  std::function<bool(int, int)> warm = [](int, int) { return false; };
  // Rows the geometry calls building instead of unknown (a roof between the sky and the margin).
  std::function<bool(int)> solid_row = [](int y) { return y > kMarginBottom; };
  bool lidar_and_city = true;
};

struct Image {
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance{kSize, kSize};

  explicit Image(const Scene& s) {
    colour.width_px = geometry.width_px = kSize;
    colour.height_px = geometry.height_px = kSize;
    geometry.lidar_and_city = s.lidar_and_city;
    radiance.rgb.clear();
    for (int y = 0; y < kSize; ++y) {
      for (int x = 0; x < kSize; ++x) {
        const bool margin = InMargin(y);
        const G g = margin ? G::kMargin : s.solid_row(y) ? G::kBuilding : G::kUnknown;
        const R reason = margin ? s.reason(x, y) : y > kMarginBottom ? R::kDark : R::kNone;
        colour.labels.push_back(static_cast<std::uint8_t>(reason == R::kNone ? L::kCloud : L::kNotSky));
        colour.reasons.push_back(static_cast<std::uint8_t>(reason));
        geometry.labels.push_back(static_cast<std::uint8_t>(g));
        const float v = margin ? s.value(x, y) : y > kMarginBottom ? 0.2f : 1.0f;
        const bool warm = margin && s.warm(x, y);
        radiance.rgb.insert(radiance.rgb.end(), {v, warm ? 0.7f * v : v, warm ? 0.4f * v : v});
      }
    }
  }
  SkyMask Fuse(const FusionOptions& o, FusionCounts* counts = nullptr) const {
    return FuseSkyMask(colour, geometry, counts, &radiance, o);
  }
};

FusionOptions MarginGrowth(bool on) {
  FusionOptions o;
  o.margin_growth = on;
  o.margin_growth_bloom = false;
  o.sky_speckles = false;
  return o;
}

std::size_t At(int x, int y) { return static_cast<std::size_t>(y) * kSize + x; }

// Margin pixels taken as sky not measured with the given reason, and none elsewhere changed.
std::size_t TakenInMargin(const Image& im, const SkyMask& fused, R reason) {
  std::size_t n = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = At(x, y);
      if (!InMargin(y)) {
        const bool solid = IsSolid(static_cast<G>(im.geometry.labels[i]));
        if (!solid) EXPECT_EQ(fused.labels[i] != 0, im.colour.labels[i] != 0) << x << "," << y;
        continue;
      }
      if (fused.labels[i] == static_cast<std::uint8_t>(L::kSkyNotMeasured)) {
        EXPECT_EQ(fused.reasons[i], static_cast<std::uint8_t>(reason)) << x << "," << y;
        ++n;
      } else {
        EXPECT_EQ(fused.labels[i], static_cast<std::uint8_t>(L::kNotSky)) << x << "," << y;
      }
    }
  }
  return n;
}

TEST(GeometryFusionMarginGrowth, TheMarginsDarkSkyBesideTheFusedSkyIsSkyNotMeasured) {
  const Image im{Scene{}};
  FusionCounts counts;
  EXPECT_EQ(TakenInMargin(im, im.Fuse(MarginGrowth(true), &counts), R::kGeometry), kMarginPixels);
  EXPECT_EQ(counts.margin_growth, kMarginPixels);
  EXPECT_EQ(counts.made_sky_not_measured, kMarginPixels);
  // Off: the margin stays as the colour said.
  FusionCounts off_counts;
  EXPECT_EQ(TakenInMargin(im, im.Fuse(MarginGrowth(false), &off_counts), R::kGeometry), 0u);
  EXPECT_EQ(off_counts.margin_growth, 0u);
}

TEST(GeometryFusionMarginGrowth, MorphologyAndRatioFailuresToo) {
  Scene s;
  s.reason = [](int x, int) { return x % 2 == 0 ? R::kMorphology : R::kColour; };
  const Image im{s};
  EXPECT_EQ(TakenInMargin(im, im.Fuse(MarginGrowth(true)), R::kGeometry), kMarginPixels);
}

TEST(GeometryFusionMarginGrowth, LidarAloneOnlyWhenAsked) {
  Scene s;
  s.lidar_and_city = false;
  const Image im{s};
  EXPECT_EQ(TakenInMargin(im, im.Fuse(MarginGrowth(true)), R::kGeometry), 0u);
  FusionOptions o = MarginGrowth(true);
  o.margin_growth_lidar_alone = true;
  EXPECT_EQ(TakenInMargin(im, im.Fuse(o), R::kGeometry), kMarginPixels);
}

TEST(GeometryFusionMarginGrowth, AWallsEdgeStopsIt) {
  // Rows 11 and 12 at half the sky: a 49 % step from row 10's 0.98, over the 5 % bar.
  Scene s;
  s.value = [](int, int y) { return y == kMarginTop ? 0.98f : 0.49f; };
  const Image im{s};
  EXPECT_EQ(TakenInMargin(im, im.Fuse(MarginGrowth(true)), R::kGeometry), static_cast<std::size_t>(kSize));
  // Without the step bar the whole margin is reached.
  FusionOptions o = MarginGrowth(true);
  o.unknown_growth_max_step = 0.0;
  EXPECT_EQ(TakenInMargin(im, im.Fuse(o), R::kGeometry), kMarginPixels);
}

TEST(GeometryFusionMarginGrowth, AWarmWallIsNotTaken) {
  // Warmth (R - B) / max 0.6, over the pale bar 0.20 of sunlit cloud: a lit wall. Columns 0-9 warm.
  Scene s;
  s.reason = [](int, int) { return R::kColour; };
  s.warm = [](int x, int) { return x < 10; };
  const Image im{s};
  EXPECT_EQ(TakenInMargin(im, im.Fuse(MarginGrowth(true)), R::kGeometry), 3u * (kSize - 10));
}

TEST(GeometryFusionMarginGrowth, ThePaleBarOnlyWhereTheSkyHoldsRatioFailures) {
  // A margin a hair warm (R 1, G 0.95, B 0.85 times 0.98: warmth 0.15, eq. 1's ratio +1, a
  // failure of the ratio bar) under a sky of plain cloud: the image's fused sky holds no ratio
  // failures (share 0 < 0.1), so the ratio decides and refuses it; with the share bar at 0 the
  // pale warmth bar 0.20 decides and takes it.
  Scene s;
  s.reason = [](int, int) { return R::kColour; };
  Image im{s};
  for (int y = kMarginTop; y <= kMarginBottom; ++y) {
    for (int x = 0; x < kSize; ++x) {
      im.radiance.rgb[3 * At(x, y) + 1] = 0.95f * 0.98f;
      im.radiance.rgb[3 * At(x, y) + 2] = 0.85f * 0.98f;
    }
  }
  EXPECT_EQ(TakenInMargin(im, im.Fuse(MarginGrowth(true)), R::kGeometry), 0u);
  FusionOptions o = MarginGrowth(true);
  o.margin_growth_pale_min_share = 0.0;
  EXPECT_EQ(TakenInMargin(im, im.Fuse(o), R::kGeometry), kMarginPixels);
  o.margin_growth_pale = false;
  EXPECT_EQ(TakenInMargin(im, im.Fuse(o), R::kGeometry), 0u);
  o.margin_growth_pale_min_share = 1.5;
  EXPECT_THROW(im.Fuse(o), InputError);
}

TEST(GeometryFusionMarginGrowth, TheBloomOnlyWithItsSwitchAndKeepsItsReason) {
  Scene s;
  s.reason = [](int, int) { return R::kBloom; };
  const Image im{s};
  EXPECT_EQ(TakenInMargin(im, im.Fuse(MarginGrowth(true)), R::kBloom), 0u);
  FusionOptions o = MarginGrowth(true);
  o.margin_growth_bloom = true;
  EXPECT_EQ(TakenInMargin(im, im.Fuse(o), R::kBloom), kMarginPixels);
}

TEST(GeometryFusionMarginGrowth, AMarginCutOffFromTheSkyIsNotTaken) {
  // Row 9 a roof the geometry knows: the margin below it touches no sky.
  Scene s;
  s.solid_row = [](int y) { return y == kMarginTop - 1 || y > kMarginBottom; };
  const Image im{s};
  EXPECT_EQ(TakenInMargin(im, im.Fuse(MarginGrowth(true)), R::kGeometry), 0u);
}

}  // namespace
}  // namespace skydome
