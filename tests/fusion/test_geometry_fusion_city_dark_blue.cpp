// The dark blue sky under a city model's open sky (FusionOptions::CityOnly::dark_blue_sky) on
// hand-made images whose answer follows from their construction: a clipped cloud sets the
// reference (its stored 10 counts in the city-only median), blue sky beside it at a third of that
// fails the 0.7 share and is taken by the rule; a grey wall, a wall lit by the blue sky alone
// (below 0.2 of the reference) and a pane of glass smaller than 1 % of the image are not; blue
// bloom is taken as sky not measured; with the lidar's labels the mask is the same with the rule
// on or off.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "../../fusion/src/city_dark_blue.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_fusion.hpp"

namespace skydome {
namespace {

using L = MaskLabel;
using R = MaskReason;
using G = GeometryLabel;
using Rgb = std::array<float, 3>;

struct Pixel {
  G geometry = G::kOpenSky;
  R reason = R::kDark;  // the colour said not sky, for this reason (kNone: the colour said cloud)
  Rgb rgb{1.0f, 1.0f, 1.0f};
};

struct Image {
  SkyMask colour;
  GeometryLabels geometry;
  LinearImage radiance;
};

constexpr int kW = 100, kH = 50;  // 5000 pixels: 1 % is 50

Image MakeImage(const std::function<Pixel(int, int)>& at, bool city_only = true) {
  Image im;
  im.colour.width_px = im.geometry.width_px = kW;
  im.colour.height_px = im.geometry.height_px = kH;
  im.geometry.open_sky_city_only = city_only;
  im.radiance = LinearImage(kW, kH);
  im.radiance.rgb.clear();
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const Pixel p = at(x, y);
      im.colour.labels.push_back(static_cast<std::uint8_t>(p.reason == R::kNone ? L::kCloud : L::kNotSky));
      im.colour.reasons.push_back(static_cast<std::uint8_t>(p.reason));
      im.geometry.labels.push_back(static_cast<std::uint8_t>(p.geometry));
      im.radiance.rgb.insert(im.radiance.rgb.end(), p.rgb.begin(), p.rgb.end());
    }
  }
  return im;
}

SkyMask Fuse(const Image& im, bool rule = true, FusionCounts* counts = nullptr) {
  FusionOptions o;
  o.city_only.dark_blue_sky = rule;
  return FuseSkyMask(im.colour, im.geometry, counts, &im.radiance, o);
}

// The pixels taken as sky, measured or not (the rule's are sky not measured).
std::size_t Taken(const SkyMask& m) {
  return m.SkyCount() + m.label_counts[static_cast<int>(MaskLabel::kSkyNotMeasured)];
}

std::size_t SkyIn(const SkyMask& m, int x0, int x1, int y0 = 0, int y1 = kH) {
  std::size_t n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += IsSky(m.LabelAt(x, y)) ? 1 : 0;
  }
  return n;
}

// The left 60 columns a clipped cloud stored at 10 (3000 of the 5000 open-sky pixels: the
// censored median is 10, the share's bar 7, the rule's floor 2); the right 40 columns `right`.
Image CloudBeside(const Pixel& right, bool city_only = true) {
  return MakeImage(
      [&](int x, int) { return x < 60 ? Pixel{G::kOpenSky, R::kOverexposed, {10.0f, 10.0f, 10.0f}} : right; },
      city_only);
}

// Blue sky at a third of the clipped cloud: warmth (1 - 3.3) / 3.3 = -0.70, blue the brightest
// channel (its chroma 0.70 is allowed), 3.3 below the bar 7 and above the floor 2.
const Rgb kDarkBlue{1.0f, 2.0f, 3.3f};

TEST(CityDarkBlueSky, DarkBlueSkyBesideAClippedCloudIsTaken) {
  const Image im = CloudBeside({G::kOpenSky, R::kDark, kDarkBlue});
  FusionCounts counts;
  const SkyMask fused = Fuse(im, true, &counts);
  EXPECT_EQ(SkyIn(fused, 60, kW), 2000u);
  EXPECT_EQ(SkyIn(fused, 0, 60), 0u);  // the clip stays out
  EXPECT_EQ(counts.city_only_dark_blue, 2000u);
  EXPECT_EQ(fused.LabelAt(80, 20), L::kSkyNotMeasured);  // sky, out of the fit: the model alone vouches
  EXPECT_EQ(Taken(Fuse(im, false)), 0u);    // session 10: below the share, refused
  // Eq. 1 failed it by its ratio instead: the same (a blue pixel's ratio is below the relaxed bar).
  EXPECT_EQ(SkyIn(Fuse(CloudBeside({G::kOpenSky, R::kColour, kDarkBlue})), 60, kW), 2000u);
}

