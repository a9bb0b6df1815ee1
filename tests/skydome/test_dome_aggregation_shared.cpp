// The model evaluated once for several fills (EvaluateModelOnDome, the several-accumulator
// FillHolesFromModel, ModelDome) against what it replaces: the model called at each pixel centre,
// one FillHolesFromModel per accumulator, the run's former per-pixel model dome; on any number of
// threads. And the accumulators' upper rows: a sample on the horizon keeps all its weight there.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_aggregation.hpp"
#include "skydome/sky/dome_seams.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

using test::MessageOf;
constexpr double kPi = std::numbers::pi;

SkySample Sample(const Eigen::Vector3d& dir, const Eigen::Vector3f& rgb, float weight = 1.0f) {
  SkySample s;
  s.dir_enu = dir.normalized();
  s.rgb = rgb;
  s.weight = weight;
  return s;
}

// A model that varies in every direction and channel, >= 0 on the upper hemisphere.
Eigen::Vector3d Gradient(const Eigen::Vector3d& d) {
  return {1.0 + d.z(), 2.0 - d.x(), 0.5 + 0.25 * d.y() + d.z() * d.z()};
}

Eigen::Vector3d Direction(double elevation_deg, double azimuth_deg) {
  const double el = elevation_deg * kPi / 180, az = azimuth_deg * kPi / 180;
  return {std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el)};
}

// Samples over a cap around the zenith (above 50 deg) and a patch to the east (10..30 deg up),
// radiance `scale` x the gradient: two observed regions with edges.
DomeAccumulator Observed(const DomeGrid& g, float scale, bool with_patch) {
  DomeAccumulator acc(g);
  for (double el = 50; el <= 90; el += 1.5) {
    for (double az = 0; az < 360; az += 2) {
      const Eigen::Vector3d d = Direction(el, az);
      acc.Add(Sample(d, (scale * Gradient(d)).cast<float>()));
    }
  }
  if (with_patch) {
    for (double el = 10; el <= 30; el += 1) {
      for (double az = 70; az <= 110; az += 1) acc.Add(Sample(Direction(el, az), Eigen::Vector3f(0.3f, 0.2f, 0.1f)));
    }
  }
  return acc;
}

bool SameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

void ExpectSameDome(const AggregatedDome& a, const AggregatedDome& b) {
  EXPECT_TRUE(SameBits(a.dome.rgb, b.dome.rgb));
  EXPECT_TRUE(SameBits(a.coverage, b.coverage));
  EXPECT_EQ(a.observed_pixels, b.observed_pixels);
  EXPECT_EQ(a.filled_pixels, b.filled_pixels);
}

TEST(ModelOnDome, IsTheModelAtEachUpperPixelCentreOnAnyThreadCount) {
  for (int h : {32, 31}) {
    const DomeGrid g = DomeGrid::FromHeight(h);
    for (int threads : {1, 3}) {
      tbb::task_arena arena(threads);
      const ModelOnDome m = arena.execute([&] { return EvaluateModelOnDome(g, Gradient); });
      const int last = (h - 1) / 2;
      ASSERT_EQ(m.rgb.size(), std::size_t(last + 1) * g.width_px) << h;
      for (int y = 0; y <= last; ++y) {
        for (int x = 0; x < g.width_px; ++x) {
          Eigen::Vector3d d = g.DirectionEnu(x, y);
          d.z() = std::max(d.z(), 0.0);  // an odd H's horizon row, raised
          const std::size_t i = std::size_t(y) * g.width_px + x;
          ASSERT_EQ(m.dirs_enu[i], d) << h << " " << x << " " << y;
          ASSERT_EQ(m.rgb[i], Gradient(d)) << h << " " << x << " " << y;
        }
      }
    }
  }
}

TEST(ModelOnDome, NamesTheFirstBadPixelInRowMajorOrderWhateverTheThreads) {
  const DomeGrid g = DomeGrid::FromHeight(64);
  // Negative below 30 deg of elevation: the first bad pixel is column 0 of the first row whose
  // latitude is below 30 deg.
  const auto model = [](const Eigen::Vector3d& d) {
    return Eigen::Vector3d(1.0, d.z() < 0.5 ? -1.0 : 1.0, 1.0);
  };
  int first_row = 0;
  while (std::sin(g.LatitudeRad(first_row)) >= 0.5) ++first_row;
  const std::string expected = "at pixel (0, " + std::to_string(first_row) + ")";
  for (int threads : {1, 2, 4}) {
    tbb::task_arena arena(threads);
    const std::string message = arena.execute([&] { return MessageOf([&] { EvaluateModelOnDome(g, model); }); });
    EXPECT_NE(message.find("FillHolesFromModel: the sky model gives"), std::string::npos) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message << " / " << expected;
  }
  EXPECT_THROW(EvaluateModelOnDome(g, SkyModelRgb{}), InputError);
}

