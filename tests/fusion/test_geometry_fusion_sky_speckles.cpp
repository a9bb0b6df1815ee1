// With lidar and a city model (FusionOptions::sky_speckles, session 17): an island of refused
// pixels small enough to lie wholly inside the fused sky is sky not measured. Hand-made 15 x 15
// images: the unknown, which the colour calls cloud (grey, 1.0), with islands the colour refuses
// as dark at 0.3 (a 70 % step: no growth reaches them). The answers are counted from the islands.
#include <gtest/gtest.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

constexpr int kSize = 15;

struct Image {
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance{kSize, kSize};

  // `island`: the refused pixels (reason `reason`); `solid`: pixels the geometry calls other (a pole).
  Image(const std::vector<std::pair<int, int>>& island, R reason, const std::vector<std::pair<int, int>>& solid = {},
        bool lidar_and_city = true) {
    colour.width_px = geometry.width_px = kSize;
    colour.height_px = geometry.height_px = kSize;
    geometry.lidar_and_city = lidar_and_city;
    const std::size_t n = static_cast<std::size_t>(kSize) * kSize;
    colour.labels.assign(n, static_cast<std::uint8_t>(L::kCloud));
    colour.reasons.assign(n, static_cast<std::uint8_t>(R::kNone));
    geometry.labels.assign(n, static_cast<std::uint8_t>(G::kUnknown));
    radiance.rgb.assign(3 * n, 1.0f);
    for (const auto& [x, y] : island) {
      const std::size_t i = At(x, y);
      colour.labels[i] = static_cast<std::uint8_t>(L::kNotSky);
      colour.reasons[i] = static_cast<std::uint8_t>(reason);
      for (int c = 0; c < 3; ++c) radiance.rgb[3 * i + c] = 0.3f;
    }
    for (const auto& [x, y] : solid) {
      const std::size_t i = At(x, y);
      geometry.labels[i] = static_cast<std::uint8_t>(G::kOther);
      colour.labels[i] = static_cast<std::uint8_t>(L::kNotSky);
      colour.reasons[i] = static_cast<std::uint8_t>(R::kDark);
    }
  }
  static std::size_t At(int x, int y) { return static_cast<std::size_t>(y) * kSize + x; }
  // Island pixels taken as sky not measured with reason `reason`.
  std::size_t Taken(const std::vector<std::pair<int, int>>& island, const FusionOptions& o, R reason,
                    FusionCounts* counts = nullptr) const {
    const SkyMask fused = FuseSkyMask(colour, geometry, counts, &radiance, o);
    std::size_t n = 0;
    for (const auto& [x, y] : island) {
      if (fused.labels[At(x, y)] != static_cast<std::uint8_t>(L::kSkyNotMeasured)) continue;
      EXPECT_EQ(fused.reasons[At(x, y)], static_cast<std::uint8_t>(reason));
      ++n;
    }
    return n;
  }
};

FusionOptions Speckles(bool on, int max_px = 4) {
  FusionOptions o;
  o.sky_speckles = on;
  o.sky_speckles_max_px = max_px;
  o.margin_growth = false;
  return o;
}

// A 2 x 2 island and two pixels touching only at a corner (one 8-connected island of 2).
const std::vector<std::pair<int, int>> kSquare{{5, 5}, {6, 5}, {5, 6}, {6, 6}};
const std::vector<std::pair<int, int>> kDiagonal{{10, 10}, {11, 11}};

TEST(GeometryFusionSkySpeckles, SmallIslandsInTheFusedSkyAreSkyNotMeasured) {
  std::vector<std::pair<int, int>> both = kSquare;
  both.insert(both.end(), kDiagonal.begin(), kDiagonal.end());
  const Image im(both, R::kDark);
  FusionCounts counts;
  EXPECT_EQ(im.Taken(both, Speckles(true), R::kGeometry, &counts), 6u);
  EXPECT_EQ(counts.sky_speckles, 6u);
  EXPECT_EQ(im.Taken(both, Speckles(false), R::kGeometry), 0u);
  // At most 1 pixel: neither island (4 and 2 pixels).
  EXPECT_EQ(im.Taken(both, Speckles(true, 1), R::kGeometry), 0u);
  // At most 2: the diagonal pair only.
  EXPECT_EQ(im.Taken(both, Speckles(true, 2), R::kGeometry), 2u);
}

TEST(GeometryFusionSkySpeckles, AnIslandOverTheLimitStays) {
  const std::vector<std::pair<int, int>> five{{5, 5}, {6, 5}, {7, 5}, {5, 6}, {6, 6}};
  const Image im(five, R::kMorphology);
  EXPECT_EQ(im.Taken(five, Speckles(true), R::kGeometry), 0u);
  EXPECT_EQ(im.Taken(five, Speckles(true, 5), R::kGeometry), 5u);
}

TEST(GeometryFusionSkySpeckles, ThePoleTipTheGeometryKnowsStopsIt) {
  // The island touches a pixel the geometry calls solid: not wholly inside the sky.
  const Image im(kSquare, R::kColour, {{7, 7}});
  EXPECT_EQ(im.Taken(kSquare, Speckles(true), R::kGeometry), 0u);
}

TEST(GeometryFusionSkySpeckles, TheImagesBorderIsNotSky) {
  const std::vector<std::pair<int, int>> corner{{0, 0}, {1, 0}};
  const Image im(corner, R::kDark);
  EXPECT_EQ(im.Taken(corner, Speckles(true), R::kGeometry), 0u);
}

TEST(GeometryFusionSkySpeckles, TheBloomKeepsItsReasonAndOverexposureIsNotTaken) {
  const Image bloom(kSquare, R::kBloom);
  EXPECT_EQ(bloom.Taken(kSquare, Speckles(true), R::kBloom), 4u);
  const Image clip(kSquare, R::kOverexposed);
  EXPECT_EQ(clip.Taken(kSquare, Speckles(true), R::kGeometry), 0u);
}

TEST(GeometryFusionSkySpeckles, LidarAloneOnlyWhenAsked) {
  const Image im(kSquare, R::kDark, {}, /*lidar_and_city=*/false);
  EXPECT_EQ(im.Taken(kSquare, Speckles(true), R::kGeometry), 0u);
  FusionOptions o = Speckles(true);
  o.sky_speckles_lidar_alone = true;
  EXPECT_EQ(im.Taken(kSquare, o, R::kGeometry), 4u);
}

TEST(GeometryFusionSkySpeckles, TheLimitIsRangeChecked) {
  const Image im(kSquare, R::kDark);
  EXPECT_THROW(im.Taken(kSquare, Speckles(true, 0), R::kGeometry), InputError);
}

}  // namespace
}  // namespace skydome
