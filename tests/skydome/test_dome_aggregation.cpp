// Dome aggregation and hole filling against closed forms: a uniform sky averages to itself, the
// coverage sums to the weights, the bilinear shares of pixel centres and half-way points, the
// shared south meridian, Merge against one accumulator, and a cap observed at 1.2 x the model
// whose filled dome is the model far out, the observation far in, and smooth across the edge.
// With SKYDOME_AGGREGATION_PREVIEW_DIR set, writes the PNG previews of docs/dome_aggregation.md.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_aggregation.hpp"
#include "skydome/sky/sky_model.hpp"
#include "../../skydome/src/dome_aggregation_distance.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

using test::MessageOf;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

SkySample Sample(const Eigen::Vector3d& dir, const Eigen::Vector3f& rgb, float weight = 1.0f) {
  SkySample s;
  s.dir_enu = dir;
  s.rgb = rgb;
  s.weight = weight;
  return s;
}

int LastSkyRow(const DomeGrid& g) { return (g.height_px - 1) / 2; }

bool SameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Directions uniform on the whole sphere (Archimedes: z uniform in [-1, 1]).
std::vector<SkySample> RandomSphereSamples(int n, const Eigen::Vector3f& rgb, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_real_distribution<float> w(0.1f, 10.0f);
  std::vector<SkySample> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double z = 2 * u(rng) - 1, phi = 2 * kPi * u(rng), r = std::sqrt(1 - z * z);
    out.push_back(Sample({r * std::cos(phi), r * std::sin(phi), z}, rgb, w(rng)));
  }
  return out;
}

TEST(DomeAccumulator, UniformSkyAveragesToItsRadianceAndCoverageSumsTheWeights) {
  const DomeGrid g = DomeGrid::FromHeight(64);
  const Eigen::Vector3f L(0.3f, 0.7f, 1.1f);
  const auto samples = RandomSphereSamples(200000, L, 7);
  DomeAccumulator acc(g);
  acc.Add(samples);
  double upper_weight = 0;
  std::size_t upper_count = 0;
  for (const auto& s : samples) {
    if (s.dir_enu.z() >= 0) {
      upper_weight += s.weight;
      ++upper_count;
    }
  }
  EXPECT_EQ(acc.sample_count(), upper_count);
  const Dome mean = acc.Mean();
  const std::vector<float> coverage = acc.Coverage();
  int covered = 0;
  double summed = 0, summed_float = 0;
  for (int y = 0; y < g.height_px; ++y) {
    for (int x = 0; x < g.width_px; ++x) {
      const double w = acc.WeightAt(x, y);
      EXPECT_FLOAT_EQ(coverage[y * g.width_px + x], float(w));
      if (y > LastSkyRow(g)) {
        EXPECT_EQ(w, 0.0) << "ground row " << y;
        continue;
      }
      // Column W-1 repeats column 0 (the same meridian): count it once.
      if (x < g.width_px - 1) {
        summed += w;
        summed_float += coverage[y * g.width_px + x];
      }
      if (w > 0) {
        ++covered;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean.At(x, y)[c], L[c], 2e-7 * L[c]);
      } else {
        EXPECT_EQ(mean.At(x, y), Eigen::Vector3f::Zero());
      }
    }
  }
  EXPECT_GT(covered, 0.99 * g.width_px * (LastSkyRow(g) + 1));
  EXPECT_NEAR(summed, upper_weight, 1e-12 * upper_weight);
  EXPECT_NEAR(summed_float, upper_weight, 1e-6 * upper_weight);
}

TEST(DomeAccumulator, SampleAtAPixelCentreLandsOnThatPixelOnly) {
  const DomeGrid g = DomeGrid::FromHeight(64);
  DomeAccumulator acc(g);
  acc.Add(Sample(g.DirectionEnu(10, 7), {0.25f, 0.5f, 2.0f}, 2.0f));
  double elsewhere = 0;
  for (int y = 0; y < g.height_px; ++y) {
    for (int x = 0; x < g.width_px; ++x) {
      if (x != 10 || y != 7) elsewhere += acc.WeightAt(x, y);
    }
  }
  EXPECT_NEAR(acc.WeightAt(10, 7), 2.0, 1e-9);
  EXPECT_LT(elsewhere, 1e-9);
  const Eigen::Vector3f m = acc.Mean().At(10, 7);
  EXPECT_FLOAT_EQ(m.x(), 0.25f);
  EXPECT_FLOAT_EQ(m.y(), 0.5f);
  EXPECT_FLOAT_EQ(m.z(), 2.0f);
}

TEST(DomeAccumulator, SampleHalfWayBetweenTwoPixelsSplitsInHalves) {
  const DomeGrid g = DomeGrid::FromHeight(64);
  DomeAccumulator across(g);
  across.Add(Sample(g.DirectionEnu(10.5, 7), {1, 1, 1}, 2.0f));
  EXPECT_NEAR(across.WeightAt(10, 7), 1.0, 1e-9);
  EXPECT_NEAR(across.WeightAt(11, 7), 1.0, 1e-9);
  DomeAccumulator down(g);
  down.Add(Sample(g.DirectionEnu(10, 7.5), {1, 1, 1}, 2.0f));
  EXPECT_NEAR(down.WeightAt(10, 7), 1.0, 1e-9);
  EXPECT_NEAR(down.WeightAt(10, 8), 1.0, 1e-9);
  DomeAccumulator corner(g);
  corner.Add(Sample(g.DirectionEnu(10.5, 7.5), {1, 1, 1}, 4.0f));
  for (int y : {7, 8}) {
    for (int x : {10, 11}) EXPECT_NEAR(corner.WeightAt(x, y), 1.0, 1e-9);
  }
}

