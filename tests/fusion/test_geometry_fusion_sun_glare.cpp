// City model alone: the sun explains a clipped blob's bloom only where the colour's own sky
// surrounds the blob (FusionOptions::CityOnly::sun_glare_colour_sky). Hand-made images: a 3 x 3
// overexposed blob at 5 deg from the sun in a 31 x 31 image, bloom radius 4, surround 4 px
// beyond it; the blob's surround is counted here by its own definition (L2 distance to the blob
// within 8 px, not bloom, not overexposed), independently of the code's distance transform.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

constexpr int kSize = 31, kRadius = 4, kSurround = 4, kCentre = 15;

bool InBlob(int x, int y) { return std::abs(x - kCentre) <= 1 && std::abs(y - kCentre) <= 1; }

// Squared L2 distance from (x, y) to the nearest blob pixel.
int BlobDistance2(int x, int y) {
  int best = 1 << 30;
  for (int by = kCentre - 1; by <= kCentre + 1; ++by) {
    for (int bx = kCentre - 1; bx <= kCentre + 1; ++bx) {
      best = std::min(best, (x - bx) * (x - bx) + (y - by) * (y - by));
    }
  }
  return best;
}

bool InRing(int x, int y) { return !InBlob(x, y) && BlobDistance2(x, y) <= kRadius * kRadius; }
bool InSurround(int x, int y) {
  const int d2 = BlobDistance2(x, y);
  return d2 > kRadius * kRadius && d2 <= (kRadius + kSurround) * (kRadius + kSurround);
}

struct Image {
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance{kSize, kSize};
  std::vector<float> sun_deg;
};

// The model's open sky everywhere (city alone), the blob 5 deg from the sun. Outside the blob and
// its ring the colour says sky on rows above `sky_rows_end` and refuses the rest as dark: a wall
// the model lacks. Grey radiance, so every plausibility check passes (a refused wall votes sky);
// `warm_wall` makes the refused pixels warm (they vote not sky).
Image MakeImage(int sky_rows_end, bool warm_wall = false, bool city_only = true) {
  Image im;
  im.colour.width_px = im.geometry.width_px = kSize;
  im.colour.height_px = im.geometry.height_px = kSize;
  im.geometry.open_sky_city_only = city_only;
  im.radiance.rgb.assign(3 * kSize * kSize, 1.0f);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const bool sky = y < sky_rows_end;
      const R reason = InBlob(x, y) ? R::kOverexposed : InRing(x, y) ? R::kBloom : sky ? R::kNone : R::kDark;
      im.colour.labels.push_back(static_cast<std::uint8_t>(reason == R::kNone ? L::kCloud : L::kNotSky));
      im.colour.reasons.push_back(static_cast<std::uint8_t>(reason));
      im.geometry.labels.push_back(static_cast<std::uint8_t>(G::kOpenSky));
      if (reason == R::kDark && warm_wall) im.radiance.rgb[3 * (y * kSize + x) + 2] = 0.5f;
    }
  }
  im.sun_deg.assign(kSize * kSize, 5.0f);
  return im;
}

FusionOptions Options(bool sun_test, double share = 0.1, bool clipped_sky = false) {
  FusionOptions options;
  options.bloom_radius_px = kRadius;
  options.city_only.vote_min_share = 0.0;
  options.city_only.bloom_surround_px = kSurround;
  options.city_only.bloom_sky_surround = clipped_sky;
  options.city_only.dark_blue_sky = false;
  options.city_only.sun_glare_colour_sky = sun_test;
  options.city_only.sun_glare_min_colour_sky_share = share;
  return options;
}

// Ring pixels taken as sky not measured; the ring's size.
std::pair<int, int> RingTaken(const Image& im, const FusionOptions& options) {
  FusionOptions o = options;
  o.sun_angle_deg = im.sun_deg;
  const SkyMask m = FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, o);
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

// The share of the blob's surround that the colour calls sky, by the definition.
double SurroundSkyShare(int sky_rows_end) {
  int sky = 0, counted = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      if (!InSurround(x, y)) continue;
      ++counted;
      sky += y < sky_rows_end ? 1 : 0;
    }
  }
  return static_cast<double>(sky) / counted;
}

TEST(SunGlare, TheSunInSkyKeepsItsRing) {
  const Image im = MakeImage(/*sky_rows_end=*/kSize);
  const auto [taken, ring] = RingTaken(im, Options(true));
  EXPECT_GT(ring, 40);
  EXPECT_EQ(taken, ring);
}

