// With lidar and a city model (FusionOptions::solid_edge_growth, session 18): the band just inside
// the geometry's building silhouette that the colour calls bloom or sky, plausibly sky and joined to
// the fused sky through steps of at most unknown_growth_max_step, is sky not measured. Hand-made
// 21 x 21 images: rows 0-9 the unknown, which the colour calls cloud (grey, 1.0); rows 10-20 the
// geometry's building, whose rows 10-13 are the sky the silhouette overhangs (grey at 0.98, a 2 %
// step: the sky's own; the colour refuses it as bloom unless said) and rows 14-20 the real wall
// (0.2, dark). The answers are counted from the rows and the band's definition, not from the code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

#include "../../fusion/src/solid_edge_band.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

constexpr int kSize = 21, kSolidTop = 10, kOverhangBottom = 13;

bool InOverhang(int y) { return y >= kSolidTop && y <= kOverhangBottom; }

struct Scene {
  // The overhang's pixels: their colour reason, brightness and whether warm like a lit wall.
  std::function<R(int, int)> reason = [](int, int) { return R::kBloom; };
  std::function<float(int, int)> value = [](int, int) { return 0.98f; };
  std::function<bool(int, int)> warm = [](int, int) { return false; };
  G solid = G::kBuilding;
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
        const bool overhang = InOverhang(y);
        const G g = y >= kSolidTop ? s.solid : G::kUnknown;
        const R reason = overhang ? s.reason(x, y) : y > kOverhangBottom ? R::kDark : R::kNone;
        colour.labels.push_back(static_cast<std::uint8_t>(reason == R::kNone ? L::kCloud : L::kNotSky));
        colour.reasons.push_back(static_cast<std::uint8_t>(reason));
        geometry.labels.push_back(static_cast<std::uint8_t>(g));
        const float v = overhang ? s.value(x, y) : y > kOverhangBottom ? 0.2f : 1.0f;
        const bool warm = overhang && s.warm(x, y);
        radiance.rgb.insert(radiance.rgb.end(), {v, warm ? 0.7f * v : v, warm ? 0.4f * v : v});
      }
    }
  }
  SkyMask Fuse(const FusionOptions& o, FusionCounts* counts = nullptr) const {
    return FuseSkyMask(colour, geometry, counts, &radiance, o);
  }
};

FusionOptions SolidEdge(bool on, int depth_px = 8) {
  FusionOptions o;
  o.solid_edge_growth = on;
  o.solid_edge_max_depth_px = depth_px;
  o.margin_growth = false;
  o.sky_speckles = false;
  return o;
}

std::size_t At(int x, int y) { return static_cast<std::size_t>(y) * kSize + x; }

// Pixels of the solid taken as sky not measured with the given reason, per row; the unknown's
// sky is left as the colour said.
std::vector<std::size_t> TakenPerRow(const Image& im, const SkyMask& fused, R reason) {
  std::vector<std::size_t> rows(kSize, 0);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = At(x, y);
      if (y < kSolidTop) {
        EXPECT_EQ(fused.labels[i], im.colour.labels[i]) << x << "," << y;
        continue;
      }
      if (fused.labels[i] == static_cast<std::uint8_t>(L::kSkyNotMeasured)) {
        EXPECT_EQ(fused.reasons[i], static_cast<std::uint8_t>(reason)) << x << "," << y;
        ++rows[y];
      } else {
        EXPECT_EQ(fused.labels[i], static_cast<std::uint8_t>(L::kNotSky)) << x << "," << y;
      }
    }
  }
  return rows;
}

std::size_t Sum(const std::vector<std::size_t>& rows) {
  std::size_t n = 0;
  for (const std::size_t r : rows) n += r;
  return n;
}

TEST(SolidEdgeDepth, CountsLayersFromTheSilhouettesOutside) {
  // A 5 x 5 image: a building block in columns 1-4 of rows 1-4, the open sky in row 0 and column 0.
  GeometryLabels g;
  g.width_px = g.height_px = 5;
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 5; ++x) {
      g.labels.push_back(static_cast<std::uint8_t>(x == 0 || y == 0 ? G::kOpenSky : G::kBuilding));
    }
  }
  // 4-connected distance to row 0 or column 0: min(x, y).
  const std::vector<std::uint8_t> d = fusion_internal::SolidEdgeDepthPx(g, 3);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 5; ++x) {
      const int want = x == 0 || y == 0 ? 0 : (std::min(x, y) <= 3 ? std::min(x, y) : 0);
      EXPECT_EQ(d[static_cast<std::size_t>(y) * 5 + x], want) << x << "," << y;
    }
  }
  // Ground, vegetation and the image's border are no outside: a block under ground has no band.
  for (std::size_t i = 0; i < g.labels.size(); ++i) {
    if (static_cast<G>(g.labels[i]) == G::kOpenSky) g.labels[i] = static_cast<std::uint8_t>(G::kGround);
  }
  for (const std::uint8_t v : fusion_internal::SolidEdgeDepthPx(g, 3)) EXPECT_EQ(v, 0);
  EXPECT_THROW(fusion_internal::SolidEdgeDepthPx(g, 256), InputError);
  EXPECT_THROW(fusion_internal::SolidEdgeDepthPx(g, -1), InputError);
}

