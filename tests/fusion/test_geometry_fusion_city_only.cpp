// The city-only checks of the fusion (FusionOptions::CityOnly) on hand-made images whose right
// answer follows from their construction: the censored sky reference, the walls check and the
// neighbourhood vote, each with its extremes, and that labels from lidar never meet them; and the
// segment-wide sky brightness, which every source meets.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

struct Pixel {
  G geometry = G::kOpenSky;
  R reason = R::kDark;  // the colour said not sky, for this reason (kNone: the colour said cloud)
  float grey = 1.0f;    // grey radiance (R = G = B): every colour check but the brightness passes
};

struct Image {
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance;
};

Image MakeImage(int w, int h, const std::function<Pixel(int, int)>& at, bool city_only = true) {
  Image im;
  im.colour.width_px = im.geometry.width_px = w;
  im.colour.height_px = im.geometry.height_px = h;
  im.geometry.open_sky_city_only = city_only;
  im.radiance = LinearImage(w, h);
  im.radiance.rgb.clear();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Pixel p = at(x, y);
      im.colour.labels.push_back(static_cast<std::uint8_t>(p.reason == R::kNone ? L::kCloud : L::kNotSky));
      im.colour.reasons.push_back(static_cast<std::uint8_t>(p.reason));
      im.geometry.labels.push_back(static_cast<std::uint8_t>(p.geometry));
      im.radiance.rgb.insert(im.radiance.rgb.end(), {p.grey, p.grey, p.grey});
    }
  }
  return im;
}

SkyMask Fuse(const Image& im, const FusionOptions& options = {}, FusionCounts* counts = nullptr) {
  return FuseSkyMask(im.colour, im.geometry, counts, &im.radiance, options);
}

bool SkyAt(const SkyMask& m, int x, int y) { return IsSky(m.LabelAt(x, y)); }

// 40 x 25 = 1000 open-sky pixels: the top 70 % rows are clipped sky stored at 10, the rest a
// dark grey wall the model does not know, at 1 (the colour said dark).
Pixel ClippedSkyOverAWall(int, int y) {
  if (y < 18) return {G::kOpenSky, R::kOverexposed, 10.0f};
  return {G::kOpenSky, R::kDark, 1.0f};
}

TEST(CityOnlyFusion, TheClippedSkyCountsInTheReferenceAtItsStoredValue) {
  // Unclipped, the open sky is the wall alone: its median is 1 and it passes any share of
  // itself. With the clipped sky at its stored 10 (a lower bound) the median is 10 and the wall,
  // at 0.1 of it, is below the bar 0.7: not sky. The lidar's labels keep the old reference.
  const Image city = MakeImage(40, 25, ClippedSkyOverAWall);
  const SkyMask fused = Fuse(city);
  EXPECT_EQ(fused.SkyCount(), 0u);
  for (int x = 0; x < 40; ++x) EXPECT_EQ(fused.ReasonAt(x, 0), R::kOverexposed);
  const Image lidar = MakeImage(40, 25, ClippedSkyOverAWall, false);
  EXPECT_EQ(Fuse(lidar).SkyCount(), 40u * 7u);  // every wall pixel: the old rule's false sky
  FusionOptions off;
  off.city_only.on = false;
  EXPECT_EQ(Fuse(city, off).SkyCount(), 40u * 7u);
}

TEST(CityOnlyFusion, AllClippedOrNoneClipped) {
  // All clipped: nothing to overturn, nothing overturned, the clip kept.
  const Image all = MakeImage(40, 25, [](int, int) { return Pixel{G::kOpenSky, R::kOverexposed, 10.0f}; });
  const SkyMask fused = Fuse(all);
  EXPECT_EQ(fused.SkyCount(), 0u);
  EXPECT_EQ(fused.reason_counts[static_cast<int>(R::kOverexposed)], 1000u);
  // None clipped: the reference is the plain median. Brightness k / 10 in ten bands of rows
  // (100 pixels each, k = 1..10): median 0.6 (the 501st smallest). Bar 0.7 x 0.6 = 0.42: bands
  // 5..10 pass; the lidar's labels, with a share of 0.5 (its own option), 0.5 x 0.6 = 0.3: bands
  // 3..10.
  auto bands = [](int, int y) { return Pixel{G::kOpenSky, R::kDark, static_cast<float>(y / 2 + 1) / 10.0f}; };
  const Image city = MakeImage(50, 20, bands);
  const Image lidar = MakeImage(50, 20, bands, false);
  FusionOptions half;
  half.open_sky_min_relative_brightness = 0.5;
  half.city_only.dark_max_spread = 0.0;  // the bands' 10-50 % steps are no texture to test here
  const SkyMask c = Fuse(city, half), l = Fuse(lidar, half);
  for (int y = 0; y < 20; ++y) {
    const int k = y / 2 + 1;
    EXPECT_EQ(SkyAt(c, 25, y), k >= 5) << k;
    EXPECT_EQ(SkyAt(l, 25, y), k >= 3) << k;
  }
}