TEST(CityDarkBlueSky, WithTheLidarsLabelsTheMaskIsTheSameOnOrOff) {
  // The lidar's reference leaves the clip out (median 3.3): the blue passes the share anyway;
  // the rule never runs, so on and off give the same mask, pixel for pixel.
  for (const Rgb& rgb : {kDarkBlue, Rgb{1.0f, 1.0f, 1.0f}, Rgb{0.3f, 0.6f, 1.0f}}) {
    const Image im = CloudBeside({G::kOpenSky, R::kDark, rgb}, /*city_only=*/false);
    const SkyMask on = Fuse(im, true), off = Fuse(im, false);
    EXPECT_EQ(on.labels, off.labels);
    EXPECT_EQ(on.reasons, off.reasons);
  }
}

TEST(CityDarkBlueSky, AGreyOrWarmDarkWallIsNot) {
  // Grey at the same brightness (warmth 0): the shaded wall of a building the model lacks.
  EXPECT_EQ(Taken(Fuse(CloudBeside({G::kOpenSky, R::kDark, {3.3f, 3.3f, 3.3f}}))), 0u);
  // The warmth's edge: (2.13 - 3) / 3 = -0.29 is not blue enough, (2.07 - 3) / 3 = -0.31 is.
  EXPECT_EQ(Taken(Fuse(CloudBeside({G::kOpenSky, R::kDark, {2.13f, 2.5f, 3.0f}}))), 0u);
  EXPECT_EQ(Taken(Fuse(CloudBeside({G::kOpenSky, R::kDark, {2.07f, 2.5f, 3.0f}}))), 2000u);
}

TEST(CityDarkBlueSky, AWallLitByTheBlueSkyAloneIsTooDark) {
  // A wall in the street's shade is lit by the sky alone and is as blue as it, but at its albedo
  // times the sky's share of its view: far below the sky. The floor is 0.2 x 10 = 2.
  EXPECT_EQ(Taken(Fuse(CloudBeside({G::kOpenSky, R::kDark, {0.3f, 0.6f, 1.0f}}))), 0u);
  EXPECT_EQ(Taken(Fuse(CloudBeside({G::kOpenSky, R::kDark, {0.57f, 1.14f, 1.9f}}))), 0u);
  EXPECT_EQ(Taken(Fuse(CloudBeside({G::kOpenSky, R::kDark, {0.63f, 1.26f, 2.1f}}))), 2000u);
}

TEST(CityDarkBlueSky, APaneOfGlassMirroringTheSkyIsSmall) {
  // The right 40 columns are a warm wall the model lacks (warmth 0.5: refused by the colour),
  // with one pane of blue glass, w x 7. 7 x 7 = 49 < 50 pixels (1 % of the image): not taken;
  // 8 x 7 = 56: a region of the sky's size for this image, taken.
  for (int w : {7, 8}) {
    const Image im = MakeImage([w](int x, int y) {
      if (x < 60) return Pixel{G::kOpenSky, R::kOverexposed, {10.0f, 10.0f, 10.0f}};
      if (x >= 70 && x < 70 + w && y >= 20 && y < 27) return Pixel{G::kOpenSky, R::kDark, kDarkBlue};
      return Pixel{G::kOpenSky, R::kColour, {3.0f, 2.0f, 1.5f}};
    });
    EXPECT_EQ(Taken(Fuse(im)), w == 7 ? 0u : 56u) << w;
  }
}

TEST(CityDarkBlueSky, NotInAnImageWhoseOpenSkyIsFarDarkerThanItsWalls) {
  // 600 modelled wall pixels at 100 (their median; the open sky's reference 10 is 0.1 of it,
  // below 0.15): the whole image's open sky is left to the colour, the blue too.
  const Image im = MakeImage([](int x, int y) {
    if (y < 6) return Pixel{G::kBuilding, R::kDark, {100.0f, 100.0f, 100.0f}};
    if (x < 60) return Pixel{G::kOpenSky, R::kOverexposed, {10.0f, 10.0f, 10.0f}};
    return Pixel{G::kOpenSky, R::kDark, kDarkBlue};
  });
  FusionCounts counts;
  EXPECT_EQ(Taken(Fuse(im, true, &counts)), 0u);
  EXPECT_TRUE(counts.city_only_darker_than_walls);
}

