// City model alone: the ring of an overexposed blob far from the sun under the model's open sky
// is taken when the blob sits in sky (FusionOptions::CityOnly::bloom_sky_surround): clipped sky
// keeps its ring, a glint on a wall the model lacks loses it. Hand-made images: grey sky, a
// warm wall-coloured patch (eq. 1's ratio fails, implausible as sky), 3 x 3 blobs, bloom radius
// 4, surround width 4; the ring is the colour's disc, known exactly.
#include <gtest/gtest.h>

#include <array>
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

constexpr int kRadius = 4;

struct Scene {
  int width = 41, height = 41;
  std::vector<std::pair<int, int>> blob_centres{{20, 20}};  // 3 x 3 blobs
  std::function<bool(int, int)> wall = [](int, int) { return false; };  // wall-coloured pixels
};

bool InBlob(const Scene& s, int x, int y) {
  for (const auto& [cx, cy] : s.blob_centres) {
    if (std::abs(x - cx) <= 1 && std::abs(y - cy) <= 1) return true;
  }
  return false;
}

// Within kRadius (a disc, centre to centre) of a blob pixel, not in one: the colour's bloom.
bool InRing(const Scene& s, int x, int y) {
  if (InBlob(s, x, y)) return false;
  for (int dy = -kRadius; dy <= kRadius; ++dy) {
    for (int dx = -kRadius; dx <= kRadius; ++dx) {
      if (dx * dx + dy * dy <= kRadius * kRadius && InBlob(s, x + dx, y + dy)) return true;
    }
  }
  return false;
}

struct Image {
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance;
  std::vector<float> sun_deg;
};

// Open sky from the city model alone everywhere, 90 deg from the sun (session 9's rule explains
// no blob). Sky grey (cloud); a wall pixel warm and failing eq. 1's ratio; the ring grey (glare).
Image Make(const Scene& s) {
  Image im;
  im.radiance = LinearImage(s.width, s.height);
  im.radiance.rgb.clear();
  im.colour.width_px = im.geometry.width_px = s.width;
  im.colour.height_px = im.geometry.height_px = s.height;
  im.geometry.open_sky_city_only = true;
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const bool wall = !InBlob(s, x, y) && !InRing(s, x, y) && s.wall(x, y);
      const R reason = InBlob(s, x, y) ? R::kOverexposed : InRing(s, x, y) ? R::kBloom : wall ? R::kColour : R::kNone;
      im.colour.labels.push_back(static_cast<std::uint8_t>(reason == R::kNone ? L::kCloud : L::kNotSky));
      im.colour.reasons.push_back(static_cast<std::uint8_t>(reason));
      im.geometry.labels.push_back(static_cast<std::uint8_t>(G::kOpenSky));
      const std::array<float, 3> rgb = wall ? std::array<float, 3>{1.0f, 0.7f, 0.4f} : std::array<float, 3>{1, 1, 1};
      for (float c : rgb) im.radiance.rgb.push_back(c);
    }
  }
  im.sun_deg.assign(static_cast<std::size_t>(s.width * s.height), 90.0f);
  return im;
}

FusionOptions Options(const Image& im) {
  FusionOptions o;
  o.bloom_radius_px = kRadius;
  o.city_only.bloom_surround_px = 4;
  o.city_only.vote_min_share = 0.0;  // the neighbourhood vote is tested on its own
  o.sun_angle_deg = im.sun_deg;
  return o;
}

// Ring pixels taken (sky not measured), the ring's size, and whether any pixel outside the ring
// became sky not measured.
struct Taken {
  int taken = 0, ring = 0;
  bool outside = false;
};
Taken RingTaken(const Scene& s, const SkyMask& m) {
  Taken t;
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const bool not_measured = m.LabelAt(x, y) == L::kSkyNotMeasured;
      if (!InRing(s, x, y)) {
        t.outside = t.outside || not_measured;
        continue;
      }
      ++t.ring;
      t.taken += not_measured ? 1 : 0;
    }
  }
  return t;
}

Taken FuseScene(const Scene& s, const std::function<void(FusionOptions&)>& tweak = {}) {
  const Image im = Make(s);
  FusionOptions o = Options(im);
  if (tweak) tweak(o);
  return RingTaken(s, FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, o));
}

TEST(BloomRingSource, AClippedCloudInSkyKeepsItsRingToTheDiscsRadius) {
  const Scene s;
  const Taken t = FuseScene(s);
  // The 3 x 3 blob grown by the lattice disc of radius 4, rows by their offset from the blob's:
  // 0 (3 rows): x within 1 + 4 -> 11; 1 and 2 (2 rows each): 1 + floor(sqrt(16 - dy^2)) = 4 -> 9;
  // 3 (2 rows): 1 + 2 -> 7; 4 (2 rows): 1 + 0 -> 3. 33 + 36 + 14 + 6 = 89, less the blob's 9.
  EXPECT_EQ(t.ring, 80);
  EXPECT_EQ(t.taken, t.ring);
  EXPECT_FALSE(t.outside);
}

TEST(BloomRingSource, AGlintOnAWallColouredPatchLosesItsRing) {
  Scene s;
  s.wall = [](int x, int y) { return std::abs(x - 20) <= 12 && std::abs(y - 20) <= 12; };
  const Taken t = FuseScene(s);
  EXPECT_GT(t.ring, 40);
  EXPECT_EQ(t.taken, 0);
}

