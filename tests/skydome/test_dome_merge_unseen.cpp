// DomeAccumulator::MergeWhereUnseen against closed forms: an image whose veil is unknown (its values
// (1 + v) x the truth) fills only the dome pixels a trusted image does not see, so the trusted
// image's sky is kept exactly where they overlap, the shared south meridian included.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_aggregation.hpp"

namespace skydome {
namespace {

Eigen::Vector3d TrueSky(const Eigen::Vector3d& d) {
  const double up = std::max(0.0, d.normalized().z());
  return (1.0 - 0.6 * up) * Eigen::Vector3d(1.0, 1.5, 2.0);
}

// At a pixel centre the bilinear splat puts the whole sample into that pixel.
SkySample At(const DomeGrid& g, int x, int y, double scale) {
  SkySample s;
  s.dir_enu = g.DirectionEnu(x, y);
  s.rgb = (scale * TrueSky(s.dir_enu)).cast<float>();
  s.weight = 1.0f;
  return s;
}

double Ratio(const Dome& d, const DomeGrid& g, int x, int y) {
  const std::size_t i = std::size_t(y) * g.width_px + x;
  return (d.rgb[3 * i] + d.rgb[3 * i + 1] + d.rgb[3 * i + 2]) / TrueSky(g.DirectionEnu(x, y)).sum();
}

constexpr double kVeil = 0.3;

// The trusted image sees columns 0..79 of rows 5..25, the uncorrected one 40..127 (column 127 is
// the south meridian, the same direction as column 0).
TEST(MergeWhereUnseen, TheTrustedSkyIsKeptAndTheRestFilled) {
  const DomeGrid grid = DomeGrid::FromHeight(64);
  ASSERT_EQ(grid.width_px, 128);
  DomeAccumulator trusted(grid), uncorrected(grid);
  for (int y = 5; y <= 25; ++y) {
    for (int x = 0; x < 80; ++x) trusted.Add(At(grid, x, y, 1.0));
    for (int x = 40; x < 128; ++x) uncorrected.Add(At(grid, x, y, 1.0 + kVeil));
  }
  DomeAccumulator plain = trusted;
  plain.Merge(uncorrected);
  trusted.MergeWhereUnseen(uncorrected);
  const Dome merged = trusted.Mean(), mean = plain.Mean();
  for (int y = 5; y <= 25; ++y) {
    for (int x = 1; x < 80; ++x) EXPECT_NEAR(Ratio(merged, grid, x, y), 1.0, 1e-6) << x << ", " << y;
    for (int x = 80; x < 127; ++x) EXPECT_NEAR(Ratio(merged, grid, x, y), 1.0 + kVeil, 1e-6) << x << ", " << y;
    // The meridian: the trusted image's half in column 0 keeps the uncorrected half in 127 out.
    EXPECT_NEAR(Ratio(merged, grid, 0, y), 1.0, 1e-6);
    EXPECT_NEAR(trusted.WeightAt(0, y), 1.0, 1e-9);  // one sample, split over the two halves
    // The plain merge lifts the overlap by half the veil.
    EXPECT_NEAR(Ratio(mean, grid, 60, y), 1.0 + kVeil / 2, 1e-6);
  }
  EXPECT_DOUBLE_EQ(trusted.WeightAt(100, 4), 0.0);  // neither saw it
}

TEST(MergeWhereUnseen, AnEmptyTrustedAccumulatorTakesEverything) {
  const DomeGrid grid = DomeGrid::FromHeight(32);
  DomeAccumulator trusted(grid), uncorrected(grid);
  for (int x = 0; x < grid.width_px; ++x) uncorrected.Add(At(grid, x, 6, 1.0 + kVeil));
  trusted.MergeWhereUnseen(uncorrected);
  EXPECT_EQ(trusted.Coverage(), uncorrected.Coverage());
  EXPECT_EQ(trusted.sample_count(), uncorrected.sample_count());
}

TEST(MergeWhereUnseen, GridsMustAgree) {
  DomeAccumulator a(DomeGrid::FromHeight(32)), b(DomeGrid::FromHeight(64));
  try {
    a.MergeWhereUnseen(b);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("differs"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skydome
