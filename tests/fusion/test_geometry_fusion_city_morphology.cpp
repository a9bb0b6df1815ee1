// City model alone: what the colour's morphology removed is overturned only inside a large
// component of the fused sky (FusionOptions::CityOnly::morphology_min_component_fraction), on
// hand-made images whose answer follows from their construction: a sky-coloured window in a wall
// the model lacks, the corner an opening cuts off a sky region, the rim of a sky region, sky
// speckled among dark sky the fusion overturns, and the share's extremes.
#include <gtest/gtest.h>

#include <functional>

#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;

constexpr int kW = 100, kH = 100;  // 10 000 pixels: the default share 0.01 is 100 of them

// What the colour said of a pixel; every pixel is open sky to the geometry.
enum class Kind {
  kSky,         // the colour's sky (cloud), grey 1
  kDarkSky,     // eq. 1 said dark, grey 1: plausibly sky, overturned by the fusion
  kMorphology,  // passed the colour tests, removed by the morphology, grey 1
  kWall,        // eq. 1 said dark, warm (R - B) / max = 0.4: a wall the model lacks, never sky
};

struct Scene {
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance{kW, kH};
};

Scene Make(const std::function<Kind(int, int)>& kind_at, bool city_only = true) {
  Scene s;
  s.colour.width_px = s.geometry.width_px = kW;
  s.colour.height_px = s.geometry.height_px = kH;
  s.geometry.open_sky_city_only = city_only;
  s.radiance.rgb.clear();
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const Kind k = kind_at(x, y);
      const R reason = k == Kind::kSky ? R::kNone : k == Kind::kMorphology ? R::kMorphology : R::kDark;
      s.colour.labels.push_back(static_cast<std::uint8_t>(k == Kind::kSky ? L::kCloud : L::kNotSky));
      s.colour.reasons.push_back(static_cast<std::uint8_t>(reason));
      s.geometry.labels.push_back(static_cast<std::uint8_t>(G::kOpenSky));
      if (k == Kind::kWall) {
        s.radiance.rgb.insert(s.radiance.rgb.end(), {1.0f, 0.8f, 0.6f});
      } else {
        s.radiance.rgb.insert(s.radiance.rgb.end(), {1.0f, 1.0f, 1.0f});
      }
    }
  }
  return s;
}

SkyMask Fuse(const Scene& s, const FusionOptions& options = {}) {
  return FuseSkyMask(s.colour, s.geometry, nullptr, &s.radiance, options);
}

bool SkyAt(const SkyMask& m, int x, int y) { return IsSky(m.LabelAt(x, y)); }

// A 5 x 5 window mirroring the sky at x 50..54, y 70..74, in a wall that fills the rows below 40.
bool InWindow(int x, int y) { return x >= 50 && x < 55 && y >= 70 && y < 75; }

// A sky region x < 60, y < 40 (the rest wall) whose convex corner an opening of radius 6 cut
// off: the pixels of the 6 x 6 corner square outside the disc of radius 6 that fits in it.
bool CutCorner(int x, int y) {
  if (x < 54 || x >= 60 || y < 34 || y >= 40) return false;
  const int dx = x - 53, dy = y - 33;
  return dx * dx + dy * dy > 36;
}

Kind CornerAndWindow(int x, int y) {
  if (x < 60 && y < 40) return CutCorner(x, y) ? Kind::kMorphology : Kind::kSky;
  return InWindow(x, y) ? Kind::kMorphology : Kind::kWall;
}

int CountCutCorner() {
  int n = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) n += CutCorner(x, y) ? 1 : 0;
  }
  return n;
}