TEST(SunGlare, AGlintInAWallTheColourRefusesLosesItsRingNearTheSun) {
  // The sun behind a wall the model lacks: a glint 5 deg from it, in a wall refused all around.
  const Image im = MakeImage(/*sky_rows_end=*/0);
  const auto off = RingTaken(im, Options(false));
  EXPECT_EQ(off.first, off.second);  // session 9's rule: the sun explains it
  EXPECT_EQ(RingTaken(im, Options(true)).first, 0);
}

TEST(SunGlare, TheShareOfTheColoursSkyInTheSurroundDecides) {
  // Sky above the blob's top row, wall below: about a third of the surround is the colour's sky.
  const int rows = kCentre - 2;
  const double share = SurroundSkyShare(rows);
  ASSERT_GT(share, 0.2);
  ASSERT_LT(share, 0.45);
  const Image im = MakeImage(rows);
  const auto below = RingTaken(im, Options(true, share - 0.02));
  EXPECT_EQ(below.first, below.second);
  EXPECT_EQ(RingTaken(im, Options(true, share + 0.02)).first, 0);
}

TEST(SunGlare, ARefusedBlobMayStillBeClippedSkyByItsVotes) {
  // The wall refused as dark but plausibly sky by every check: the votes call the surround sky,
  // so the per-blob clipped-sky test takes the ring; a warm wall votes not sky and it does not.
  const auto grey = RingTaken(MakeImage(0), Options(true, 0.1, /*clipped_sky=*/true));
  EXPECT_EQ(grey.first, grey.second);
  EXPECT_EQ(RingTaken(MakeImage(0, /*warm_wall=*/true), Options(true, 0.1, /*clipped_sky=*/true)).first, 0);
}

TEST(SunGlare, WithoutASurroundTheSunsExplanationStands) {
  // Fewer surround pixels than bloom_surround_min_pixels (a clip between modelled roofs): no
  // evidence against the blob, so even in a refused wall the sun explains its ring.
  const Image im = MakeImage(/*sky_rows_end=*/0);
  FusionOptions options = Options(true);
  options.city_only.bloom_surround_min_pixels = 10000;
  const auto [taken, ring] = RingTaken(im, options);
  EXPECT_EQ(taken, ring);
}

// Two one-pixel glints 6 px apart in a refused wall, 5 deg from the sun: their rings (radius 4)
// touch, so they are one cluster, and each has about half of the cluster's surround.
struct TwoGlints {
  Image im;
  int ring = 0, surround = 0;  // the cluster's ring and surround pixels, by the definition
};

TwoGlints MakeTwoGlints() {
  TwoGlints t;
  Image& im = t.im;
  im.colour.width_px = im.geometry.width_px = kSize;
  im.colour.height_px = im.geometry.height_px = kSize;
  im.geometry.open_sky_city_only = true;
  im.radiance.rgb.assign(3 * kSize * kSize, 1.0f);
  const int glints[2][2] = {{kCentre - 3, kCentre}, {kCentre + 3, kCentre}};
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      int d2 = 1 << 30;
      for (const auto& g : glints) d2 = std::min(d2, (x - g[0]) * (x - g[0]) + (y - g[1]) * (y - g[1]));
      const R reason = d2 == 0 ? R::kOverexposed : d2 <= kRadius * kRadius ? R::kBloom : R::kDark;
      t.ring += reason == R::kBloom ? 1 : 0;
      t.surround += reason == R::kDark && d2 <= (kRadius + kSurround) * (kRadius + kSurround) ? 1 : 0;
      im.colour.labels.push_back(static_cast<std::uint8_t>(L::kNotSky));
      im.colour.reasons.push_back(static_cast<std::uint8_t>(reason));
      im.geometry.labels.push_back(static_cast<std::uint8_t>(G::kOpenSky));
    }
  }
  im.sun_deg.assign(kSize * kSize, 5.0f);
  return t;
}

int BloomTaken(const Image& im, FusionOptions o) {
  o.sun_angle_deg = im.sun_deg;
  const SkyMask m = FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, o);
  int taken = 0;
  for (std::size_t i = 0; i < m.labels.size(); ++i) {
    taken += static_cast<R>(im.colour.reasons[i]) == R::kBloom && m.labels[i] == static_cast<std::uint8_t>(L::kSkyNotMeasured);
  }
  return taken;
}