TEST(DomeAccumulator, SamplesAcrossSouthLandConsistentlyOnBothEdgeColumns) {
  const DomeGrid g = DomeGrid::FromHeight(64);
  const int w = g.width_px, row = 20;
  const double zenith = row * kPi / (g.height_px - 1);  // on row 20's centre
  DomeAccumulator acc(g);
  // 179.9 deg is a hair east of south (x near W-1), 180.1 a hair west (x near 0).
  acc.Add(Sample(EnuFromZenithAzimuth(zenith, 179.9 * kDeg), {1, 0, 0}));
  acc.Add(Sample(EnuFromZenithAzimuth(zenith, 180.1 * kDeg), {0, 1, 0}));
  // Longitude = -azimuth, x = (1/2 - lon / 2 pi)(W-1): 0.1 deg is (W-1) 0.1/360 columns off south.
  const double d = (w - 1) * 0.1 / 360;
  EXPECT_NEAR(acc.WeightAt(w - 2, row), d, 1e-9);
  EXPECT_NEAR(acc.WeightAt(1, row), d, 1e-9);
  EXPECT_NEAR(acc.WeightAt(0, row), 2 * (1 - d), 1e-9);
  EXPECT_EQ(acc.WeightAt(0, row), acc.WeightAt(w - 1, row));
  const Dome mean = acc.Mean();
  EXPECT_EQ(mean.At(0, row), mean.At(w - 1, row));  // the same bits
  EXPECT_NEAR(mean.At(0, row).x(), 0.5f, 1e-6);
  EXPECT_NEAR(mean.At(0, row).y(), 0.5f, 1e-6);
  EXPECT_EQ(mean.At(w - 2, row), Eigen::Vector3f(1, 0, 0));
  EXPECT_EQ(mean.At(1, row), Eigen::Vector3f(0, 1, 0));
  const std::vector<float> coverage = acc.Coverage();
  EXPECT_EQ(coverage[row * w], coverage[row * w + w - 1]);
  // Due south itself: on the edge columns only, whichever side it rounds to.
  DomeAccumulator south(g);
  south.Add(Sample(EnuFromZenithAzimuth(zenith, kPi), {1, 1, 1}));
  EXPECT_NEAR(south.WeightAt(0, row), 1.0, 1e-9);
  EXPECT_NEAR(south.WeightAt(1, row) + south.WeightAt(w - 2, row), 0.0, 1e-9);
}

