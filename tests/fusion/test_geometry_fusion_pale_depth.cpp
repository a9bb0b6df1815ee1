// The pale-cloud overturn only deep inside the open sky (FusionOptions::open_sky_pale_min_depth_px;
// docs/geometry_masks.md, "Switches on 48 development segments"), and the depth it reads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

#include "../../fusion/src/open_sky_depth.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

GeometryLabels AllOpenSky(int w, int h) {
  GeometryLabels g;
  g.width_px = w;
  g.height_px = h;
  g.labels.assign(static_cast<std::size_t>(w) * h, static_cast<std::uint8_t>(G::kOpenSky));
  return g;
}

TEST(OpenSkyDepth, IsTheChessboardDistanceToTheNearestOtherLabelAndTheBorderIsNoEdge) {
  // One unknown pixel at (4, 3) of an 11 x 7 open sky: depth max(|dx|, |dy|) from it, whatever
  // the border (a pixel on the border 6 columns away is 6 deep, not 0 or 1).
  GeometryLabels g = AllOpenSky(11, 7);
  g.labels[3 * 11 + 4] = static_cast<std::uint8_t>(G::kUnknown);
  const std::vector<int> d = fusion_internal::OpenSkyDepthPx(g);
  for (int y = 0; y < 7; ++y) {
    for (int x = 0; x < 11; ++x) {
      EXPECT_EQ(d[y * 11 + x], std::max(std::abs(x - 4), std::abs(y - 3))) << x << "," << y;
    }
  }
  // No other label anywhere: no edge, INT_MAX everywhere; a 1 x 1 image of building: 0.
  for (int v : fusion_internal::OpenSkyDepthPx(AllOpenSky(5, 3))) EXPECT_EQ(v, std::numeric_limits<int>::max());
  GeometryLabels one = AllOpenSky(1, 1);
  one.labels[0] = static_cast<std::uint8_t>(G::kBuilding);
  EXPECT_EQ(fusion_internal::OpenSkyDepthPx(one), std::vector<int>{0});
  GeometryLabels wrong = AllOpenSky(4, 4);
  wrong.labels.pop_back();
  EXPECT_THROW(fusion_internal::OpenSkyDepthPx(wrong), InputError);
}

struct Scene {
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance;
};

// A 24 x 10 image: columns 0-5 a wall the scan saw (building), the rest open sky. Every pixel
// failed eq. 1's ratio (reason colour) and is a pale sunlit cloud (1, 0.95, 0.86): ratio +1,
// warmth 0.14, under the warmth bar 0.15; row 9 is a sunlit wall (1, 0.8, 0.65), warmth 0.35.
Scene MakeScene() {
  constexpr int kW = 24, kH = 10;
  Scene s;
  s.geometry = AllOpenSky(kW, kH);
  s.colour.width_px = kW;
  s.colour.height_px = kH;
  s.colour.labels.assign(kW * kH, static_cast<std::uint8_t>(L::kNotSky));
  s.colour.reasons.assign(kW * kH, static_cast<std::uint8_t>(R::kColour));
  s.radiance = LinearImage(kW, kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * kW + x;
      if (x < 6) s.geometry.labels[i] = static_cast<std::uint8_t>(G::kBuilding);
      const bool wall = y == kH - 1;
      s.radiance.rgb[3 * i + 0] = 1.0f;
      s.radiance.rgb[3 * i + 1] = wall ? 0.8f : 0.95f;
      s.radiance.rgb[3 * i + 2] = wall ? 0.65f : 0.86f;
    }
  }
  return s;
}

FusionOptions PaleOptions(int depth_px) {
  FusionOptions o;
  o.open_sky_min_relative_brightness = 0.0;  // the colour alone decides
  o.open_sky_pale_ratio_failures = true;
  o.open_sky_pale_min_depth_px = depth_px;
  return o;
}

TEST(GeometryFusion, PaleCloudIsSkyOnlyAtLeastTheDepthInsideTheOpenSky) {
  const Scene s = MakeScene();
  // Depth of an open-sky pixel at column x: x - 5 (the wall's last column is 5).
  for (int depth : {0, 1, 4, 18, 19, 1024}) {
    SCOPED_TRACE(depth);
    const SkyMask fused = FuseSkyMask(s.colour, s.geometry, nullptr, &s.radiance, PaleOptions(depth));
    for (int y = 0; y < 10; ++y) {
      for (int x = 0; x < 24; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * 24 + x;
        const bool cloud = x >= 6 && y < 9 && x - 5 >= depth;
        EXPECT_EQ(fused.labels[i], static_cast<std::uint8_t>(cloud ? L::kCloud : L::kNotSky)) << x << "," << y;
      }
    }
  }
  // The switch off: the ratio refuses every pixel, depth or not.
  FusionOptions off = PaleOptions(0);
  off.open_sky_pale_ratio_failures = false;
  const SkyMask none = FuseSkyMask(s.colour, s.geometry, nullptr, &s.radiance, off);
  EXPECT_EQ(std::count(none.labels.begin(), none.labels.end(), static_cast<std::uint8_t>(L::kCloud)), 0);
}

TEST(GeometryFusion, PaleCloudDepthOutOfRangeIsRefused) {
  const Scene s = MakeScene();
  EXPECT_THROW(FuseSkyMask(s.colour, s.geometry, nullptr, &s.radiance, PaleOptions(-1)), InputError);
  EXPECT_THROW(FuseSkyMask(s.colour, s.geometry, nullptr, &s.radiance, PaleOptions(1025)), InputError);
}

}  // namespace
}  // namespace skydome