TEST(SunGlare, AGlintWithoutASurroundOfItsOwnIsJudgedByItsCluster) {
  const TwoGlints t = MakeTwoGlints();
  ASSERT_GT(t.surround, 100);
  FusionOptions options = Options(true);
  // Neither glint has three quarters of the cluster's surround, the cluster has all of it: the
  // cluster's wall refuses both rings.
  options.city_only.bloom_surround_min_pixels = static_cast<std::size_t>(0.75 * t.surround);
  EXPECT_EQ(BloomTaken(t.im, options), 0);
  // Twice what the cluster has (the code's distance transform is within a few hundredths of a
  // pixel of the L2 distance, so a few pixels at the edge may differ): no evidence, the sun
  // explains both rings.
  options.city_only.bloom_surround_min_pixels = static_cast<std::size_t>(2 * t.surround);
  EXPECT_EQ(BloomTaken(t.im, options), t.ring);
  // The rule off: session 9's rule, both rings taken.
  EXPECT_EQ(BloomTaken(t.im, Options(false)), t.ring);
}

TEST(SunGlare, AWallTheModelKnowsAndLidarLabelsAreUnchanged) {
  // The blob on a modelled wall: the geometry explains it, whatever surrounds it.
  Image im = MakeImage(0);
  for (std::size_t i = 0; i < im.geometry.labels.size(); ++i) {
    if (InBlob(static_cast<int>(i % kSize), static_cast<int>(i / kSize))) {
      im.geometry.labels[i] = static_cast<std::uint8_t>(G::kBuilding);
    }
  }
  const auto wall = RingTaken(im, Options(true));
  EXPECT_EQ(wall.first, wall.second);
  // With lidar the city-only rules do not run: the ring is the open sky's, as the colour allows.
  const Image lidar = MakeImage(0, false, /*city_only=*/false);
  const auto on = RingTaken(lidar, Options(true)), off = RingTaken(lidar, Options(false));
  EXPECT_EQ(on, off);
  EXPECT_EQ(on.first, on.second);
}

// The sun's disc: the pixels within `disc_px` of (5, 5) are at 0.1 deg from the sun, the rest
// as MakeImage (5 deg); `disc_clipped` overexposes them (a visible sun) or leaves them as the
// refused wall (the sun hidden behind a wall the model lacks).
Image WithSunDisc(Image im, int disc_px, bool disc_clipped) {
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      if ((x - 5) * (x - 5) + (y - 5) * (y - 5) > disc_px * disc_px) continue;
      const std::size_t i = static_cast<std::size_t>(y * kSize + x);
      im.sun_deg[i] = 0.1f;
      if (disc_clipped) {
        im.colour.labels[i] = static_cast<std::uint8_t>(L::kNotSky);
        im.colour.reasons[i] = static_cast<std::uint8_t>(R::kOverexposed);
      }
    }
  }
  return im;
}

TEST(SunDisc, AHiddenSunExplainsNoGlareInItsImage) {
  // The glint 5 deg from a sun whose disc is in the frame, under the model's open sky, unclipped.
  FusionOptions options = Options(false);
  options.city_only.sun_disc_must_clip = true;
  const Image hidden = WithSunDisc(MakeImage(kSize), 1, /*disc_clipped=*/false);
  EXPECT_EQ(RingTaken(hidden, options).first, 0);
  // Off: session 9's rule takes it.
  const auto off = RingTaken(hidden, Options(false));
  EXPECT_EQ(off.first, off.second);
  // The disc clipped (the sun in sight), or out of the frame: the ring is taken.
  for (const Image& im : {WithSunDisc(MakeImage(kSize), 1, /*disc_clipped=*/true), MakeImage(kSize)}) {
    const auto [taken, ring] = RingTaken(im, options);
    EXPECT_EQ(taken, ring);
  }
}

TEST(SunDisc, ADiscBehindAModelledWallSaysNothing) {
  // The disc's pixels labelled building: the model explains what hides the sun; the rule is
  // about open sky only, so the glint keeps the sun's explanation.
  Image im = WithSunDisc(MakeImage(kSize), 1, /*disc_clipped=*/false);
  for (std::size_t i = 0; i < im.sun_deg.size(); ++i) {
    if (im.sun_deg[i] < 1.0f) im.geometry.labels[i] = static_cast<std::uint8_t>(G::kBuilding);
  }
  FusionOptions options = Options(false);
  options.city_only.sun_disc_must_clip = true;
  const auto [taken, ring] = RingTaken(im, options);
  EXPECT_EQ(taken, ring);
}

TEST(SunGlare, TheShareIsChecked) {
  const Image im = MakeImage(kSize);
  for (double bad : {-0.1, 1.1, std::nan("")}) {
    FusionOptions options = Options(true, bad);
    EXPECT_THROW(FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, options), InputError) << bad;
  }
}

}  // namespace
}  // namespace skydome
