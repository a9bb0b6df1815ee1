// Distances to the edge of an image's measured sky and the dome weights they give, against a
// brute-force chessboard distance and the ramp's closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/fusion/sky_edge_weights.hpp"
#include "skydome/segmentation/mask_labels.hpp"

namespace skydome {
namespace {

constexpr std::uint8_t kBlue = static_cast<std::uint8_t>(MaskLabel::kBlueSky);
constexpr std::uint8_t kCloud = static_cast<std::uint8_t>(MaskLabel::kCloud);
constexpr std::uint8_t kWall = static_cast<std::uint8_t>(MaskLabel::kNotSky);
constexpr std::uint8_t kBloom = static_cast<std::uint8_t>(MaskLabel::kSkyNotMeasured);

int BruteForce(const std::vector<std::uint8_t>& labels, int w, int h, int x, int y) {
  int best = w + h;
  for (int yy = 0; yy < h; ++yy) {
    for (int xx = 0; xx < w; ++xx) {
      if (IsMeasuredSky(static_cast<MaskLabel>(labels[std::size_t(yy) * w + xx]))) continue;
      best = std::min(best, std::max(std::abs(xx - x), std::abs(yy - y)));
    }
  }
  return best;
}

TEST(SkyEdgeDistances, MatchTheBruteForceChessboardDistance) {
  const int w = 37, h = 23;
  std::mt19937 rng(5);
  std::vector<std::uint8_t> labels(std::size_t(w) * h);
  const std::uint8_t choice[] = {kBlue, kBlue, kBlue, kCloud, kCloud, kBlue, kBlue, kBlue, kWall, kBloom};
  for (std::uint8_t& l : labels) l = rng() % 25 == 0 ? choice[8 + rng() % 2] : choice[rng() % 8];
  const std::vector<int> d = SkyEdgeDistancesPx(labels, w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) EXPECT_EQ(d[std::size_t(y) * w + x], BruteForce(labels, w, h, x, y)) << x << " " << y;
  }
}

TEST(SkyEdgeDistances, TheImageBorderIsNotAnEdge) {
  const std::vector<std::uint8_t> sky(6 * 4, kBlue);
  for (int v : SkyEdgeDistancesPx(sky, 6, 4)) EXPECT_EQ(v, 10);
  EXPECT_THROW(SkyEdgeDistancesPx(sky, 5, 4), InputError);
}

// A wall on the left of a row: d = 1, 2, 3, ... to its right; ramp 3 gives 1/4, 2/4, 3/4, then 1.
TEST(SkyEdgeWeights, RampUpOverTheFirstPixelsFromTheEdge) {
  std::vector<std::uint8_t> labels(8 * 3, kCloud);
  for (int y = 0; y < 3; ++y) labels[std::size_t(y) * 8] = kWall;
  const std::vector<float> w = SkyEdgeWeights(labels, 8, 3, 3);
  const float expected[] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f, 1.0f, 1.0f, 1.0f};
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 8; ++x) EXPECT_FLOAT_EQ(w[std::size_t(y) * 8 + x], expected[x]) << x;
  }
  const std::vector<float> off = SkyEdgeWeights(labels, 8, 3, 0);
  for (int x = 1; x < 8; ++x) EXPECT_EQ(off[x], 1.0f);
  EXPECT_EQ(off[0], 0.0f);
  EXPECT_THROW(SkyEdgeWeights(labels, 8, 3, -1), InputError);
}

}  // namespace
}  // namespace skydome
