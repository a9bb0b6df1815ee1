// City model alone: the bloom under the model's open sky is taken only where its glare has a
// source the data explains (FusionOptions::CityOnly::bloom_needs_source). Hand-made images: a
// 3 x 3 overexposed blob in a 21 x 21 image, bloom radius 4, so the ring is known exactly.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

constexpr int kSize = 21, kRadius = 4, kCentre = 10;

struct Image {
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance{kSize, kSize};
  std::vector<float> sun_deg;
};

bool InBlob(int x, int y) { return std::abs(x - kCentre) <= 1 && std::abs(y - kCentre) <= 1; }

// The colour's own bloom: within kRadius (a disc) of the blob, not in it.
bool InRing(int x, int y) {
  if (InBlob(x, y)) return false;
  for (int by = kCentre - 1; by <= kCentre + 1; ++by) {
    for (int bx = kCentre - 1; bx <= kCentre + 1; ++bx) {
      if ((x - bx) * (x - bx) + (y - by) * (y - by) <= kRadius * kRadius) return true;
    }
  }
  return false;
}

// Open sky from the city model alone everywhere, the blob labelled `blob_label`, every pixel at
// `sun_angle_deg` from the sun; grey radiance, so each colour check passes.
Image MakeImage(G blob_label, float sun_angle_deg, bool city_only = true) {
  Image im;
  im.colour.width_px = im.geometry.width_px = kSize;
  im.colour.height_px = im.geometry.height_px = kSize;
  im.geometry.open_sky_city_only = city_only;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const R reason = InBlob(x, y) ? R::kOverexposed : InRing(x, y) ? R::kBloom : R::kNone;
      im.colour.labels.push_back(static_cast<std::uint8_t>(reason == R::kNone ? L::kCloud : L::kNotSky));
      im.colour.reasons.push_back(static_cast<std::uint8_t>(reason));
      im.geometry.labels.push_back(static_cast<std::uint8_t>(InBlob(x, y) ? blob_label : G::kOpenSky));
    }
  }
  im.radiance.rgb.assign(3 * kSize * kSize, 1.0f);
  im.sun_deg.assign(kSize * kSize, sun_angle_deg);
  return im;
}

// Session 9's rule alone: the image is sky all around the blob, so the per-blob rule
// (test_geometry_fusion_bloom_ring_source.cpp) would take every ring.
SkyMask Fuse(const Image& im, bool with_sun = true) {
  FusionOptions options;
  options.bloom_radius_px = kRadius;
  options.city_only.vote_min_share = 0.0;
  options.city_only.bloom_sky_surround = false;
  if (with_sun) options.sun_angle_deg = im.sun_deg;
  return FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, options);
}

// How many ring pixels the fusion took as sky not measured; the ring's size.
std::pair<int, int> RingTaken(const SkyMask& m) {
  int taken = 0, ring = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      if (!InRing(x, y)) continue;
      ++ring;
      taken += m.LabelAt(x, y) == L::kSkyNotMeasured ? 1 : 0;
    }
  }
  return {taken, ring};
}

TEST(BloomSource, AGlintFarFromTheSunUnderTheModelsOpenSkyLeavesItsRingOut) {
  // A glint on the glass of a building the model dropped: "open sky", 90 deg from the sun.
  const auto [taken, ring] = RingTaken(Fuse(MakeImage(G::kOpenSky, 90.0f)));
  EXPECT_GT(ring, 40);
  EXPECT_EQ(taken, 0);
}

TEST(BloomSource, TheSunsGlareAndAWallTheModelKnowsKeepTheirRings) {
  // The sun's own disc (within 60 deg of it), and a clipped wall of the model.
  for (const Image& im : {MakeImage(G::kOpenSky, 5.0f), MakeImage(G::kOpenSky, 59.0f), MakeImage(G::kBuilding, 90.0f)}) {
    const auto [taken, ring] = RingTaken(Fuse(im));
    EXPECT_EQ(taken, ring);
  }
  const auto [taken, ring] = RingTaken(Fuse(MakeImage(G::kOpenSky, 61.0f)));
  EXPECT_EQ(taken, 0) << ring;
}

TEST(BloomSource, WithoutTheSunOrWithLidarTheRuleIsOff) {
  const auto no_sun = RingTaken(Fuse(MakeImage(G::kOpenSky, 90.0f), /*with_sun=*/false));
  EXPECT_EQ(no_sun.first, no_sun.second);
  const auto lidar = RingTaken(Fuse(MakeImage(G::kOpenSky, 90.0f, /*city_only=*/false)));
  EXPECT_EQ(lidar.first, lidar.second);
}

TEST(BloomSource, OnlyTheRingWithinTheRadiusOfAnExplainedSourceIsTaken) {
  // The blob's left column sits on a modelled wall: only ring pixels within the radius of that
  // column are explained; those within it of the other two columns alone are not.
  Image im = MakeImage(G::kOpenSky, 90.0f);
  for (int y = kCentre - 1; y <= kCentre + 1; ++y) {
    im.geometry.labels[y * kSize + kCentre - 1] = static_cast<std::uint8_t>(G::kBuilding);
  }
  const SkyMask fused = Fuse(im);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      if (!InRing(x, y)) continue;
      bool near_wall = false;
      for (int by = kCentre - 1; by <= kCentre + 1; ++by) {
        const int dx = x - (kCentre - 1), dy = y - by;
        near_wall = near_wall || dx * dx + dy * dy <= kRadius * kRadius;
      }
      EXPECT_EQ(fused.LabelAt(x, y) == L::kSkyNotMeasured, near_wall) << x << "," << y;
    }
  }
}

TEST(BloomSource, TheGlareAngleAndTheRadiusAreChecked) {
  Image im = MakeImage(G::kOpenSky, 90.0f);
  FusionOptions options;
  options.sun_glare_deg = 200.0;
  EXPECT_THROW(FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, options), InputError);
  options = {};
  options.bloom_radius_px = -1;
  EXPECT_THROW(FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, options), InputError);
}

}  // namespace
}  // namespace skydome