TEST(CityOnlyMorphology, TheCutCornerOfASkyRegionIsSkyAnIsolatedWindowIsNot) {
  // The vote off, so that the component test alone decides: the corner joins the 2 400-pixel
  // region (above 100), the window is a 25-pixel island in its wall (below 100).
  FusionOptions no_vote;
  no_vote.city_only.vote_min_share = 0.0;
  const Scene s = Make(CornerAndWindow);
  const SkyMask fused = Fuse(s, no_vote);
  const int corner = CountCutCorner();
  ASSERT_GT(corner, 5);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) EXPECT_EQ(SkyAt(fused, x, y), x < 60 && y < 40) << x << "," << y;
  }
  EXPECT_EQ(fused.SkyCount(), 60u * 40u);
  EXPECT_EQ(fused.reason_counts[static_cast<int>(R::kMorphology)], 25u);  // the window's, kept
  // Share 0: every candidate, the window too (the rule before; and what the lidar's labels get).
  FusionOptions all = no_vote;
  all.city_only.morphology_min_component_fraction = 0.0;
  EXPECT_EQ(Fuse(s, all).SkyCount(), 60u * 40u + 25u);
  EXPECT_EQ(Fuse(Make(CornerAndWindow, false), no_vote).SkyCount(), 60u * 40u + 25u);
}

TEST(CityOnlyMorphology, WithTheVoteTheWindowStaysNotSkyAndTheRimOfTheSkyIsSky) {
  // Default options. The sky is the rows above 40, full width; the opening took its two bottom
  // rows at x 40..59 (a bump it could not fit in). A rim pixel's 7 x 7 window holds at least 4
  // rows of sky (28 of 49 > 1/3): sky. The window stays not sky: its component is small, so it
  // does not vote, and its wall votes against it.
  const Scene s = Make([](int x, int y) {
    if (y < 40) return (y >= 38 && x >= 40 && x < 60) ? Kind::kMorphology : Kind::kSky;
    return InWindow(x, y) ? Kind::kMorphology : Kind::kWall;
  });
  const SkyMask fused = Fuse(s);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) EXPECT_EQ(SkyAt(fused, x, y), y < 40) << x << "," << y;
  }
  for (int x = 40; x < 60; ++x) EXPECT_EQ(fused.ReasonAt(x, 39), R::kNone);
}

TEST(CityOnlyMorphology, SkySpeckledAmongDarkSkyIsSkyWhereTheColourKeptNone) {
  // Overcast: the colour kept no sky at all, it said dark to the deck above row 40 but for a
  // speckle every 4th pixel of every 4th row that passed and the morphology removed. The deck is
  // overturned as a whole (plausible, the vote holds) and the speckle is in it: all sky. A rule
  // asking for the colour's own sky next to a removal would keep none of the speckle.
  const Scene s = Make([](int x, int y) {
    if (y >= 40) return Kind::kWall;
    return x % 4 == 0 && y % 4 == 0 ? Kind::kMorphology : Kind::kDarkSky;
  });
  const SkyMask fused = Fuse(s);
  EXPECT_EQ(fused.SkyCount(), 100u * 40u);
  for (int y = 0; y < 40; y += 4) {
    for (int x = 0; x < kW; x += 4) EXPECT_TRUE(SkyAt(fused, x, y)) << x << "," << y;
  }
}

TEST(CityOnlyMorphology, TheShareIsTheMorphologysOwnNotFewerThanKeeps) {
  // A lone window of 10 x 10 = 100 pixels, exactly the share: not fewer, so taken; 10 x 9 is
  // fewer: not. Share 1: only a component of the whole image; share above 1 refused.
  FusionOptions no_vote;
  no_vote.city_only.vote_min_share = 0.0;
  for (int rows : {10, 9}) {
    const Scene s = Make([rows](int x, int y) {
      return x >= 20 && x < 30 && y >= 50 && y < 50 + rows ? Kind::kMorphology : Kind::kWall;
    });
    EXPECT_EQ(Fuse(s, no_vote).SkyCount(), rows == 10 ? 100u : 0u) << rows;
  }
  const Scene all_removed = Make([](int, int) { return Kind::kMorphology; });
  FusionOptions one = no_vote;
  one.city_only.morphology_min_component_fraction = 1.0;
  EXPECT_EQ(Fuse(all_removed, one).SkyCount(), static_cast<std::size_t>(kW * kH));
  EXPECT_EQ(Fuse(Make(CornerAndWindow), one).SkyCount(), 60u * 40u - CountCutCorner());
  for (double bad : {-0.01, 1.01}) {
    FusionOptions o;
    o.city_only.morphology_min_component_fraction = bad;
    EXPECT_THROW(Fuse(all_removed, o), InputError) << bad;
  }
}

}  // namespace
}  // namespace skydome