TEST(DomeAccumulator, ZenithAndHorizonSamplesStayFiniteAndInTheSky) {
  for (int h : {64, 65}) {
    const DomeGrid g = DomeGrid::FromHeight(h);
    DomeAccumulator acc(g);
    acc.Add(Sample({0, 0, 1}, {1, 2, 3}, 1.0f));
    acc.Add(Sample({1e-12, 0, 1}, {1, 2, 3}, 1.0f));
    acc.Add(Sample({1, 0, 0}, {1, 2, 3}, 1.0f));       // on the horizon
    acc.Add(Sample({0, 1, 1e-9}, {1, 2, 3}, 1.0f));    // a hair above it
    acc.Add(Sample({0, 1, -1e-9}, {1, 2, 3}, 1.0f));   // a hair below: ignored
    EXPECT_EQ(acc.sample_count(), 4u);
    double sky = 0;
    for (int y = 0; y < g.height_px; ++y) {
      for (int x = 0; x < g.width_px - 1; ++x) {
        if (y > LastSkyRow(g)) {
          EXPECT_EQ(acc.WeightAt(x, y), 0.0);
        } else {
          sky += acc.WeightAt(x, y);
        }
      }
    }
    EXPECT_NEAR(sky, 4.0, 1e-12) << "H = " << h;
    for (float v : acc.Mean().rgb) EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(DomeAccumulator, MergeEqualsAddingAllToOneAndIsDeterministic) {
  const DomeGrid g = DomeGrid::FromHeight(32);
  std::vector<std::vector<SkySample>> images;
  for (unsigned k = 0; k < 3; ++k) {
    images.push_back(RandomSphereSamples(5000, {0.2f + 0.3f * k, 1.0f, 0.5f}, 11 + k));
  }
  DomeAccumulator all(g);
  for (const auto& image : images) all.Add(image);
  const auto merged = [&] {
    DomeAccumulator total(g);
    for (const auto& image : images) {
      DomeAccumulator part(g);
      part.Add(image);
      total.Merge(part);
    }
    return total;
  };
  const DomeAccumulator a = merged(), b = merged();
  EXPECT_EQ(a.sample_count(), all.sample_count());
  const Dome mean_all = all.Mean(), mean_a = a.Mean();
  for (int y = 0; y < g.height_px; ++y) {
    for (int x = 0; x < g.width_px; ++x) {
      EXPECT_NEAR(a.WeightAt(x, y), all.WeightAt(x, y), 1e-12 * (1 + all.WeightAt(x, y)));
      EXPECT_EQ(a.WeightAt(x, y), b.WeightAt(x, y));  // same order, same bits
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean_a.At(x, y)[c], mean_all.At(x, y)[c], 1e-6);
    }
  }
  EXPECT_TRUE(SameBits(a.Mean().rgb, b.Mean().rgb));
  EXPECT_TRUE(SameBits(a.Coverage(), b.Coverage()));
  // One image merged into an empty accumulator is that image, bit for bit.
  DomeAccumulator one(g), empty(g);
  one.Add(images[0]);
  empty.Merge(one);
  EXPECT_TRUE(SameBits(empty.Mean().rgb, one.Mean().rgb));
  EXPECT_TRUE(SameBits(empty.Coverage(), one.Coverage()));
}

TEST(DomeAccumulator, BadInputsThrowInputErrorWithAMessage) {
  const DomeGrid g = DomeGrid::FromHeight(16);
  DomeAccumulator acc(g);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const float nanf = std::numeric_limits<float>::quiet_NaN();
  const auto add = [&](const SkySample& s) { return MessageOf([&] { acc.Add(s); }); };
  EXPECT_NE(add(Sample({nan, 0, 1}, {1, 1, 1})).find("direction"), std::string::npos);
  EXPECT_NE(add(Sample({0, 0, 0}, {1, 1, 1})).find("direction"), std::string::npos);
  EXPECT_NE(add(Sample({0, 0, 1}, {1, 1, 1}, -1.0f)).find("weight"), std::string::npos);
  EXPECT_NE(add(Sample({0, 0, 1}, {1, 1, 1}, 0.0f)).find("weight"), std::string::npos);
  EXPECT_NE(add(Sample({0, 0, 1}, {1, 1, 1}, nanf)).find("weight"), std::string::npos);
  EXPECT_NE(add(Sample({0, 0, 1}, {1, nanf, 1})).find("radiance"), std::string::npos);
  EXPECT_NE(add(Sample({0, 0, 1}, {1, -1, 1})).find("radiance"), std::string::npos);
  EXPECT_THROW(acc.Add(Sample({nan, 0, 1}, {1, 1, 1})), InputError);
  // A bad sample below the horizon is still bad.
  EXPECT_THROW(acc.Add(Sample({0, 0, -1}, {1, 1, 1}, -1.0f)), InputError);
  EXPECT_EQ(acc.sample_count(), 0u);
  for (float v : acc.Coverage()) EXPECT_EQ(v, 0.0f);

  DomeAccumulator other(DomeGrid::FromHeight(32));
  EXPECT_THROW(acc.Merge(other), InputError);
  EXPECT_NE(MessageOf([&] { acc.Merge(other); }).find("differs"), std::string::npos);
  EXPECT_THROW(DomeAccumulator(DomeGrid{30, 16}), InputError);
  EXPECT_THROW((void)acc.WeightAt(g.width_px, 0), InputError);
}

// ---- The angular distance transform, against brute force ----

TEST(NearestSeedOnSphere, MatchesTheBruteForceNearestAngleAcrossSouthAndThePole) {
  for (int h : {40, 41}) {
    const DomeGrid g = DomeGrid::FromHeight(h);
    const int last = LastSkyRow(g), w = g.width_px;
    std::vector<Eigen::Vector3d> dirs;
    for (int y = 0; y <= last; ++y) {
      for (int x = 0; x < w; ++x) dirs.push_back(g.DirectionEnu(x, y));
    }
    // Seeds: a few scattered pixels, one just west of south, one beside the zenith, and a blob.
    std::vector<char> seed(dirs.size(), 0);
    std::mt19937 rng(3);
    for (int k = 0; k < 6; ++k) seed[rng() % seed.size()] = 1;
    seed[std::size_t(last / 2) * w + 1] = 1;
    seed[std::size_t(1) * w + w / 3] = 1;
    for (int y = 5; y < 9; ++y) {
      for (int x = 20; x < 30; ++x) seed[std::size_t(y) * w + x] = 1;
    }
    const detail::NearestSeeds got = detail::NearestSeedOnSphere(g, last, dirs, seed);
    double worst = 0;
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      double best = kPi;
      for (std::size_t j = 0; j < dirs.size(); ++j) {
        if (seed[j]) best = std::min(best, AngleBetweenRad(dirs[i], dirs[j]));
      }
      ASSERT_GE(got.seed[i], 0);
      EXPECT_NEAR(got.angle_rad[i], AngleBetweenRad(dirs[i], dirs[std::size_t(got.seed[i])]), 1e-12);
      worst = std::max(worst, got.angle_rad[i] - best);
    }
    // Vector propagation can in principle miss the true nearest seed by a sliver of a pixel; with
    // these seeds it finds it to rounding.
    EXPECT_LE(worst, 1e-12) << "H = " << h;
    std::printf("H = %d: largest excess over the brute-force nearest angle %.3g rad\n", h, worst);
  }
}

// ---- Hole filling ----

SkyModelRgb Constant(const Eigen::Vector3d& v) {
  return [v](const Eigen::Vector3d& d) { return d.z() < 0 ? Eigen::Vector3d::Zero() : v; };
}

