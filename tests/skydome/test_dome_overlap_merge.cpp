// DomeAccumulator::MergeNearModel against closed forms: where two images overlap and one carries a
// veil left over by its correction, the merge recovers the true sky that the plain mean misses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_aggregation.hpp"

namespace skydome {
namespace {

// A sky of known radiance: a gradient from the horizon (1) to the zenith (0.4) in R, G, B as
// (1, 1.5, 2) times that; the model is this sky exactly.
Eigen::Vector3d TrueSky(const Eigen::Vector3d& d) {
  const double up = std::max(0.0, d.normalized().z());
  return (1.0 - 0.6 * up) * Eigen::Vector3d(1.0, 1.5, 2.0);
}

SkySample At(const DomeGrid& g, int x, int y, const Eigen::Vector3d& rgb) {
  SkySample s;
  s.dir_enu = g.DirectionEnu(x, y);
  s.rgb = rgb.cast<float>();
  s.weight = 1.0f;
  return s;
}

struct TwoImages {
  DomeGrid grid = DomeGrid::FromHeight(64);
  ModelOnDome model = EvaluateModelOnDome(grid, TrueSky);
  DomeAccumulator a{grid}, b{grid};
  static constexpr double kVeil = 0.2;  // B's veil left over, relative to the sky
  // A sees columns 0..79 of rows 5..25, B columns 40..127 (with the south meridian, column 0
  // and 127 the same pixel); they overlap on 40..79. B's values are (1 + kVeil) x the truth.
  TwoImages() {
    for (int y = 5; y <= 25; ++y) {
      for (int x = 0; x < 80; ++x) a.Add(At(grid, x, y, TrueSky(grid.DirectionEnu(x, y))));
      for (int x = 40; x < 127; ++x) b.Add(At(grid, x, y, (1 + kVeil) * TrueSky(grid.DirectionEnu(x, y))));
    }
  }
};

double RelativeError(const Dome& d, const DomeGrid& g, int x, int y) {
  const Eigen::Vector3d t = TrueSky(g.DirectionEnu(x, y));
  const std::size_t i = std::size_t(y) * g.width_px + x;
  return std::abs(d.rgb[3 * i] + d.rgb[3 * i + 1] + d.rgb[3 * i + 2] - t.sum()) / t.sum();
}

// Equal weights, departures 0 and kVeil: B's factor f = 1 / (1 + (kVeil / s)^2) and the mean
// (1 + f (1 + kVeil)) / (1 + f) of the truth, an error of kVeil f / (1 + f); the plain mean's is kVeil / 2.
TEST(MergeNearModel, TheVeiledImageCountsLessWhereTheImagesOverlap) {
  TwoImages t;
  const double s = 0.05;
  const double f = 1.0 / (1.0 + std::pow(TwoImages::kVeil / s, 2));
  const double bound = TwoImages::kVeil * f / (1 + f);  // 0.0111
  std::vector<const DomeAccumulator*> parts{&t.a, &t.b};
  const Dome robust = DomeAccumulator::MergeNearModel(parts, t.model, s).Mean();
  DomeAccumulator plain(t.grid);
  plain.Merge(t.a);
  plain.Merge(t.b);
  const Dome mean = plain.Mean();
  for (int y = 5; y <= 25; ++y) {
    for (int x = 40; x < 80; ++x) {
      EXPECT_NEAR(RelativeError(robust, t.grid, x, y), bound, 1e-5) << x << " " << y;
      EXPECT_NEAR(RelativeError(mean, t.grid, x, y), TwoImages::kVeil / 2, 1e-5);
    }
  }
  EXPECT_LT(bound, 0.012);
}

// Where one image sees a pixel its mean is kept (B's veil there is not the merge's to judge), and
// the coverage is the plain sum, so the observed directions do not change.
TEST(MergeNearModel, OneImageKeepsItsMeanAndTheCoverageIsThePlainSum) {
  TwoImages t;
  std::vector<const DomeAccumulator*> parts{&t.a, &t.b};
  const DomeAccumulator robust = DomeAccumulator::MergeNearModel(parts, t.model, 0.05);
  const Dome d = robust.Mean();
  for (int y = 5; y <= 25; ++y) {
    EXPECT_NEAR(RelativeError(d, t.grid, 20, y), 0.0, 1e-6);
    EXPECT_NEAR(RelativeError(d, t.grid, 100, y), TwoImages::kVeil, 1e-6);
    for (int x = 0; x < t.grid.width_px; ++x) {
      EXPECT_DOUBLE_EQ(robust.WeightAt(x, y), t.a.WeightAt(x, y) + t.b.WeightAt(x, y));
    }
    // The south meridian: both edge columns report one pixel, with the same bits.
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(d.rgb[3 * (std::size_t(y) * t.grid.width_px) + c],
                d.rgb[3 * (std::size_t(y) * t.grid.width_px + t.grid.width_px - 1) + c]);
    }
  }
  EXPECT_EQ(robust.sample_count(), t.a.sample_count() + t.b.sample_count());
}

// A cloud both images see alike, 1.8 x the model: their departures are equal, no image is
// down-weighted, and the mean is the cloud's (the model does not pull it).
TEST(MergeNearModel, ImagesThatAgreeKeepTheirMeanAwayFromTheModel) {
  const DomeGrid g = DomeGrid::FromHeight(32);
  const ModelOnDome model = EvaluateModelOnDome(g, TrueSky);
  DomeAccumulator a(g), b(g);
  for (int x = 10; x < 20; ++x) {
    a.Add(At(g, x, 8, 1.8 * TrueSky(g.DirectionEnu(x, 8))));
    SkySample s = At(g, x, 8, 1.8 * TrueSky(g.DirectionEnu(x, 8)));
    s.weight = 3.0f;
    b.Add(s);
  }
  std::vector<const DomeAccumulator*> parts{&a, &b};
  const Dome d = DomeAccumulator::MergeNearModel(parts, model, 0.02).Mean();
  for (int x = 10; x < 20; ++x) EXPECT_NEAR(RelativeError(d, g, x, 8), 0.8, 1e-6);
}

TEST(MergeNearModel, BadScaleNullPartOrGridThrow) {
  TwoImages t;
  std::vector<const DomeAccumulator*> parts{&t.a, &t.b};
  for (double bad : {0.0, -0.1, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROW(DomeAccumulator::MergeNearModel(parts, t.model, bad), InputError) << bad;
  }
  std::vector<const DomeAccumulator*> null_part{&t.a, nullptr};
  EXPECT_THROW(DomeAccumulator::MergeNearModel(null_part, t.model, 0.05), InputError);
  const DomeAccumulator other(DomeGrid::FromHeight(32));
  std::vector<const DomeAccumulator*> mixed{&t.a, &other};
  EXPECT_THROW(DomeAccumulator::MergeNearModel(mixed, t.model, 0.05), InputError);
}

}  // namespace
}  // namespace skydome