TEST(CityOnlyFusion, AnImageWhoseOpenSkyIsFarDarkerThanItsWallsTakesNone) {
  // The left half is a modelled wall at 10 (the colour said dark: a dark threshold above it),
  // the right half open sky at s. Sky lights the walls: at s = 1 (0.1 of the walls, below 0.15)
  // the open sky is a wall the model lacks and nothing is overturned; at s = 2 (0.2) it is.
  for (float s : {1.0f, 2.0f}) {
    const Image im = MakeImage(40, 30, [s](int x, int) {
      return x < 20 ? Pixel{G::kBuilding, R::kDark, 10.0f} : Pixel{G::kOpenSky, R::kDark, s};
    });
    FusionCounts counts;
    const SkyMask fused = Fuse(im, {}, &counts);
    EXPECT_EQ(counts.city_only_darker_than_walls, s < 1.5f) << s;
    EXPECT_EQ(fused.SkyCount(), s < 1.5f ? 0u : 600u) << s;
    // The lidar's labels, or the test off: every open-sky pixel overturned.
    EXPECT_EQ(Fuse(MakeImage(40, 30, [s](int x, int) {
                     return x < 20 ? Pixel{G::kBuilding, R::kDark, 10.0f} : Pixel{G::kOpenSky, R::kDark, s};
                   }, false)).SkyCount(),
              600u);
    FusionOptions off;
    off.city_only.min_sky_to_wall = 0.0;
    EXPECT_EQ(Fuse(im, off).SkyCount(), 600u);
  }
  // No walls in view (fewer than 500 building pixels): no test.
  const Image no_walls = MakeImage(40, 30, [](int, int) { return Pixel{G::kOpenSky, R::kDark, 1.0f}; });
  EXPECT_EQ(Fuse(no_walls).SkyCount(), 1200u);
}

TEST(CityOnlyFusion, ATexturedWallPassingHereAndThereIsNotSkyASkyRegionIs) {
  // Left half (x < 30): sky, grey at 1, every pixel plausible. Right half: a wall whose pixels
  // pass only on a sparse grid (x = 32, 35, .. 59 and y a multiple of 3, at 1), the rest warm
  // (fail). In a 7 x 7 window a grid pixel sees at most 9 of 49 of its own passing, and next to
  // the sky 13 of 49 (0.27 < 1/3): refused; the sky's pixel nearest the wall sees 4 of 7 columns
  // passing: kept. So exactly the left half is overturned.
  auto grid = [](int x, int y) { return x >= 32 && (x - 32) % 3 == 0 && y % 3 == 0; };
  auto at = [&](int x, int y) {
    if (x < 30 || grid(x, y)) return Pixel{G::kOpenSky, R::kDark, 1.0f};
    return Pixel{G::kOpenSky, R::kDark, -1.0f};  // replaced by a warm pixel below
  };
  Image im = MakeImage(60, 30, at);
  for (int y = 0; y < 30; ++y) {
    for (int x = 30; x < 60; ++x) {
      if (grid(x, y)) continue;
      float* p = &im.radiance.rgb[3 * (static_cast<std::size_t>(y) * 60 + x)];
      p[0] = 1.0f, p[1] = 0.8f, p[2] = 0.6f;  // warmth 0.4: fails
    }
  }
  FusionCounts counts;
  const SkyMask fused = Fuse(im, {}, &counts);
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 60; ++x) EXPECT_EQ(SkyAt(fused, x, y), x < 30) << x << "," << y;
  }
  EXPECT_EQ(counts.city_only_vote_refused, 10u * 10u);  // the grid's pixels
  // Radius 0: the vote is the pixel's own, the grid is overturned too.
  FusionOptions own;
  own.city_only.vote_radius_px = 0;
  EXPECT_EQ(Fuse(im, own).SkyCount(), 30u * 30u + 100u);
  // Share 0: no vote.
  FusionOptions no_vote;
  no_vote.city_only.vote_min_share = 0.0;
  EXPECT_EQ(Fuse(im, no_vote).SkyCount(), 30u * 30u + 100u);
}