TEST(GeometryFusionSolidEdge, TheOverhangsBloomBesideTheFusedSkyIsSkyNotMeasured) {
  const Image im{Scene{}};
  FusionCounts counts;
  const std::vector<std::size_t> rows = TakenPerRow(im, im.Fuse(SolidEdge(true), &counts), R::kBloom);
  for (int y = kSolidTop; y < kSize; ++y) {
    EXPECT_EQ(rows[y], InOverhang(y) ? static_cast<std::size_t>(kSize) : 0u) << "row " << y;
  }
  EXPECT_EQ(counts.solid_edge_growth, 4u * kSize);
  EXPECT_EQ(counts.made_sky_not_measured, 4u * kSize);
  // Off: the silhouette stays not sky.
  FusionCounts off;
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(SolidEdge(false), &off), R::kBloom)), 0u);
  EXPECT_EQ(off.solid_edge_growth, 0u);
}

TEST(GeometryFusionSolidEdge, OnlyAsDeepAsAsked) {
  const Image im{Scene{}};
  // Depth 2: rows 10 and 11 (depths 1 and 2); depth 0: nothing.
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(SolidEdge(true, 2)), R::kBloom)), 2u * kSize);
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(SolidEdge(true, 0)), R::kBloom)), 0u);
}

TEST(GeometryFusionSolidEdge, ARooflinesStepStopsIt) {
  // Rows 12 and 13 at half the sky: a 49 % step from row 11's 0.98, over the 5 % bar.
  Scene s;
  s.value = [](int, int y) { return y <= 11 ? 0.98f : 0.49f; };
  const Image im{s};
  FusionOptions o = SolidEdge(true);
  o.solid_edge_min_local_share = 0.0;  // the step alone
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(o), R::kBloom)), 2u * kSize);
  // Without the step bar the whole overhang is reached (not deeper: the wall is dark, implausible).
  o.unknown_growth_max_step = 0.0;
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(o), R::kBloom)), 4u * kSize);
}

TEST(GeometryFusionSolidEdge, APaneDarkerThanTheSkyBesideItIsNotTaken) {
  // Rows 12 and 13 at 0.7 of the unknown's sky (1.0): a pane that mirrors it. No step bar, so only
  // the local share decides: the mean fused sky within 12 px is 1.0 (the unknown's cloud).
  Scene s;
  s.value = [](int, int y) { return y <= 11 ? 0.98f : 0.7f; };
  const Image im{s};
  FusionOptions o = SolidEdge(true);
  o.unknown_growth_max_step = 0.0;
  o.solid_edge_min_local_share = 0.8;
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(o), R::kBloom)), 2u * kSize);  // 0.98 >= 0.8, 0.7 < 0.8
  o.solid_edge_min_local_share = 0.6;
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(o), R::kBloom)), 4u * kSize);
  // Too far from any sky to judge (a radius of 1 px and fewer than 16 sky pixels): nothing.
  o.solid_edge_local_radius_px = 1;
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(o), R::kBloom)), 0u);
}

TEST(GeometryFusionSolidEdge, AGreyRoofUnderABlueSkyIsNotTaken) {
  // The unknown's sky blue (white-balanced 0.5, 0.7, 1.0: blue share 1 / 2.2 = 0.4545); the band
  // grey (0.98 each: 1/3), 0.12 from it, with no step bar: only the blue share tells them apart.
  Scene s;
  Image im{s};
  for (int y = 0; y < kSolidTop; ++y) {
    for (int x = 0; x < kSize; ++x) {
      float* v = &im.radiance.rgb[3 * At(x, y)];
      v[0] = 0.5f, v[1] = 0.7f, v[2] = 1.0f;
    }
  }
  FusionOptions o = SolidEdge(true);
  o.unknown_growth_max_step = 0.0;
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(o), R::kBloom)), 0u);  // the default gap 0.05
  o.solid_edge_max_blue_gap = 0.13;
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(o), R::kBloom)), 4u * kSize);
  o.solid_edge_max_blue_gap = 0.0;  // no test
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(o), R::kBloom)), 4u * kSize);
}

TEST(GeometryFusionSolidEdge, ASmallSkyComponentSeedsNothing) {
  // The unknown's sky is 10 rows x 21 = 210 pixels, 210 / 441 = 0.476 of the image.
  const Image im{Scene{}};
  FusionOptions o = SolidEdge(true);
  o.solid_edge_min_seed_share = 0.47;
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(o), R::kBloom)), 4u * kSize);
  o.solid_edge_min_seed_share = 0.48;
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(o), R::kBloom)), 0u);
}