// A smooth model that brightens towards the horizon and varies with azimuth.
Eigen::Vector3d Gradient(const Eigen::Vector3d& d) {
  if (d.z() < 0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d u = d.normalized();
  return (1.5 - 0.8 * u.z() + 0.2 * u.x()) * Eigen::Vector3d(0.4, 0.8, 1.2);
}

// A cap of angular radius `radius_rad` round `centre`, observed on a 0.1 deg zenith-azimuth
// lattice (much finer than the pixels) at `scale` x `truth`, weighted by the lattice cell's solid
// angle.
DomeAccumulator ObserveCap(const DomeGrid& g, const Eigen::Vector3d& centre, double radius_rad,
                           const SkyModelRgb& truth, double scale) {
  DomeAccumulator acc(g);
  const double step = 0.1 * kDeg;
  for (double zen = step / 2; zen < kPi / 2; zen += step) {
    for (double az = step / 2; az < 2 * kPi; az += step) {
      const Eigen::Vector3d d = EnuFromZenithAzimuth(zen, az);
      if (AngleBetweenRad(d, centre) > radius_rad) continue;
      const Eigen::Vector3f rgb = (scale * truth(d)).cast<float>();
      acc.Add(Sample(d, rgb, float(std::sin(zen) * step * step)));
    }
  }
  return acc;
}

TEST(FillHolesFromModel, NoObservationGivesTheModel) {
  const DomeGrid g = DomeGrid::FromHeight(64);
  const DomeAccumulator acc(g);
  const AggregatedDome out = FillHolesFromModel(acc, Gradient);
  EXPECT_EQ(out.observed_pixels, 0u);
  EXPECT_EQ(out.filled_pixels, std::size_t(g.width_px) * (LastSkyRow(g) + 1));
  for (int y = 0; y < g.height_px; ++y) {
    for (int x = 0; x < g.width_px; ++x) {
      if (y > LastSkyRow(g)) {
        EXPECT_EQ(out.dome.At(x, y), Eigen::Vector3f::Zero());
      } else if (x < g.width_px - 1) {
        EXPECT_EQ(out.dome.At(x, y), Gradient(g.DirectionEnu(x, y)).cast<float>()) << x << " " << y;
      }
    }
  }
  for (float c : out.coverage) EXPECT_EQ(c, 0.0f);
}

// The cap straddles south, so the transition must also be smooth across columns 0 / W-1.
struct CapCase {
  DomeGrid grid = DomeGrid::FromHeight(512);
  Eigen::Vector3d centre = EnuFromZenithAzimuth(45 * kDeg, 170 * kDeg);
  double radius_rad = 25 * kDeg;
};

TEST(FillHolesFromModel, CapAt1p2TimesTheModelIsExactFarAwayAndSmoothAcrossTheEdge) {
  const CapCase cap;
  const DomeGrid& g = cap.grid;
  const Eigen::Vector3d model_rgb(0.5, 1.0, 1.5);
  const DomeAccumulator acc = ObserveCap(g, cap.centre, cap.radius_rad, Constant(model_rgb), 1.2);
  const HoleFillingOptions options;
  const AggregatedDome out = FillHolesFromModel(acc, Constant(model_rgb), options);
  const Dome mean = acc.Mean();
  const double bw = options.blend_width_deg * kDeg, h = g.RowStepRad();
  const int last = LastSkyRow(g), w = g.width_px;
  int far_in = 0, far_out = 0;
  for (int y = 0; y <= last; ++y) {
    for (int x = 0; x < w; ++x) {
      const double a = AngleBetweenRad(g.DirectionEnu(x, y), cap.centre);
      if (a < cap.radius_rad - bw - 3 * h) {
        ++far_in;
        ASSERT_EQ(out.dome.At(x, y), mean.At(x, y)) << x << " " << y;
      } else if (a > cap.radius_rad + bw + 3 * h) {
        ++far_out;
        ASSERT_EQ(out.dome.At(x, y), model_rgb.cast<float>()) << x << " " << y;
      }
    }
  }
  EXPECT_GT(far_in, 1000);
  EXPECT_GT(far_out, 1000);
  EXPECT_EQ(out.observed_pixels + out.filled_pixels, std::size_t(w) * (last + 1));
  // The cap is 2 pi (1 - cos 25 deg) = 0.589 sr; a sky pixel is about h^2 cos(lat) sr.
  EXPECT_GT(out.observed_pixels, 0u);

  // A plain cut steps by 0.2 x the model at the edge. The smoothstep over +-bw has slope 1.5 /
  // (2 bw) per radian and neighbouring pixel centres are at most h apart, so no step exceeds
  // 0.2 m 1.5 h / (2 bw) (~ 1/19 of the cut at H = 512, bw = 5 deg).
  double largest = 0;
  for (int y = 0; y <= last; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector3f v = out.dome.At(x, y);
      const auto step_to = [&](int nx, int ny) {
        const Eigen::Vector3d diff = (out.dome.At(nx, ny) - v).cast<double>().cwiseAbs();
        largest = std::max(largest, diff.cwiseQuotient(model_rgb).maxCoeff());
      };
      if (x + 1 < w) step_to(x + 1, y);
      if (y + 1 <= last) step_to(x, y + 1);
    }
  }
  const double cut_step = 0.2;  // relative to the model
  const double bound = cut_step * 1.5 * h / (2 * bw);
  EXPECT_LE(largest, 1.05 * bound);
  EXPECT_LE(largest, cut_step / 10);
  std::printf("largest neighbour step %.5f x model, bound %.5f, plain cut %.2f\n", largest, bound,
              cut_step);
  EXPECT_EQ(out.dome.At(0, 200), out.dome.At(w - 1, 200));

  // Monotone along the meridian through the cap centre: rising into the cap, falling out of it.
  const int column = int(std::lround(g.PixelFromDirectionEnu(cap.centre).x()));
  const int centre_row = int(std::lround(g.PixelFromDirectionEnu(cap.centre).y()));
  for (int y = 0; y < last; ++y) {
    const double here = out.dome.At(column, y).x() / model_rgb.x();
    const double next = out.dome.At(column, y + 1).x() / model_rgb.x();
    if (y < centre_row) EXPECT_GE(next, here - 1e-6) << "row " << y;
    if (y >= centre_row) EXPECT_LE(next, here + 1e-6) << "row " << y;
  }
  for (int y = last + 1; y < g.height_px; ++y) {
    for (int x = 0; x < w; ++x) ASSERT_EQ(out.dome.At(x, y), Eigen::Vector3f::Zero());
  }
}

