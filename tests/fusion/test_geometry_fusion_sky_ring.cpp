// With lidar and a city model (FusionOptions::sky_ring, session 16): the bloom ring under the unknown of an
// overexposed blob that the fused sky surrounds is sky not measured; a glint's ring in its wall
// is not, nor a ring cut off from the sky by a solid edge. Hand-made images: the unknown, where
// the colour decides; a 3 x 3 clipped blob; the colour's ring of radius 4 around it, whose glare
// climbs 25 % a pixel toward the clip (no 5 % growth step reaches it, the ring's 30 % steps do);
// surround width 4. The ring's pixels are counted from the disc's definition, not from the code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

constexpr int kSize = 41, kCentre = 20, kRadius = 4;

bool InBlob(int x, int y) { return std::abs(x - kCentre) <= 1 && std::abs(y - kCentre) <= 1; }

// Squared distance to the nearest blob pixel.
int BlobDistance2(int x, int y) {
  const int dx = std::max(std::abs(x - kCentre) - 1, 0), dy = std::max(std::abs(y - kCentre) - 1, 0);
  return dx * dx + dy * dy;
}

bool InRing(int x, int y) { return !InBlob(x, y) && BlobDistance2(x, y) <= kRadius * kRadius; }

struct Scene {
  // Beyond the ring: the colour's sky (grey cloud at 1) unless `wall` (warm, failing eq. 1's ratio).
  std::function<bool(int, int)> wall = [](int, int) { return false; };
  // Geometry per pixel; the unknown unless said.
  std::function<G(int, int)> label = [](int, int) { return G::kUnknown; };
  // Ring pixels as warm as a lit wall (implausible as sky: not the rule's to take).
  std::function<bool(int, int)> warm_ring = [](int, int) { return false; };
  // Ring pixels at half the glare: a dark wall inside the ring.
  std::function<bool(int, int)> dark_ring = [](int, int) { return false; };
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
        const bool wall = !InBlob(x, y) && !InRing(x, y) && s.wall(x, y);
        const R reason = InBlob(x, y) ? R::kOverexposed : InRing(x, y) ? R::kBloom : wall ? R::kColour : R::kNone;
        colour.labels.push_back(static_cast<std::uint8_t>(reason == R::kNone ? L::kCloud : L::kNotSky));
        colour.reasons.push_back(static_cast<std::uint8_t>(reason));
        geometry.labels.push_back(static_cast<std::uint8_t>(s.label(x, y)));
        // The glare: 1.25^(5 - d) at distance d from the blob, 1.25 at the ring's rim; grey.
        const double d = std::sqrt(static_cast<double>(BlobDistance2(x, y)));
        const float glare = InRing(x, y) ? static_cast<float>(std::pow(1.25, 5.0 - d) * (s.dark_ring(x, y) ? 0.5 : 1.0))
                                         : 1.0f;
        const bool warm = wall || (InRing(x, y) && s.warm_ring(x, y));
        const float r = glare, g = warm ? 0.7f * glare : glare, b = warm ? 0.4f * glare : glare;
        radiance.rgb.insert(radiance.rgb.end(), {r, g, b});
      }
    }
  }
  SkyMask Fuse(const FusionOptions& o, FusionCounts* counts = nullptr) const {
    return FuseSkyMask(colour, geometry, counts, &radiance, o);
  }
};

FusionOptions RingOptions() {
  FusionOptions o;
  o.bloom_radius_px = kRadius;
  o.city_only.bloom_surround_px = 4;
  o.unknown_growth_bloom = true;  // as skydome run has it: the growth alone does not climb the ring
  o.sky_ring = true;
  o.sky_ring_margin = false;
  o.sky_ring_min_sky_share = 0.95;
  o.sky_ring_min_coverage = 0.5;
  return o;
}

std::size_t At(int x, int y) { return static_cast<std::size_t>(y) * kSize + x; }

// The 3 x 3 blob grown by the disc of radius 4, less the blob: four sides of 3 x 4 and four
// corners of 8 (the lattice points with dx, dy >= 1 and dx^2 + dy^2 <= 16: 3 + 3 + 2).
constexpr std::size_t kRingPixels = 4 * 3 * 4 + 4 * 8;