TEST(BloomRingSource, HalfWallHalfSkyIsDecidedByTheShare) {
  // The wall covers the surround's left of the blob's centre column: the sky share is just over
  // a half (the centre column and the right are sky).
  Scene s;
  s.wall = [](int x, int) { return x < 20; };
  EXPECT_EQ(FuseScene(s).taken, 0);  // default 0.95
  const auto at = [&](double share) {
    return FuseScene(s, [share](FusionOptions& o) { o.city_only.bloom_surround_min_sky_share = share; });
  };
  const Taken low = at(0.5), high = at(0.6);
  EXPECT_EQ(low.taken, low.ring);
  EXPECT_EQ(high.taken, 0);
}

TEST(BloomRingSource, EachBlobIsJudgedByItsOwnSurround) {
  // A cloud at the left in sky, a glint at the right in a wall patch: only the first ring.
  Scene s;
  s.width = 61;
  s.blob_centres = {{12, 20}, {46, 20}};
  s.wall = [](int x, int y) { return x >= 34 && std::abs(y - 20) <= 12; };
  const Image im = Make(s);
  const SkyMask m = FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, Options(im));
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      if (!InRing(s, x, y)) continue;
      EXPECT_EQ(m.LabelAt(x, y) == L::kSkyNotMeasured, x < 30) << x << "," << y;
    }
  }
}

TEST(BloomRingSource, ABlobTouchingTheImageEdgeIsJudgedByTheSurroundInTheImage) {
  Scene s;
  s.blob_centres = {{1, 1}};  // in the corner: the ring and the surround are quarter discs
  Taken t = FuseScene(s);
  EXPECT_GT(t.ring, 15);
  EXPECT_EQ(t.taken, t.ring);
  s.wall = [](int x, int y) { return x < 15 && y < 15; };
  t = FuseScene(s);
  EXPECT_EQ(t.taken, 0);
}

TEST(BloomRingSource, ABlobCoveringMostOfTheImageHasNoSurroundAndLosesItsRing) {
  // Overexposed but a border 3 px wide, within the bloom radius: all ring, nothing beyond it.
  Scene s;
  s.blob_centres.clear();
  const std::vector<int> at = {4, 7, 10, 13, 16, 19, 22, 25, 28, 31, 34, 36};  // 3 .. 37 covered
  for (int y : at) {
    for (int x : at) s.blob_centres.emplace_back(x, y);
  }
  const Taken t = FuseScene(s);
  EXPECT_GT(t.ring, 400);
  EXPECT_EQ(t.taken, 0);
}

TEST(BloomRingSource, TooLittleSurroundForItsRingGivesNoVerdict) {
  // The model calls building all but two rows of sky 5 and 6 px below the blob: of them, those
  // within 8 px (bloom radius + surround width) of the blob count, 15 + 13 = 28 >= 16, but
  // under half the ring's 80.
  const Scene s;
  Image im = Make(s);
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      if (InBlob(s, x, y) || InRing(s, x, y) || y == 26 || y == 27) continue;
      im.geometry.labels[static_cast<std::size_t>(y * s.width + x)] = static_cast<std::uint8_t>(G::kBuilding);
    }
  }
  FusionOptions o = Options(im);
  o.city_only.min_sky_to_wall = 0.0;
  Taken t = RingTaken(s, FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, o));
  EXPECT_EQ(t.ring, 80);
  EXPECT_EQ(t.taken, 0);
  o.city_only.bloom_surround_min_coverage = 0.25;  // 20 <= 28
  t = RingTaken(s, FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, o));
  EXPECT_EQ(t.taken, t.ring);
}

TEST(BloomRingSource, OffItIsSessionNinesRuleAndNoBlobChangesAnything) {
  const Scene s;
  EXPECT_EQ(FuseScene(s, [](FusionOptions& o) { o.city_only.bloom_sky_surround = false; }).taken, 0);
  Scene none;
  none.blob_centres.clear();
  const Taken t = FuseScene(none);
  EXPECT_EQ(t.ring, 0);
  EXPECT_FALSE(t.outside);
}

TEST(BloomRingSource, TheRingDoesNotCountInTheNeighbourhoodVote) {
  // Vote on (3 x 3 window, a third): a ring pixel is taken only where its window holds a pixel
  // beyond the ring (sky), none of the ring's own: those next to the surround (8-neighbours).
  const Scene s;
  const Image im = Make(s);
  FusionOptions o = Options(im);
  o.city_only.vote_radius_px = 1;
  o.city_only.vote_min_share = 1.0 / 3.0;
  const SkyMask m = FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, o);
  int near = 0, far = 0;
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      if (!InRing(s, x, y)) continue;
      bool sees_sky = false;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          sees_sky = sees_sky || (!InRing(s, x + dx, y + dy) && !InBlob(s, x + dx, y + dy));
        }
      }
      (sees_sky ? near : far) += 1;
      EXPECT_EQ(m.LabelAt(x, y) == L::kSkyNotMeasured, sees_sky) << x << "," << y;
    }
  }
  EXPECT_GT(near, 0);
  EXPECT_GT(far, 0);
}

TEST(BloomRingSource, ItsKnobsAreChecked) {
  const Image im = Make(Scene{});
  FusionOptions o = Options(im);
  o.city_only.bloom_surround_px = -1;
  EXPECT_THROW(FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, o), InputError);
  o = Options(im);
  o.city_only.bloom_surround_min_sky_share = 1.5;
  EXPECT_THROW(FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, o), InputError);
  o = Options(im);
  o.city_only.bloom_surround_min_coverage = -0.1;
  EXPECT_THROW(FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, o), InputError);
}

}  // namespace
}  // namespace skydome