// Blend::kOutside: a cap seen at 3 x a constant model (a model far below the sky it never saw, as a
// blue-sky fit beside sky labelled cloud). Every pixel inside the cap is its observed mean, bit for
// bit, right up to the edge; the holes deeper than the band are the model; the ramp lies wholly in
// the holes and its largest neighbour step is bounded by the smoothstep's slope over one band
// width, 2 m 1.5 h / bw (1/10 of the plain cut's 2 m at H = 512, bw = 5 deg). The both-sided
// blend pulls the same edge pixels towards the model.
TEST(FillHolesFromModel, KeptObservedPixelsAreTheirMeanUpToTheEdgeAndTheHolesRampWithoutAStep) {
  const CapCase cap;
  const DomeGrid& g = cap.grid;
  const Eigen::Vector3d model_rgb(0.5, 1.0, 1.5);
  const double k = 3.0;
  const DomeAccumulator acc = ObserveCap(g, cap.centre, cap.radius_rad, Constant(model_rgb), k);
  HoleFillingOptions options;
  options.blend = HoleFillingOptions::Blend::kOutside;
  const AggregatedDome kept = FillHolesFromModel(acc, Constant(model_rgb), options);
  const AggregatedDome both = FillHolesFromModel(acc, Constant(model_rgb), HoleFillingOptions{});
  const Dome mean = acc.Mean();
  const double bw = options.blend_width_deg * kDeg, h = g.RowStepRad();
  const int last = LastSkyRow(g), w = g.width_px;
  int inside = 0, near_edge = 0, far_out = 0;
  for (int y = 0; y <= last; ++y) {
    for (int x = 0; x < w - 1; ++x) {
      const double a = AngleBetweenRad(g.DirectionEnu(x, y), cap.centre);
      if (a < cap.radius_rad - 2 * h) {
        ++inside;
        ASSERT_EQ(kept.dome.At(x, y), mean.At(x, y)) << x << " " << y;
        // The observation itself: k x the model, to the splat's float rounding.
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(kept.dome.At(x, y)[c], k * model_rgb[c], 1e-4 * k * model_rgb[c]);
        if (a > cap.radius_rad - 3 * h) {
          ++near_edge;
          // Both-sided: t = smoothstep((s + bw) / 2 bw) with s < 3 h, below 0.7 here.
          EXPECT_LT(both.dome.At(x, y).x(), (1 + 0.7 * (k - 1)) * model_rgb.x()) << x << " " << y;
        }
      } else if (a > cap.radius_rad + bw + 3 * h) {
        ++far_out;
        ASSERT_EQ(kept.dome.At(x, y), model_rgb.cast<float>()) << x << " " << y;
      }
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(near_edge, 100);
  EXPECT_GT(far_out, 1000);
  EXPECT_EQ(kept.observed_pixels, both.observed_pixels);
  double largest = 0;
  for (int y = 0; y <= last; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector3f v = kept.dome.At(x, y);
      const auto step_to = [&](int nx, int ny) {
        const Eigen::Vector3d diff = (kept.dome.At(nx, ny) - v).cast<double>().cwiseAbs();
        largest = std::max(largest, diff.cwiseQuotient(model_rgb).maxCoeff());
      };
      if (x + 1 < w) step_to(x + 1, y);
      if (y + 1 <= last) step_to(x, y + 1);
    }
  }
  const double cut_step = k - 1;
  const double bound = cut_step * 1.5 * h / bw;
  EXPECT_LE(largest, 1.05 * bound);
  EXPECT_LE(largest, cut_step / 9);
  std::printf("kept: largest neighbour step %.5f x model, bound %.5f, plain cut %.2f\n", largest, bound, cut_step);
  EXPECT_EQ(kept.dome.At(0, 200), kept.dome.At(w - 1, 200));
  // Monotone along the meridian through the cap centre.
  const int column = int(std::lround(g.PixelFromDirectionEnu(cap.centre).x()));
  const int centre_row = int(std::lround(g.PixelFromDirectionEnu(cap.centre).y()));
  for (int y = 0; y < last; ++y) {
    const double here = kept.dome.At(column, y).x() / model_rgb.x();
    const double next = kept.dome.At(column, y + 1).x() / model_rgb.x();
    if (y < centre_row) EXPECT_GE(next, here - 1e-5) << "row " << y;
    if (y >= centre_row) EXPECT_LE(next, here + 1e-5) << "row " << y;
  }
}

// Blend::kAdaptive: two caps 90 deg apart, one seen at 1.1 x the model (within
// model_agrees_within 1.25), one at 3 x (beyond model_disagrees_beyond 1.5). Round the first the
// dome is kBoth's bit for bit, round the second kOutside's bit for bit; a cap at 1.35 x (between
// the bars) lies between the two rules inside its band.
TEST(FillHolesFromModel, AdaptiveBlendsWhereTheModelAgreesAndKeepsTheObservedWhereItIsFarOff) {
  const DomeGrid g = DomeGrid::FromHeight(512);
  const Eigen::Vector3d model_rgb(0.5, 1.0, 1.5);
  const Eigen::Vector3d agree = EnuFromZenithAzimuth(50 * kDeg, 40 * kDeg);
  const Eigen::Vector3d off = EnuFromZenithAzimuth(50 * kDeg, 130 * kDeg);
  const Eigen::Vector3d between = EnuFromZenithAzimuth(50 * kDeg, 250 * kDeg);
  const double radius = 15 * kDeg;
  DomeAccumulator acc = ObserveCap(g, agree, radius, Constant(model_rgb), 1.1);
  acc.Merge(ObserveCap(g, off, radius, Constant(model_rgb), 3.0));
  acc.Merge(ObserveCap(g, between, radius, Constant(model_rgb), 1.35));
  HoleFillingOptions options;
  const AggregatedDome both = FillHolesFromModel(acc, Constant(model_rgb), options);
  options.blend = HoleFillingOptions::Blend::kOutside;
  const AggregatedDome outside = FillHolesFromModel(acc, Constant(model_rgb), options);
  options.blend = HoleFillingOptions::Blend::kAdaptive;
  const AggregatedDome adaptive = FillHolesFromModel(acc, Constant(model_rgb), options);
  int near_agree = 0, near_off = 0, in_between_band = 0;
  for (int y = 0; y <= LastSkyRow(g); ++y) {
    for (int x = 0; x < g.width_px; ++x) {
      const Eigen::Vector3d d = g.DirectionEnu(x, y);
      if (AngleBetweenRad(d, agree) < radius + 5 * kDeg) {
        ++near_agree;
        ASSERT_EQ(adaptive.dome.At(x, y), both.dome.At(x, y)) << x << " " << y;
      } else if (AngleBetweenRad(d, off) < radius + 5 * kDeg) {
        ++near_off;
        ASSERT_EQ(adaptive.dome.At(x, y), outside.dome.At(x, y)) << x << " " << y;
      } else if (std::abs(AngleBetweenRad(d, between) - radius) < 4 * kDeg) {
        ++in_between_band;
        const float lo = std::min(both.dome.At(x, y).y(), outside.dome.At(x, y).y());
        const float hi = std::max(both.dome.At(x, y).y(), outside.dome.At(x, y).y());
        EXPECT_GE(adaptive.dome.At(x, y).y(), lo * (1 - 1e-6f)) << x << " " << y;
        EXPECT_LE(adaptive.dome.At(x, y).y(), hi * (1 + 1e-6f)) << x << " " << y;
      }
    }
  }
  EXPECT_GT(near_agree, 1000);
  EXPECT_GT(near_off, 1000);
  EXPECT_GT(in_between_band, 1000);
  // The 3 x cap is kept: its pixels are the observation, not pulled towards the model.
  const Eigen::Vector2d c = g.PixelFromDirectionEnu(off);
  EXPECT_NEAR(adaptive.dome.At(int(std::lround(c.x())), int(std::lround(c.y()))).y(), 3.0, 1e-4);
  options.model_agrees_within = 1.0;
  EXPECT_THROW(options.Check(), InputError);
  options.model_agrees_within = 1.6;
  EXPECT_THROW(options.Check(), InputError);
}

TEST(FillHolesFromModel, VaryingModelIsExactFarAwayAndBetweenModelAndObservationInTheBand) {
  const DomeGrid g = DomeGrid::FromHeight(256);
  const Eigen::Vector3d centre = EnuFromZenithAzimuth(30 * kDeg, 60 * kDeg);
  const double radius = 20 * kDeg;
  const DomeAccumulator acc = ObserveCap(g, centre, radius, Gradient, 1.2);
  HoleFillingOptions options;
  options.blend_width_deg = 8;
  const AggregatedDome out = FillHolesFromModel(acc, Gradient, options);
  const Dome mean = acc.Mean();
  const double bw = options.blend_width_deg * kDeg, h = g.RowStepRad();
  for (int y = 0; y <= LastSkyRow(g); ++y) {
    for (int x = 0; x < g.width_px - 1; ++x) {
      const Eigen::Vector3d d = g.DirectionEnu(x, y);
      const double a = AngleBetweenRad(d, centre);
      const Eigen::Vector3f v = out.dome.At(x, y);
      const Eigen::Vector3f m = Gradient(d).cast<float>();
      if (a < radius - bw - 3 * h) {
        ASSERT_EQ(v, mean.At(x, y));
      } else if (a > radius + bw + 3 * h) {
        ASSERT_EQ(v, m);
      } else {
        // The band: between the model and the observation (1.2 x model), to the mean's rounding.
        for (int c = 0; c < 3; ++c) {
          EXPECT_GE(v[c], m[c] * (1 - 1e-3)) << x << " " << y;
          EXPECT_LE(v[c], 1.2f * m[c] * (1 + 1e-3)) << x << " " << y;
        }
      }
    }
  }
}

TEST(FillHolesFromModel, ScaledToTheObservedSkyTheHolesTakeTheObservedToModelRatio) {
  // A cap seen at (2, 1, 0.5) x the model per channel: the ratio of the observed sky to the
  // model over the observed pixels is that factor (to the splat's rounding of a smooth model),
  // and far from the cap the holes are the model times it, bit for bit; off, they are the model.
  const CapCase cap;
  const DomeGrid& g = cap.grid;
  const Eigen::Vector3d factor(2.0, 1.0, 0.5);
  DomeAccumulator acc(g);
  const double step = 0.1 * kDeg;
  for (double zen = step / 2; zen < kPi / 2; zen += step) {
    for (double az = step / 2; az < 2 * kPi; az += step) {
      const Eigen::Vector3d d = EnuFromZenithAzimuth(zen, az);
      if (AngleBetweenRad(d, cap.centre) > cap.radius_rad) continue;
      acc.Add(Sample(d, Gradient(d).cwiseProduct(factor).cast<float>(), float(std::sin(zen) * step * step)));
    }
  }
  HoleFillingOptions options;
  const AggregatedDome plain = FillHolesFromModel(acc, Gradient, options);
  EXPECT_EQ(plain.fill_scale, Eigen::Vector3d::Ones());
  options.scale_model_to_observed = true;
  const AggregatedDome scaled = FillHolesFromModel(acc, Gradient, options);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(scaled.fill_scale[c], factor[c], 2e-3 * factor[c]) << c;
  EXPECT_EQ(scaled.observed_pixels, plain.observed_pixels);
  const double far = cap.radius_rad + options.blend_width_deg * kDeg + 3 * g.RowStepRad();
  int holes = 0;
  for (int y = 0; y <= LastSkyRow(g); ++y) {
    for (int x = 0; x + 1 < g.width_px; ++x) {
      const Eigen::Vector3d d = g.DirectionEnu(x, y);
      if (AngleBetweenRad(d, cap.centre) < far) continue;
      ++holes;
      ASSERT_EQ(plain.dome.At(x, y), Gradient(d).cast<float>()) << x << " " << y;
      ASSERT_EQ(scaled.dome.At(x, y), Gradient(d).cwiseProduct(scaled.fill_scale).cast<float>()) << x << " " << y;
    }
  }
  EXPECT_GT(holes, 10000);
  // Inside the cap, away from its edge, the observations are kept as they are.
  const Eigen::Vector2d c = g.PixelFromDirectionEnu(cap.centre);
  const int cx = int(std::lround(c.x())), cy = int(std::lround(c.y()));
  EXPECT_EQ(scaled.dome.At(cx, cy), plain.dome.At(cx, cy));
  // Nothing observed: nothing to scale by.
  const AggregatedDome empty = FillHolesFromModel(DomeAccumulator(g), Gradient, options);
  EXPECT_EQ(empty.fill_scale, Eigen::Vector3d::Ones());
}

TEST(FillHolesFromModel, ZeroModelFillsWithoutNaN) {
  const DomeGrid g = DomeGrid::FromHeight(64);
  const Eigen::Vector3d centre = EnuFromZenithAzimuth(40 * kDeg, 0);
  const DomeAccumulator acc = ObserveCap(g, centre, 20 * kDeg, Constant({1, 1, 1}), 1.0);
  const AggregatedDome out = FillHolesFromModel(acc, Constant({0, 0, 0}));
  const double far = (20 + 5) * kDeg + 3 * g.RowStepRad();
  for (int y = 0; y <= LastSkyRow(g); ++y) {
    for (int x = 0; x < g.width_px; ++x) {
      const Eigen::Vector3f v = out.dome.At(x, y);
      ASSERT_TRUE(v.allFinite());
      EXPECT_GE(v.minCoeff(), 0.0f);
      if (AngleBetweenRad(g.DirectionEnu(x, y), centre) > far) {
        EXPECT_EQ(v, Eigen::Vector3f::Zero());
      }
    }
  }
}

// The solid angle of an inner pixel of row y, written here from CONTRACT.md's grid (latitude
// pi/2 - pi y / (H-1), columns 2 pi / (W-1) apart) and docs/dome_grid.md's quadrature:
// cos(lat) dlon 2 tan(dlat / 2).
double RowPixelSr(const DomeGrid& g, int y) {
  const double dlat = kPi / (g.height_px - 1), dlon = 2 * kPi / (g.width_px - 1);
  return std::cos(kPi / 2 - y * dlat) * dlon * 2 * std::tan(dlat / 2);
}

// One sample at a pixel's centre lands on that pixel alone (SampleAtAPixelCentreLandsOnThatPixelOnly),
// so its weight is the pixel's covered share times the pixel's solid angle.
void Cover(DomeAccumulator& acc, int x, int y, double share, const Eigen::Vector3f& rgb) {
  const DomeGrid& g = acc.grid();
  acc.Add(Sample(g.DirectionEnu(x, y), rgb, static_cast<float>(share * RowPixelSr(g, y))));
}

TEST(FillHolesFromModel, CoveredShareDecidesWhatIsObservedAtEveryLatitude) {
  const DomeGrid g = DomeGrid::FromHeight(128);
  const Eigen::Vector3f seen(5, 6, 7);
  const Eigen::Vector3d model(1, 2, 3);
  DomeAccumulator acc(g);
  const int horizon_row = LastSkyRow(g), zenith_row = 1, mid_row = 30;
  // The horizon row seen whole, once: its weight sets the median.
  int horizon_pixels = 0;  // every other one, off the meridian columns 0 and W-1
  for (int x = 2; x < g.width_px - 2; x += 2, ++horizon_pixels) Cover(acc, x, horizon_row, 1.0, seen);
  Cover(acc, 11, zenith_row, 1.0, seen);   // seen whole, but its pixel is 1/40 of a horizon pixel
  Cover(acc, 21, mid_row, 0.3, seen);      // more than a quarter seen
  Cover(acc, 41, mid_row, 0.2, seen);      // a rim pixel: less than a quarter
  HoleFillingOptions o;
  o.blend_width_deg = 0;  // observed pixels keep their mean, holes get the model: exact values
  o.min_covered_share = 0.25;
  const AggregatedDome covered = FillHolesFromModel(acc, Constant(model), o);
  const auto near = [](const Eigen::Vector3f& a, const Eigen::Vector3f& b) { return (a - b).norm() < 1e-5f; };
  EXPECT_EQ(covered.observed_pixels, std::size_t(horizon_pixels + 2));
  EXPECT_TRUE(near(covered.dome.At(11, zenith_row), seen));
  EXPECT_TRUE(near(covered.dome.At(21, mid_row), seen));
  EXPECT_TRUE(near(covered.dome.At(41, mid_row), model.cast<float>()));
  EXPECT_TRUE(near(covered.dome.At(10, horizon_row), seen));
  EXPECT_TRUE(near(covered.dome.At(11, horizon_row), model.cast<float>()));
  // The older rule, 5 % of the median weight, drops the whole pixel near the zenith (cos 88.6 deg:
  // 0.025 of a horizon pixel's weight) and keeps the rim pixel.
  o.min_covered_share = 0;
  const AggregatedDome by_median = FillHolesFromModel(acc, Constant(model), o);
  ASSERT_LT(RowPixelSr(g, zenith_row), 0.05 * RowPixelSr(g, horizon_row));
  EXPECT_EQ(by_median.observed_pixels, std::size_t(horizon_pixels + 2));
  EXPECT_TRUE(near(by_median.dome.At(11, zenith_row), model.cast<float>()));
  EXPECT_TRUE(near(by_median.dome.At(41, mid_row), seen));
  // Coverage is the summed weight either way (the contract's coverage.exr).
  EXPECT_NEAR(covered.coverage[std::size_t(mid_row) * g.width_px + 41], 0.2 * RowPixelSr(g, mid_row), 1e-9);
  EXPECT_EQ(covered.coverage, by_median.coverage);
  o.min_covered_share = -0.1;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("min_covered_share"), std::string::npos);
  o.min_covered_share = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(o.Check(), InputError);
}