TEST(CityOnlyFusion, ATexturedDarkWallIsNotSkyWithTheSmoothnessBar) {
  // 60 x 30 open sky the colour called dark. Left half (x < 30): smooth sky at 1. Right half: a
  // shaded wall alternating 1.0 / 0.85 column by column, every pixel plausible and bright enough,
  // whose 3x3 spread is 0.15 / 1.0 = 15 %. Off, the vote takes the whole image; at the default
  // bar 0.07 only the left half keeps its vote: x = 29's window (x = 28-30) is all at 1, x = 30's
  // holds the wall's first 0.85 (x = 31). No wall pixel has two thirds of its 7 x 7 window voting
  // sky (x = 30: 3 of 7 columns), so none gets its vote back. The lidar's labels never meet the bar.
  const auto at = [](int x, int) {
    return Pixel{G::kOpenSky, R::kDark, x < 30 || x % 2 == 0 ? 1.0f : 0.85f};
  };
  const Image im = MakeImage(60, 30, at);
  FusionOptions bar;
  EXPECT_EQ(bar.city_only.dark_max_spread, 0.07);
  const SkyMask fused = Fuse(im, bar);
  for (int y = 1; y < 29; ++y) {
    for (int x = 0; x < 60; ++x) EXPECT_EQ(SkyAt(fused, x, y), x <= 29) << x << "," << y;
  }
  FusionOptions off;
  off.city_only.dark_max_spread = 0.0;
  EXPECT_EQ(Fuse(im, off).SkyCount(), 1800u);
  // A bar above the wall's texture takes it again.
  bar.city_only.dark_max_spread = 0.2;
  EXPECT_EQ(Fuse(im, bar).SkyCount(), 1800u);
  // Lidar's labels: the rule is the city model's alone.
  bar.city_only.dark_max_spread = 0.07;
  EXPECT_EQ(Fuse(MakeImage(60, 30, at, false), bar).SkyCount(), 1800u);
}

TEST(CityOnlyFusion, ATexturedDarkPixelInsideASkyRegionKeepsItsVote) {
  // Smooth sky at 1 (60 x 30, the colour said dark) with single noisy pixels at 0.85 on a grid of
  // 5 (x and y multiples of 5). Each noisy pixel and its 8 neighbours have a 3x3 spread of 15 %,
  // over the bar: they do not vote. A smooth pixel is sky where a third of its 7 x 7 window votes
  // (the neighbourhood vote), a textured one where two thirds do; the bar alone would leave a
  // hole of 3 x 3 around every noisy pixel.
  const auto at = [](int x, int y) {
    return Pixel{G::kOpenSky, R::kDark, x % 5 == 0 && y % 5 == 0 ? 0.85f : 1.0f};
  };
  const Image im = MakeImage(60, 30, at);
  FusionOptions options;
  const SkyMask fused = Fuse(im, options);
  FusionOptions off;
  off.city_only.dark_max_spread = 0.0;
  EXPECT_EQ(Fuse(im, off).SkyCount(), 1800u);
  // Every pixel whose 7 x 7 window has two thirds of smooth (voting) pixels is sky.
  const auto textured = [&](int x, int y) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int u = x + dx, v = y + dy;
        if (u >= 0 && u < 60 && v >= 0 && v < 30 && u % 5 == 0 && v % 5 == 0) return true;
      }
    }
    return false;
  };
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 60; ++x) {
      int counted = 0, smooth = 0;
      for (int v = std::max(0, y - 3); v <= std::min(29, y + 3); ++v) {
        for (int u = std::max(0, x - 3); u <= std::min(59, x + 3); ++u) {
          ++counted;
          smooth += textured(u, v) ? 0 : 1;
        }
      }
      const double share = textured(x, y) ? 2.0 / 3.0 : 1.0 / 3.0;  // as NeighbourhoodHolds compares
      const bool expected = static_cast<double>(smooth) >= share * static_cast<double>(counted);
      EXPECT_EQ(SkyAt(fused, x, y), expected) << x << "," << y;
    }
  }
}

