// Session 15 (docs/geometry_masks.md, "Pale cloud across the band and dark blue sky, session 15"):
// with both sources the growth crosses the open sky's band where the pale overturn does not act
// (FusionOptions::unknown_growth_pale_band), from the deep open sky only; with lidar, blue sky
// under the open sky's brightness share in a large component is sky not measured
// (FusionOptions::dark_blue_with_lidar). Constructed images; the answers follow from the rules.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "fusion_test_row.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

void SetRgb(LinearImage& image, std::size_t i, float r, float g, float b) {
  image.rgb[3 * i + 0] = r;
  image.rgb[3 * i + 1] = g;
  image.rgb[3 * i + 2] = b;
}

bool IsSkyAt(const SkyMask& m, int x) { return m.labels[x] != static_cast<std::uint8_t>(L::kNotSky); }

// One row of 40: columns 0-9 unknown, 10-39 open sky, every pixel a pale sunlit cloud
// (1, 0.95, 0.86: eq. 1's ratio +1, warmth 0.14) that failed eq. 1's ratio. The open sky's depth
// at column x is x - 9 (the unknown's last column is 9), so the pale overturn (10 px) takes
// columns 19-39 and leaves the band 10-18; the unknown lies beyond the band.
test::FusionRow BandRow() {
  test::FusionRow row(40, 1.0f);
  row.geometry.lidar_and_city = true;
  for (int x = 0; x < 40; ++x) {
    row.Set(x, x < 10 ? G::kUnknown : G::kOpenSky, L::kNotSky, R::kColour);
    SetRgb(row.radiance, x, 1.0f, 0.95f, 0.86f);
  }
  return row;
}

TEST(GeometryFusion, PaleCloudCrossesTheBandIntoTheUnknown) {
  test::FusionRow row = BandRow();
  FusionOptions o;
  const SkyMask fused = row.Fuse(o);
  for (int x = 0; x < 40; ++x) EXPECT_TRUE(IsSkyAt(fused, x)) << x;
  // Switch off: the band is refused and cuts the unknown off from the open sky.
  o.unknown_growth_pale_band = false;
  const SkyMask off = row.Fuse(o);
  for (int x = 0; x < 40; ++x) EXPECT_EQ(IsSkyAt(off, x), x >= 19) << x;
  // Lidar alone: no pale growth, so no band either.
  o.unknown_growth_pale_band = true;
  row.geometry.lidar_and_city = false;
  const SkyMask lidar = row.Fuse(o);
  for (int x = 0; x < 40; ++x) EXPECT_EQ(IsSkyAt(lidar, x), x >= 19) << x;
}

TEST(GeometryFusion, TheBandStopsAtAStep) {
  // Column 14 20 % darker: the growth from the deep open sky takes 15-18 and stops there.
  test::FusionRow row = BandRow();
  SetRgb(row.radiance, 14, 0.8f, 0.76f, 0.688f);
  const SkyMask fused = row.Fuse(FusionOptions{});
  for (int x = 0; x < 40; ++x) EXPECT_EQ(IsSkyAt(fused, x), x >= 15) << x;
}

TEST(GeometryFusion, TheBandIsCrossedFromTheDeepOpenSkyOnly) {
  // A lit wall the discs missed at the open sky's edge (columns 0-13, twice the cloud's brightness,
  // its unknown part above the scanned top), with one pixel eq. 1 took as sky (column 11). From
  // that pixel the wall would be joined through steps of 0; from the deep open sky it is not.
  test::FusionRow row = BandRow();
  for (int x = 0; x < 14; ++x) SetRgb(row.radiance, x, 2.0f, 1.9f, 1.72f);
  row.Set(11, G::kOpenSky, L::kCloud, R::kNone);
  const SkyMask fused = row.Fuse(FusionOptions{});
  for (int x = 0; x < 40; ++x) EXPECT_EQ(IsSkyAt(fused, x), x == 11 || x >= 14) << x;
}

// 100 x 50: rows 0-19 open sky the colour calls cloud at 10 (the image's open-sky median, so the
// share's bar is 7 and the floor 2), rows 20-49 unknown failed by eq. 1 as dark; there columns
// 0-49 blue sky (warmth (R - B) / max = -0.6) scaled to `blue_max`, columns 50-99 grey at 3.
struct DarkBlueScene {
  static constexpr int kW = 100, kH = 50;
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance{kW, kH};