TEST(FillHolesFromModel, BadModelOrOptionsThrowInputError) {
  const DomeGrid g = DomeGrid::FromHeight(16);
  const DomeAccumulator acc(g);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(MessageOf([&] { FillHolesFromModel(acc, Constant({1, nan, 1})); }).find("sky model"),
            std::string::npos);
  EXPECT_THROW(FillHolesFromModel(acc, Constant({1, nan, 1})), InputError);
  EXPECT_THROW(FillHolesFromModel(acc, Constant({1, -0.5, 1})), InputError);
  EXPECT_THROW(FillHolesFromModel(acc, SkyModelRgb{}), InputError);
  HoleFillingOptions o;
  o.blend_width_deg = -1;
  EXPECT_NE(MessageOf([&] { FillHolesFromModel(acc, Constant({1, 1, 1}), o); }).find("blend_width_deg"),
            std::string::npos);
  o = {};
  o.min_relative_coverage = nan;
  EXPECT_THROW(o.Check(), InputError);
  EXPECT_NO_THROW(HoleFillingOptions{}.Check());
}

// ---- Previews (docs/dome_aggregation.md), only with SKYDOME_AGGREGATION_PREVIEW_DIR ----

// Reinhard on a fixed exposure, then sRGB-ish gamma; holes (zero) are black.
void WritePreview(const Dome& dome, double exposure, const std::filesystem::path& path) {
  const DomeGrid& g = dome.grid;
  const int rows = LastSkyRow(g) + 1;
  cv::Mat img(rows, g.width_px, CV_8UC3);
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < g.width_px; ++x) {
      const Eigen::Vector3f v = dome.At(x, y);
      for (int c = 0; c < 3; ++c) {
        const double e = exposure * v[c];
        const double t = std::pow(e / (1 + e), 1 / 2.2);
        img.at<cv::Vec3b>(y, x)[2 - c] = cv::saturate_cast<uchar>(255 * t);
      }
    }
  }
  ASSERT_TRUE(cv::imwrite(path.string(), img)) << path;
}