TEST(CityOnlyFusion, ASkyPixelAmongClippedOnesKeepsItsVote) {
  // The sun in the blob: a 3 x 3 patch of plausible sky inside a clipped region (the sun and
  // its glare, overexposed, not counted in the vote), plus 600 plain sky pixels so that the
  // reference is theirs (1) together with the clip (stored 1.2). Clipped pixels do not vote:
  // the patch sees only itself, all sky, and is overturned; and so is the plain sky.
  const Image im = MakeImage(40, 40, [](int x, int y) {
    if (y >= 25) return Pixel{G::kOpenSky, R::kDark, 1.0f};
    if (x >= 10 && x < 13 && y >= 10 && y < 13) return Pixel{G::kOpenSky, R::kDark, 1.0f};
    return Pixel{G::kOpenSky, R::kOverexposed, 1.2f};
  });
  // The patch's 3x3 windows reach the clip's stored 1.2: a spread of 17 %, which the dark
  // pixels' smoothness bar would read as texture; the vote is tested here without it.
  FusionOptions no_bar;
  no_bar.city_only.dark_max_spread = 0.0;
  const SkyMask fused = Fuse(im, no_bar);
  for (int y = 10; y < 13; ++y) {
    for (int x = 10; x < 13; ++x) EXPECT_TRUE(SkyAt(fused, x, y)) << x << "," << y;
  }
  EXPECT_EQ(fused.SkyCount(), 9u + 40u * 15u);
}

TEST(CityOnlyFusion, OptionsOutOfRangeAreRefused) {
  const Image im = MakeImage(4, 4, [](int, int) { return Pixel{}; });
  auto refused = [&](const std::function<void(FusionOptions::CityOnly&)>& set) {
    FusionOptions o;
    set(o.city_only);
    EXPECT_THROW(Fuse(im, o), InputError);
  };
  refused([](FusionOptions::CityOnly& c) { c.min_relative_brightness = -0.1; });
  refused([](FusionOptions::CityOnly& c) { c.min_sky_to_wall = -1.0; });
  refused([](FusionOptions::CityOnly& c) { c.vote_radius_px = -1; });
  refused([](FusionOptions::CityOnly& c) { c.vote_min_share = 1.5; });
  refused([](FusionOptions::CityOnly& c) { c.dark_max_spread = 1.5; });
  refused([](FusionOptions::CityOnly& c) { c.dark_max_spread = -0.1; });
}

TEST(SegmentSkyFusion, OpenSkyFarBelowTheSegmentsSkyIsAWallWhateverThisImageSays) {
  // All of the image is open sky by the lidar, a grey wall at 1 that the colour called dark: it
  // is its own reference (median 1), so the relative test passes it. The segment's other images
  // see the sky at 8: 1 is 1/8 of it, below the share 0.2, so nothing is overturned; at 4 it is
  // 1/4, above the share, and all 1,200 pixels are.
  const Image wall = MakeImage(40, 30, [](int, int) { return Pixel{G::kOpenSky, R::kDark, 1.0f}; }, false);
  EXPECT_EQ(Fuse(wall).SkyCount(), 1200u);
  FusionOptions segment;
  segment.segment_sky_brightness = 8.0;
  EXPECT_EQ(Fuse(wall, segment).SkyCount(), 0u);
  segment.segment_sky_brightness = 4.0;
  EXPECT_EQ(Fuse(wall, segment).SkyCount(), 1200u);
  // The colour's own sky is the colour's: the test only bounds what the geometry overturns.
  const Image cloud = MakeImage(40, 30, [](int, int) { return Pixel{G::kOpenSky, R::kNone, 1.0f}; }, false);
  segment.segment_sky_brightness = 8.0;
  EXPECT_EQ(Fuse(cloud, segment).SkyCount(), 1200u);
  // Bad values are refused, naming the field.
  for (double bad : {-1.0, 0.0, std::numeric_limits<double>::infinity()}) {
    FusionOptions o;
    o.segment_sky_brightness = bad;
    EXPECT_THROW(Fuse(wall, o), InputError) << bad;
  }
  FusionOptions share;
  share.open_sky_min_segment_share = 1.5;
  try {
    Fuse(wall, share);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("open_sky_min_segment_share"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skydome