TEST(GeometryFusionSkyRing, CloudRingInTheFusedSkyIsSkyNotMeasured) {
  const Image im{Scene{}};
  FusionCounts counts;
  const SkyMask fused = im.Fuse(RingOptions(), &counts);
  std::size_t ring = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      if (!InRing(x, y)) continue;
      ++ring;
      EXPECT_EQ(fused.labels[At(x, y)], static_cast<std::uint8_t>(L::kSkyNotMeasured)) << x << "," << y;
      EXPECT_EQ(fused.reasons[At(x, y)], static_cast<std::uint8_t>(R::kBloom)) << x << "," << y;
    }
  }
  EXPECT_EQ(ring, kRingPixels);
  EXPECT_EQ(counts.sky_ring, kRingPixels);
  EXPECT_EQ(fused.labels[At(kCentre, kCentre)], static_cast<std::uint8_t>(L::kNotSky));  // the clip itself
  // Lidar alone: not by default (its unknown holds the lit walls above the scanned tops), the
  // same with sky_ring_lidar_alone. The switch off, the ring stays as the colour said (the
  // growth's 5 % steps do not climb its 50 % ones).
  Scene lidar;
  lidar.lidar_and_city = false;
  FusionCounts lidar_counts;
  Image{lidar}.Fuse(RingOptions(), &lidar_counts);
  EXPECT_EQ(lidar_counts.sky_ring, 0u);
  FusionOptions lidar_alone = RingOptions();
  lidar_alone.sky_ring_lidar_alone = true;
  EXPECT_EQ(Image{lidar}.Fuse(lidar_alone).labels, fused.labels);
  FusionOptions off = RingOptions();
  off.sky_ring = false;
  const SkyMask none = im.Fuse(off);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      if (InRing(x, y)) EXPECT_EQ(none.labels[At(x, y)], static_cast<std::uint8_t>(L::kNotSky)) << x << "," << y;
    }
  }
}

TEST(GeometryFusionSkyRing, GlintRingInItsWallIsNotTaken) {
  Scene s;
  s.wall = [](int, int) { return true; };
  FusionCounts counts;
  const SkyMask fused = Image{s}.Fuse(RingOptions(), &counts);
  EXPECT_EQ(counts.sky_ring, 0u);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) EXPECT_EQ(fused.labels[At(x, y)], static_cast<std::uint8_t>(L::kNotSky));
  }
}

TEST(GeometryFusionSkyRing, SurroundShareDecides) {
  // The left half beyond the ring a wall: the surround is about half sky (just over, the
  // blob's column is sky). Taken at a share of 0.5, refused at 0.6 and the default 0.95; where
  // taken, only the ring pixels joined to the sky through the ring (all of them: the ring is one
  // piece).
  Scene s;
  s.wall = [](int x, int) { return x < kCentre; };
  const Image im{s};
  FusionOptions o = RingOptions();
  FusionCounts counts;
  im.Fuse(o, &counts);
  EXPECT_EQ(counts.sky_ring, 0u);
  o.sky_ring_min_sky_share = 0.6;
  im.Fuse(o, &counts);
  EXPECT_EQ(counts.sky_ring, 0u);
  o.sky_ring_min_sky_share = 0.5;
  im.Fuse(o, &counts);
  EXPECT_EQ(counts.sky_ring, kRingPixels);
}

TEST(GeometryFusionSkyRing, SolidsBesideTheCloudDoNotVote) {
  // A roof the geometry knows below the ring (rows 26 on, the colour's sky there removed by the
  // geometry): the surround is judged by the unknown's pixels alone, all sky, and the ring taken.
  Scene s;
  s.label = [](int, int y) { return y > kCentre + 5 ? G::kBuilding : G::kUnknown; };
  FusionCounts counts;
  Image{s}.Fuse(RingOptions(), &counts);
  EXPECT_EQ(counts.sky_ring, kRingPixels);
}