// A 3x enlarged crop (nearest neighbour), to look at single pixels at the edge.
void WriteCrop(const std::filesystem::path& from, const cv::Rect& crop,
               const std::filesystem::path& to) {
  const cv::Mat img = cv::imread(from.string());
  ASSERT_FALSE(img.empty()) << from;
  cv::Mat big;
  cv::resize(img(crop), big, cv::Size(), 3, 3, cv::INTER_NEAREST);
  ASSERT_TRUE(cv::imwrite(to.string(), big)) << to;
}

TEST(FillHolesFromModel, Preview) {
  const char* dir = std::getenv("SKYDOME_AGGREGATION_PREVIEW_DIR");
  if (!dir) GTEST_SKIP() << "set SKYDOME_AGGREGATION_PREVIEW_DIR to write the previews";
  const DomeGrid g = DomeGrid::FromHeight(512);
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(50 * kDeg, 135 * kDeg);
  const SkyModel clear = SkyModel::Cie(12, {0.6, 0.8, 1.2});
  const SkyModelRgb model = [&](const Eigen::Vector3d& d) { return clear.RadianceRgb(d, sun); };
  // The "true" sky: the model brighter by 15 % with a soft cloudy texture; seen through a street
  // canyon running north-east (a band of sky round the zenith) and a crossroads opening.
  const auto truth = [&](const Eigen::Vector3d& d) -> Eigen::Vector3d {
    const Eigen::Vector3d u = d.normalized();
    const double texture = 0.15 * std::sin(9 * u.x() + 4 * u.y()) * std::cos(7 * u.y() - 3 * u.z());
    return (1.15 + texture) * model(d);
  };
  DomeAccumulator acc(g);
  const Eigen::Vector3d across_street = Eigen::Vector3d(1, -1, 0).normalized();
  const double step = 0.1 * kDeg;
  for (double zen = step / 2; zen < kPi / 2; zen += step) {
    for (double az = step / 2; az < 2 * kPi; az += step) {
      const Eigen::Vector3d d = EnuFromZenithAzimuth(zen, az);
      const double across_rad = std::abs(std::asin(std::clamp(d.dot(across_street), -1.0, 1.0)));
      const bool canyon = across_rad < 18 * kDeg && zen < 70 * kDeg;
      const bool crossroads = AngleBetweenRad(d, EnuFromZenithAzimuth(62 * kDeg, 300 * kDeg)) < 14 * kDeg;
      if (!canyon && !crossroads) continue;
      acc.Add(Sample(d, truth(d).cast<float>(), float(std::sin(zen) * step * step)));
    }
  }
  const AggregatedDome out = FillHolesFromModel(acc, model);
  const std::filesystem::path folder(dir);
  std::filesystem::create_directories(folder);
  const double exposure = 0.5;
  WritePreview(acc.Mean(), exposure, folder / "dome_aggregation_observed.png");
  WritePreview(out.dome, exposure, folder / "dome_aggregation_filled.png");
  HoleFillingOptions cut;
  cut.blend_width_deg = 0;
  WritePreview(FillHolesFromModel(acc, model, cut).dome, exposure,
               folder / "dome_aggregation_cut.png");
  // Round the crossroads opening (azimuth 300 deg, zenith 62 deg: x ~ 341, y ~ 176).
  const cv::Rect crop(241, 110, 200, 130);
  WriteCrop(folder / "dome_aggregation_filled.png", crop, folder / "dome_aggregation_filled_crop.png");
  WriteCrop(folder / "dome_aggregation_cut.png", crop, folder / "dome_aggregation_cut_crop.png");
  EXPECT_GT(out.observed_pixels, 0u);
  EXPECT_GT(out.filled_pixels, 0u);
}

}  // namespace
}  // namespace skydome
