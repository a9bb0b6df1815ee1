// Warm sunlit cloud (docs/geometry_masks.md, "Warm sunlit cloud, session 14"): deep inside the
// open sky the warmth bar is FusionOptions::open_sky_pale_max_warmth, and with both sources the
// growth into the unknown takes the pale failures of eq. 1's ratio
// (FusionOptions::unknown_growth_pale). Constructed images; the answers follow from the rules.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "fusion_test_row.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

constexpr int kW = 30, kH = 6;

void SetRgb(LinearImage& image, std::size_t i, float r, float g, float b) {
  image.rgb[3 * i + 0] = r;
  image.rgb[3 * i + 1] = g;
  image.rgb[3 * i + 2] = b;
}

// Columns 0-5 a wall the scan saw, the rest open sky. Rows 0-3 a sunlit cloud of warmth
// (R - B) / max = 0.18, between the open sky's bar 0.15 and the deep one 0.20; row 4 the same
// cloud failed as dark; row 5 a lit wall the data missed, warmth 0.35. Every pixel failed eq. 1.
struct WarmScene {
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance{kW, kH};

  WarmScene() {
    colour.width_px = geometry.width_px = kW;
    colour.height_px = geometry.height_px = kH;
    colour.labels.assign(kW * kH, static_cast<std::uint8_t>(L::kNotSky));
    colour.reasons.assign(kW * kH, static_cast<std::uint8_t>(R::kColour));
    geometry.labels.assign(kW * kH, static_cast<std::uint8_t>(G::kOpenSky));
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * kW + x;
        if (x < 6) geometry.labels[i] = static_cast<std::uint8_t>(G::kBuilding);
        if (y == 4) colour.reasons[i] = static_cast<std::uint8_t>(R::kDark);
        if (y == 5) {
          SetRgb(radiance, i, 1.0f, 0.8f, 0.65f);
        } else {
          SetRgb(radiance, i, 1.0f, 0.9f, 0.82f);
        }
      }
    }
  }
};

FusionOptions WarmOptions(double deep_bar) {
  FusionOptions o;
  o.open_sky_min_relative_brightness = 0.0;  // the colour's hue alone decides
  o.open_sky_pale_max_warmth = deep_bar;
  return o;
}

TEST(GeometryFusion, WarmSunlitCloudIsSkyOnlyDeepInsideTheOpenSky) {
  const WarmScene s;
  const SkyMask fused = FuseSkyMask(s.colour, s.geometry, nullptr, &s.radiance, WarmOptions(0.20));
  // Depth of column x: x - 5 (the wall's last column is 5); the default depth is 10.
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const bool cloud = y < 5 && x >= 15;
      EXPECT_EQ(fused.labels[static_cast<std::size_t>(y) * kW + x],
                static_cast<std::uint8_t>(cloud ? L::kCloud : L::kNotSky))
          << x << "," << y;
    }
  }
  // The open sky's own bar everywhere: the 0.18 cloud is refused at every depth.
  const SkyMask strict = FuseSkyMask(s.colour, s.geometry, nullptr, &s.radiance, WarmOptions(0.15));
  for (std::uint8_t label : strict.labels) EXPECT_EQ(label, static_cast<std::uint8_t>(L::kNotSky));
}

TEST(GeometryFusion, WarmBarOutOfRangeIsRefused) {
  const WarmScene s;
  for (double bad : {-1.01, 1.01}) {
    EXPECT_THROW(FuseSkyMask(s.colour, s.geometry, nullptr, &s.radiance, WarmOptions(bad)), InputError);
  }
}

// One row: open sky the colour calls grey cloud at 0-3, then unknown pixels that failed eq. 1's
// ratio, a pale sunlit cloud (1, 0.95, 0.86): ratio +1, warmth 0.14, as bright as the seeds, up
// to column 13; from 14 the same colour 20 % darker (a step the growth refuses); column 9 a
// dark failure at 0.4 of its neighbours (plausibly sky by its hue, but the step breaks the chain).
test::FusionRow PaleRow() {
  test::FusionRow row(20, 1.0f);
  for (int x = 0; x < 4; ++x) row.Set(x, G::kOpenSky, L::kCloud, R::kNone);
  for (int x = 4; x < 20; ++x) {
    row.Set(x, G::kUnknown, L::kNotSky, x == 9 ? R::kDark : R::kColour);
    const float scale = x == 9 ? 0.4f : x >= 14 ? 0.8f : 1.0f;
    SetRgb(row.radiance, x, scale * 1.0f, scale * 0.95f, scale * 0.86f);
  }
  return row;
}

TEST(GeometryFusion, PaleCloudGrowsIntoTheUnknownWithBothSourcesOnly) {
  test::FusionRow row = PaleRow();
  row.geometry.lidar_and_city = true;
  FusionOptions o;
  const SkyMask both = row.Fuse(o);
  for (int x = 0; x < 20; ++x) {
    // Joined to the seeds through steps of 0: 4-8; column 9's step breaks the chain.
    const bool sky = x < 9;
    EXPECT_EQ(both.labels[x] != static_cast<std::uint8_t>(L::kNotSky), sky) << x;
  }
  // Lidar alone (its unknown holds the lit walls above the scanned tops) or the switch off: the
  // ratio refuses the pale failures, as before.
  row.geometry.lidar_and_city = false;
  for (int x = 4; x < 20; ++x) EXPECT_EQ(row.Fuse(o).labels[x], static_cast<std::uint8_t>(L::kNotSky)) << x;
  row.geometry.lidar_and_city = true;
  o.unknown_growth_pale = false;
  for (int x = 4; x < 20; ++x) EXPECT_EQ(row.Fuse(o).labels[x], static_cast<std::uint8_t>(L::kNotSky)) << x;
}

TEST(GeometryFusion, PaleGrowthStopsAtAStep) {
  // Without the dark pixel the chain runs to column 13; the 20 % step at 14 stops it.
  test::FusionRow row = PaleRow();
  row.geometry.lidar_and_city = true;
  row.Set(9, G::kUnknown, L::kNotSky, R::kColour);
  SetRgb(row.radiance, 9, 1.0f, 0.95f, 0.86f);
  const SkyMask fused = row.Fuse(FusionOptions{});
  for (int x = 0; x < 20; ++x) {
    EXPECT_EQ(fused.labels[x] != static_cast<std::uint8_t>(L::kNotSky), x < 14) << x;
  }
}

}  // namespace
}  // namespace skydome