  explicit DarkBlueScene(float blue_max, int blue_width = 50, int blue_height = 30) {
    colour.width_px = geometry.width_px = kW;
    colour.height_px = geometry.height_px = kH;
    colour.labels.assign(kW * kH, static_cast<std::uint8_t>(L::kNotSky));
    colour.reasons.assign(kW * kH, static_cast<std::uint8_t>(R::kDark));
    geometry.labels.assign(kW * kH, static_cast<std::uint8_t>(G::kUnknown));
    geometry.lidar_and_city = true;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * kW + x;
        if (y < 20) {
          geometry.labels[i] = static_cast<std::uint8_t>(G::kOpenSky);
          colour.labels[i] = static_cast<std::uint8_t>(L::kCloud);
          colour.reasons[i] = static_cast<std::uint8_t>(R::kNone);
          SetRgb(radiance, i, 10.0f, 10.0f, 10.0f);
        } else if (x < blue_width && y < 20 + blue_height) {
          SetRgb(radiance, i, 0.4f * blue_max, 0.6f * blue_max, blue_max);
        } else {
          SetRgb(radiance, i, 3.0f, 3.0f, 3.0f);
        }
      }
    }
  }
  SkyMask Fuse(const FusionOptions& o, FusionCounts* counts = nullptr) const {
    return FuseSkyMask(colour, geometry, counts, &radiance, o);
  }
  static std::size_t At(int x, int y) { return static_cast<std::size_t>(y) * kW + x; }
};

TEST(GeometryFusion, DarkBlueSkyWithLidarIsSkyNotMeasured) {
  const DarkBlueScene s(3.0f);
  FusionCounts counts;
  const SkyMask fused = s.Fuse(FusionOptions{}, &counts);
  for (int y = 20; y < DarkBlueScene::kH; ++y) {
    for (int x = 0; x < DarkBlueScene::kW; ++x) {
      EXPECT_EQ(fused.labels[DarkBlueScene::At(x, y)],
                static_cast<std::uint8_t>(x < 50 ? L::kSkyNotMeasured : L::kNotSky))
          << x << "," << y;
    }
  }
  EXPECT_EQ(counts.lidar_dark_blue, 50u * 30u);
  // Lidar alone the same; the switch off, none.
  DarkBlueScene lidar(3.0f);
  lidar.geometry.lidar_and_city = false;
  EXPECT_EQ(lidar.Fuse(FusionOptions{}).labels, fused.labels);
  FusionOptions off;
  off.dark_blue_with_lidar = false;
  const SkyMask none = s.Fuse(off);
  for (int y = 20; y < DarkBlueScene::kH; ++y) {
    EXPECT_EQ(none.labels[DarkBlueScene::At(10, y)], static_cast<std::uint8_t>(L::kNotSky)) << y;
  }
}

TEST(GeometryFusion, DarkBlueSkyWithLidarNeedsTheFloorAndTheSize) {
  // The floor is 0.2 x 10 = 2: blue at 1.9 is a wall in the shade, at 2.1 sky.
  EXPECT_EQ(DarkBlueScene(1.9f).Fuse(FusionOptions{}).labels[DarkBlueScene::At(10, 30)],
            static_cast<std::uint8_t>(L::kNotSky));
  EXPECT_EQ(DarkBlueScene(2.1f).Fuse(FusionOptions{}).labels[DarkBlueScene::At(10, 30)],
            static_cast<std::uint8_t>(L::kSkyNotMeasured));
  // 1 % of 5000 pixels is 50: a 7 x 7 blue pane (49) is not sky, 10 x 5 (50) is.
  EXPECT_EQ(DarkBlueScene(3.0f, 7, 7).Fuse(FusionOptions{}).labels[DarkBlueScene::At(3, 23)],
            static_cast<std::uint8_t>(L::kNotSky));
  EXPECT_EQ(DarkBlueScene(3.0f, 10, 5).Fuse(FusionOptions{}).labels[DarkBlueScene::At(3, 23)],
            static_cast<std::uint8_t>(L::kSkyNotMeasured));
  // A city model alone: the lidar's rule does not run (the model's own rule is for its open sky).
  DarkBlueScene city(3.0f);
  city.geometry.lidar_and_city = false;
  city.geometry.open_sky_city_only = true;
  EXPECT_EQ(city.Fuse(FusionOptions{}).labels[DarkBlueScene::At(10, 30)], static_cast<std::uint8_t>(L::kNotSky));
}

}  // namespace
}  // namespace skydome