TEST(GeometryFusionSolidEdge, TheBloomNearTheSunIsLeftTheColoursSkyIsNot) {
  // Rows 10-11 the colour's sky, rows 12-13 bloom; every pixel 30 deg from the sun.
  Scene s;
  s.reason = [](int, int y) { return y <= 11 ? R::kNone : R::kBloom; };
  const Image im{s};
  const std::vector<float> sun(static_cast<std::size_t>(kSize) * kSize, 30.0f);
  FusionOptions o = SolidEdge(true);
  o.solid_edge_growth_colour_sky = true;
  o.sun_angle_deg = sun;
  o.solid_edge_min_sun_deg = 40.0;
  const SkyMask fused = im.Fuse(o);
  std::size_t sky_rows = 0, bloom_rows = 0;
  for (int y = kSolidTop; y <= kOverhangBottom; ++y) {
    for (int x = 0; x < kSize; ++x) {
      if (fused.labels[At(x, y)] != static_cast<std::uint8_t>(L::kSkyNotMeasured)) continue;
      ++(y <= 11 ? sky_rows : bloom_rows);
    }
  }
  EXPECT_EQ(sky_rows, 2u * kSize);
  EXPECT_EQ(bloom_rows, 0u);
  // 20 deg: the bloom too, keeping its reason.
  o.solid_edge_min_sun_deg = 20.0;
  const SkyMask nearer = im.Fuse(o);
  std::size_t bloom = 0, geometry = 0;
  for (int y = kSolidTop; y <= kOverhangBottom; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = At(x, y);
      EXPECT_EQ(nearer.labels[i], static_cast<std::uint8_t>(L::kSkyNotMeasured)) << x << "," << y;
      ++(nearer.reasons[i] == static_cast<std::uint8_t>(R::kBloom) ? bloom : geometry);
    }
  }
  EXPECT_EQ(bloom, 2u * kSize);
  EXPECT_EQ(geometry, 2u * kSize);
}

TEST(GeometryFusionSolidEdge, AWarmWallInTheGlareIsNotTaken) {
  Scene s;
  s.warm = [](int, int y) { return y >= 12; };  // warmth (1 - 0.4) = 0.6, over the 0.15 bar
  const Image im{s};
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(SolidEdge(true)), R::kBloom)), 2u * kSize);
}

TEST(GeometryFusionSolidEdge, TheColoursSkyAndDarkFailuresOnlyWhenAsked) {
  Scene s;
  s.reason = [](int, int y) { return y <= 11 ? R::kNone : R::kDark; };
  const Image im{s};
  // By default the bloom only: the colour's sky (rows 10-11) and the dark rows stay not sky.
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(SolidEdge(true)), R::kGeometry)), 0u);
  // The colour's sky when asked, reason geometry; the dark rows are still not candidates.
  FusionOptions sky = SolidEdge(true);
  sky.solid_edge_growth_colour_sky = true;
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(sky), R::kGeometry)), 2u * kSize);
  FusionOptions failures = sky;
  failures.solid_edge_growth_failures = true;
  EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(failures), R::kGeometry)), 4u * kSize);
}

TEST(GeometryFusionSolidEdge, LidarAloneOnlyWhenAskedAndNotOtherSolids) {
  Scene s;
  s.lidar_and_city = false;
  const Image alone{s};
  EXPECT_EQ(Sum(TakenPerRow(alone, alone.Fuse(SolidEdge(true)), R::kBloom)), 0u);
  FusionOptions o = SolidEdge(true);
  o.solid_edge_growth_lidar_alone = true;
  EXPECT_EQ(Sum(TakenPerRow(alone, alone.Fuse(o), R::kBloom)), 4u * kSize);
  // A crown's or a post's edge is not a building's overhang.
  for (const G solid : {G::kVegetation, G::kOther, G::kGround}) {
    Scene t;
    t.solid = solid;
    const Image im{t};
    EXPECT_EQ(Sum(TakenPerRow(im, im.Fuse(SolidEdge(true)), R::kBloom)), 0u) << static_cast<int>(solid);
  }
}

TEST(GeometryFusionSolidEdge, TheKnobsAreRangeChecked) {
  for (const auto& set : std::vector<std::function<void(FusionOptions&)>>{
           [](FusionOptions& o) { o.solid_edge_max_depth_px = 256; },
           [](FusionOptions& o) { o.solid_edge_max_depth_px = -1; },
           [](FusionOptions& o) { o.solid_edge_min_sun_deg = -1.0; },
           [](FusionOptions& o) { o.solid_edge_min_local_share = -0.1; },
           [](FusionOptions& o) { o.solid_edge_local_radius_px = 256; },
           [](FusionOptions& o) { o.solid_edge_min_seed_share = 1.5; }}) {
    FusionOptions o;
    set(o);
    EXPECT_THROW(o.Check(), InputError);
  }
}

}  // namespace
}  // namespace skydome
