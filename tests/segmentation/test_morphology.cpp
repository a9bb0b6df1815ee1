// Morphology: a 3x3 detection among walls goes, a large sky region stays untouched; the disc
// kernel is the closed form dx^2 + dy^2 <= r^2.
#include <gtest/gtest.h>

#include "skydome/core/error.hpp"
#include "skydome/segmentation/morphology.hpp"

namespace skydome {
namespace {

constexpr int kW = 200, kH = 150;

std::vector<std::uint8_t> Scene() {
  // Sky over the top 60 rows, walls below, a 3x3 window reflection at (100, 110).
  std::vector<std::uint8_t> sky(kW * kH, 0);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < kW; ++x) sky[y * kW + x] = 1;
  for (int y = 109; y <= 111; ++y)
    for (int x = 99; x <= 101; ++x) sky[y * kW + x] = 1;
  return sky;
}

int Count(const std::vector<std::uint8_t>& set, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += set[y * kW + x] != 0;
  return n;
}

TEST(Morphology, DiscKernelIsTheClosedForm) {
  for (int r : {0, 1, 2, 4}) {
    const auto disc = DiscKernel(r);
    const int size = 2 * r + 1;
    ASSERT_EQ(disc.size(), static_cast<std::size_t>(size * size));
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x)
        EXPECT_EQ(disc[y * size + x], (x - r) * (x - r) + (y - r) * (y - r) <= r * r ? 1 : 0);
  }
  EXPECT_THROW(DiscKernel(-1), InputError);
}

TEST(Morphology, DefaultsRemoveASmallBlobAndKeepTheSky) {
  std::vector<std::uint8_t> sky = Scene();
  FilterSkyMorphology(sky, kW, kH, MorphologyOptions{});
  EXPECT_EQ(Count(sky, 90, 100, 110, 120), 0);
  EXPECT_EQ(Count(sky, 0, 0, kW, 60), kW * 60);  // untouched, corners and frame edge included
  EXPECT_EQ(Count(sky, 0, 60, kW, kH), 0);
}

TEST(Morphology, ComponentSizeAloneRemovesTheBlob) {
  std::vector<std::uint8_t> sky = Scene();
  MorphologyOptions options;
  options.opening_radius_px = 0;
  options.min_component_fraction = 10.0 / (kW * kH);  // 9 pixels < 10
  FilterSkyMorphology(sky, kW, kH, options);
  EXPECT_EQ(Count(sky, 90, 100, 110, 120), 0);
  EXPECT_EQ(Count(sky, 0, 0, kW, 60), kW * 60);
  sky = Scene();
  options.min_component_fraction = 9.0 / (kW * kH);  // 9 pixels are not fewer than 9
  FilterSkyMorphology(sky, kW, kH, options);
  EXPECT_EQ(Count(sky, 90, 100, 110, 120), 9);
}

TEST(Morphology, OpeningRemovesThinLines) {
  std::vector<std::uint8_t> sky(kW * kH, 0);
  for (int x = 20; x < 180; ++x) sky[100 * kW + x] = 1;  // a one-pixel line, 160 long
  MorphologyOptions options;
  options.min_component_fraction = 0.0;
  options.opening_radius_px = 1;
  FilterSkyMorphology(sky, kW, kH, options);
  EXPECT_EQ(Count(sky, 0, 0, kW, kH), 0);
}

TEST(Morphology, ClosingFillsANarrowGap) {
  std::vector<std::uint8_t> set(kW * kH, 0);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < kW; ++x) set[y * kW + x] = (x == 100) ? 0 : 1;  // a one-pixel pole
  const auto closed = CloseSet(set, kW, kH, 2);
  // Filled but for its lowest pixel, an open notch the disc cannot enter from below.
  EXPECT_EQ(Count(closed, 0, 0, kW, 59), kW * 59);
  EXPECT_EQ(Count(closed, 0, 59, kW, 60), kW - 1);
  EXPECT_EQ(Count(closed, 0, 60, kW, kH), 0);
}

TEST(Morphology, KeepLargeComponentsJoinsDiagonalsAndKeepsTheInput) {
  // Two 2 x 2 blocks touching at a corner are one 8-connected component of 8 pixels: kept at 8,
  // gone at 9. A lone pixel of value 7 counts as set and comes back as 1. The input is not touched.
  std::vector<std::uint8_t> set(kW * kH, 0);
  for (int y = 10; y < 12; ++y)
    for (int x = 10; x < 12; ++x) set[y * kW + x] = 1, set[(y + 2) * kW + x + 2] = 1;
  set[100 * kW + 100] = 7;
  const auto kept8 = KeepLargeComponents(set, kW, kH, 8.0);
  EXPECT_EQ(Count(kept8, 0, 0, kW, kH), 8);
  EXPECT_EQ(Count(KeepLargeComponents(set, kW, kH, 9.0), 0, 0, kW, kH), 0);
  const auto all = KeepLargeComponents(set, kW, kH, 1.0);  // every component has 1 pixel or more
  EXPECT_EQ(Count(all, 0, 0, kW, kH), 9);
  EXPECT_EQ(all[100 * kW + 100], 1);
  EXPECT_EQ(set[100 * kW + 100], 7);
  EXPECT_THROW(KeepLargeComponents(set, kW, kH, -1.0), InputError);
  EXPECT_THROW(KeepLargeComponents(set, kW, kH - 1, 8.0), InputError);
}

TEST(Morphology, BadInput) {
  std::vector<std::uint8_t> sky(10, 1);
  EXPECT_THROW(FilterSkyMorphology(sky, 3, 3, {}), InputError);
  MorphologyOptions options;
  options.min_component_fraction = 2.0;
  EXPECT_THROW(FilterSkyMorphology(sky, 10, 1, options), InputError);
  options = {};
  options.opening_radius_px = -1;
  EXPECT_THROW(options.Check(), InputError);
  std::vector<std::uint8_t> empty;
  EXPECT_NO_THROW(FilterSkyMorphology(empty, 0, 0, {}));
}

}  // namespace
}  // namespace skydome