TEST(CityDarkBlueSky, BlueBloomIsTakenAsSkyNotMeasuredWhateverItsSource) {
  // The right 40 columns bloom (a clipped neighbour's spill), blue. Dark (3.3 < 7): the share
  // refused it; bright (8) with every pixel 90 deg from the sun: the glare's source is not
  // explained (CityOnly::bloom_needs_source) and the source rule refused it. Either way a blue
  // ring pixel in a region of the sky's size is taken, as sky not measured (its values are not
  // the sky's); with dark_blue_bloom off, or grey, it is not.
  const std::vector<float> far_from_sun(kW * kH, 90.0f);
  for (const Rgb& rgb : {kDarkBlue, Rgb{2.4f, 4.8f, 8.0f}}) {
    const Image im = CloudBeside({G::kOpenSky, R::kBloom, rgb});
    FusionOptions o;
    o.sun_angle_deg = far_from_sun;
    FusionCounts counts;
    const SkyMask fused = FuseSkyMask(im.colour, im.geometry, &counts, &im.radiance, o);
    EXPECT_EQ(SkyIn(fused, 60, kW), 2000u) << rgb[2];
    EXPECT_EQ(fused.LabelAt(80, 20), L::kSkyNotMeasured);
    EXPECT_EQ(fused.ReasonAt(80, 20), R::kBloom);
    EXPECT_EQ(counts.made_sky_not_measured, 2000u);
    o.city_only.dark_blue_bloom = false;
    EXPECT_EQ(Taken(FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, o)), 0u) << rgb[2];
    o.city_only.dark_blue_bloom = true;
    o.city_only.dark_blue_sky = false;  // the rule's switch turns both off
    EXPECT_EQ(Taken(FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, o)), 0u) << rgb[2];
  }
  EXPECT_EQ(Taken(Fuse(CloudBeside({G::kOpenSky, R::kBloom, {3.3f, 3.3f, 3.3f}}))), 0u);
}

TEST(CityDarkBlueSky, TheUnknownIsNotACandidate) {
  EXPECT_EQ(SkyIn(Fuse(CloudBeside({G::kUnknown, R::kDark, kDarkBlue})), 60, kW), 0u);
}

TEST(CityDarkBlueSky, DarkBlueSkyDirectly) {
  // 4 x 1 candidates, reference 10: blue at 3 (taken), blue at 1.5 (too dark), grey at 3, and a
  // blue non-candidate; a component share of 0 keeps any component.
  LinearImage rad(4, 1);
  rad.rgb = {1, 2, 3, 0.5f, 1, 1.5f, 3, 3, 3, 1, 2, 3};
  const fusion_internal::DarkBlueSkyOptions any{-0.3, 0.2, 0.0};
  const std::array<double, 3> wb{1.0, 1.0, 1.0};
  EXPECT_EQ(fusion_internal::DarkBlueSky({1, 1, 1, 0}, 4, 1, rad, wb, 10.0, any),
            (std::vector<std::uint8_t>{1, 0, 0, 0}));
  // The white balance is applied first: red x 3 makes the first pixel grey.
  EXPECT_EQ(fusion_internal::DarkBlueSky({1, 1, 1, 0}, 4, 1, rad, {3.0, 1.5, 1.0}, 10.0, any),
            (std::vector<std::uint8_t>{0, 0, 0, 0}));
  // No reference: none.
  EXPECT_EQ(fusion_internal::DarkBlueSky({1, 1, 1, 1}, 4, 1, rad, wb, std::nan(""), any),
            (std::vector<std::uint8_t>{0, 0, 0, 0}));
  // A component of 1 pixel at share 0.5 of 4 pixels (2): dropped.
  EXPECT_EQ(fusion_internal::DarkBlueSky({1, 1, 1, 0}, 4, 1, rad, wb, 10.0, {-0.3, 0.2, 0.5}),
            (std::vector<std::uint8_t>{0, 0, 0, 0}));
  EXPECT_THROW(fusion_internal::DarkBlueSky({1, 1, 1}, 4, 1, rad, wb, 10.0, any), InputError);
}

TEST(CityDarkBlueSky, TheKnobsAreRangeChecked) {
  const Image im = CloudBeside({G::kOpenSky, R::kDark, kDarkBlue});
  auto fuse = [&](const std::function<void(FusionOptions::CityOnly&)>& set) {
    FusionOptions o;
    set(o.city_only);
    return FuseSkyMask(im.colour, im.geometry, nullptr, &im.radiance, o);
  };
  EXPECT_THROW(fuse([](auto& c) { c.dark_blue_max_warmth = -1.5; }), InputError);
  EXPECT_THROW(fuse([](auto& c) { c.dark_blue_min_relative_brightness = -0.1; }), InputError);
  EXPECT_THROW(fuse([](auto& c) { c.dark_blue_min_component_fraction = 1.5; }), InputError);
  EXPECT_THROW(fuse([](auto& c) { c.dark_blue_min_component_fraction = std::nan(""); }), InputError);
  // Share 1: only a whole-image region; the blue is 40 % of it.
  EXPECT_EQ(Taken(fuse([](auto& c) { c.dark_blue_min_component_fraction = 1.0; })), 0u);
}

}  // namespace
}  // namespace skydome