TEST(ModelOnDome, SeveralFillsAreEachOneFillAloneBitForBit) {
  for (int h : {64, 63}) {
    const DomeGrid g = DomeGrid::FromHeight(h);
    const DomeAccumulator a = Observed(g, 1.2f, true);
    const DomeAccumulator b = Observed(g, 0.8f, true);   // a's observed pixels, other values
    const DomeAccumulator c = Observed(g, 1.0f, false);  // other observed pixels
    HoleFillingOptions options;
    options.blend_width_deg = 7.0;
    const std::vector<AggregatedDome> alone = {FillHolesFromModel(a, Gradient, options),
                                               FillHolesFromModel(b, Gradient, options),
                                               FillHolesFromModel(c, Gradient, options)};
    // Deep in the observed cap the dome is the observed mean (1.2 x the model, to within the
    // model's change over a sample spacing), far from any observation the model itself.
    const int zenith_row = 0, deep_hole_row = (h - 1) / 2 - 1;
    EXPECT_NEAR(alone[0].dome.At(5, zenith_row)[0], 1.2 * Gradient(g.DirectionEnu(5, zenith_row))[0], 5e-3);
    const Eigen::Vector3d west_low = g.DirectionEnu(g.width_px / 4, deep_hole_row);  // 270 deg azimuth
    EXPECT_EQ(alone[2].dome.At(g.width_px / 4, deep_hole_row), Gradient(west_low).cast<float>()) << h;
    for (int threads : {1, 2, 4}) {
      tbb::task_arena arena(threads);
      const std::vector<AggregatedDome> together = arena.execute([&] {
        return FillHolesFromModel({&a, &b, &c}, EvaluateModelOnDome(g, Gradient), options);
      });
      ASSERT_EQ(together.size(), 3u);
      for (int k = 0; k < 3; ++k) {
        SCOPED_TRACE(testing::Message() << "H " << h << ", threads " << threads << ", accumulator " << k);
        ExpectSameDome(together[k], alone[k]);
      }
    }
  }
}

TEST(ModelOnDome, SeveralFillsRefuseAnAccumulatorOnAnotherGrid) {
  const DomeAccumulator a(DomeGrid::FromHeight(32));
  const ModelOnDome m = EvaluateModelOnDome(DomeGrid::FromHeight(16), Gradient);
  EXPECT_THROW(FillHolesFromModel({&a}, m), InputError);
}

TEST(ModelOnDome, ModelDomeIsTheModelAtEveryPixelCentreNotBelowTheHorizon) {
  for (int h : {32, 31, 2}) {
    const DomeGrid g = DomeGrid::FromHeight(h);
    tbb::task_arena arena(3);
    const Dome dome = arena.execute([&] { return ModelDome(EvaluateModelOnDome(g, Gradient), Gradient); });
    for (int y = 0; y < g.height_px; ++y) {
      for (int x = 0; x < g.width_px; ++x) {
        const Eigen::Vector3f expected = g.LatitudeRad(y) < 0 ? Eigen::Vector3f(Eigen::Vector3f::Zero())
                                                               : Eigen::Vector3f(Gradient(g.DirectionEnu(x, y)).cast<float>());
        ASSERT_EQ(dome.At(x, y), expected) << h << " " << x << " " << y;
      }
    }
  }
}

TEST(UpperRows, HorizonSamplesKeepAllTheirWeightAndNothingLiesBelow) {
  for (int h : {32, 31}) {
    const DomeGrid g = DomeGrid::FromHeight(h);
    DomeAccumulator acc(g);
    double total = 0;
    for (double az = 0; az < 360; az += 7.5) {
      for (double el : {0.0, 1e-9, 0.5, 3.0, 89.9, 90.0}) {
        acc.Add(Sample(Direction(el, az), Eigen::Vector3f(1, 2, 3), 0.25f));
        total += 0.25;
      }
    }
    acc.Add(Sample(Direction(-0.5, 10), Eigen::Vector3f(1, 1, 1)));  // below: ignored
    double summed = 0;
    for (int y = 0; y < g.height_px; ++y) {
      for (int x = 0; x + 1 < g.width_px; ++x) {  // column W-1 reports column 0's meridian again
        const double w = acc.WeightAt(x, y);
        if (y > (h - 1) / 2) {
          ASSERT_EQ(w, 0.0) << h << " " << y;
          ASSERT_EQ(acc.WeightedSumAt(x, y), Eigen::Vector3d::Zero());
        }
        summed += w;
      }
    }
    EXPECT_NEAR(summed, total, 1e-9 * total) << h;
    const std::vector<float> coverage = acc.Coverage();
    ASSERT_EQ(coverage.size(), std::size_t(g.PixelCount()));
    for (std::size_t i = std::size_t((h - 1) / 2 + 1) * g.width_px; i < coverage.size(); ++i) {
      ASSERT_EQ(coverage[i], 0.0f);
    }
    const Dome mean = acc.Mean();
    int seen = 0;
    while (acc.WeightAt(seen, (h - 1) / 2) == 0) ++seen;
    EXPECT_NEAR(mean.At(seen, (h - 1) / 2)[2], 3.0f, 1e-6f);  // the lowest row: the samples' value
    EXPECT_EQ(mean.At(seen, h - 1), Eigen::Vector3f::Zero());
    // The seams' accumulator takes the image whole (all its weight in the rows it stores).
    DomeSeamAccumulator seams(g);
    seams.AddImage(acc);
    seams.AddImage(acc);
    SeamOptions options;
    const SeamMeasure m = seams.Measure(options);
    EXPECT_GT(m.pixels, 0u);
    EXPECT_NEAR(m.rms_relative, 0.0, 1e-6);  // two identical images do not disagree
  }
}

}  // namespace
}  // namespace skydome