TEST(GeometryFusionSkyRing, RingCutOffFromTheSkyAndTheClipIsNotTaken) {
  // The ring's inner part (within 2 px of the blob) warm, and a solid edge one pixel wide all
  // round the ring (distance 4-5 from the blob): the ring's outer part joins neither the clip nor
  // the sky beyond, and is not taken. Without the edge it joins the sky and is.
  const auto inner = [](int x, int y) { return BlobDistance2(x, y) <= 4; };
  std::size_t outer = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) outer += InRing(x, y) && !inner(x, y) ? 1 : 0;
  }
  Scene s;
  s.warm_ring = inner;
  s.label = [](int x, int y) {
    const int d2 = BlobDistance2(x, y);
    return d2 > kRadius * kRadius && d2 <= 25 ? G::kBuilding : G::kUnknown;
  };
  FusionCounts counts;
  Image{s}.Fuse(RingOptions(), &counts);
  EXPECT_EQ(counts.sky_ring, 0u);
  s.label = [](int, int) { return G::kUnknown; };
  Image{s}.Fuse(RingOptions(), &counts);
  EXPECT_EQ(counts.sky_ring, outer);
  EXPECT_GT(outer, 0u);
}

TEST(GeometryFusionSkyRing, TheRingStopsAtADarkWallsEdge) {
  // Right of column 22 the ring lies on a wall the geometry calls unknown, at half the glare, with
  // the wall the geometry knows beyond it (silent): its 50 % drop stops the ring's 30 % steps
  // (sky_ring_max_step), and with no step bar the whole ring is taken.
  Scene s;
  s.dark_ring = [](int x, int) { return x > kCentre + 2; };
  s.label = [](int x, int y) { return x > kCentre + 2 && !InRing(x, y) ? G::kBuilding : G::kUnknown; };
  std::size_t left = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x <= kCentre + 2; ++x) left += InRing(x, y) ? 1 : 0;
  }
  const Image im{s};
  FusionOptions o = RingOptions();
  FusionCounts counts;
  const SkyMask fused = im.Fuse(o, &counts);
  EXPECT_EQ(counts.sky_ring, left);
  for (int y = 0; y < kSize; ++y) {
    for (int x = kCentre + 3; x < kSize; ++x) EXPECT_EQ(fused.labels[At(x, y)], static_cast<std::uint8_t>(L::kNotSky));
  }
  o.sky_ring_max_step = 0.0;
  im.Fuse(o, &counts);
  EXPECT_EQ(counts.sky_ring, kRingPixels);
}

TEST(GeometryFusionSkyRing, MarginOnlyWithItsSwitch) {
  // The ring's lower half under the safety margin: left out unless sky_ring_margin.
  Scene s;
  s.label = [](int x, int y) { return InRing(x, y) && y > kCentre ? G::kMargin : G::kUnknown; };
  std::size_t lower = 0;
  for (int y = kCentre + 1; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) lower += InRing(x, y) ? 1 : 0;
  }
  const Image im{s};
  FusionOptions o = RingOptions();
  FusionCounts counts;
  im.Fuse(o, &counts);
  EXPECT_EQ(counts.sky_ring, kRingPixels - lower);
  o.sky_ring_margin = true;
  im.Fuse(o, &counts);
  EXPECT_EQ(counts.sky_ring, kRingPixels);
}

TEST(GeometryFusionSkyRing, NotWithTheCityModelAloneAndRangeChecked) {
  Image im{Scene{}};
  im.geometry.open_sky_city_only = true;
  FusionCounts counts;
  im.Fuse(RingOptions(), &counts);
  EXPECT_EQ(counts.sky_ring, 0u);
  FusionOptions bad = RingOptions();
  bad.sky_ring_min_sky_share = 1.5;
  EXPECT_THROW(Image{Scene{}}.Fuse(bad), InputError);
  bad = RingOptions();
  bad.sky_ring_max_step = -0.1;
  EXPECT_THROW(Image{Scene{}}.Fuse(bad), InputError);
}

}  // namespace
}  // namespace skydome
