// The equal-area cells against the closed-form band boundaries (cos zenith = 1 - k / bands), a
// sample set dense in one corner capped per cell, and the fit of the capped set against the fit of
// a uniform set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <tuple>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_subsampling.hpp"
#include "skydome/sky/perez_fit.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d Dir(double cos_zenith, double azimuth_rad) {
  const double s = std::sqrt(1 - cos_zenith * cos_zenith);
  return {s * std::sin(azimuth_rad), s * std::cos(azimuth_rad), cos_zenith};
}

TEST(DomeSubsampling, CellsAreTheEqualAreaBandsAndSectors) {
  DomeSubsamplingOptions o;
  o.zenith_bands = 4;
  o.azimuth_sectors = 8;
  EXPECT_DOUBLE_EQ(DomeCellSolidAngleSr(o), 2 * kPi / 32);
  EXPECT_EQ(DomeCellIndex(Eigen::Vector3d::UnitZ(), o), 0);
  // Band k spans cos zenith in (1 - (k+1)/4, 1 - k/4]; sector j azimuth [j pi/4, (j+1) pi/4).
  EXPECT_EQ(DomeCellIndex(Dir(0.76, 0.1), o), 0);
  EXPECT_EQ(DomeCellIndex(Dir(0.74, 0.1), o), 8);
  EXPECT_EQ(DomeCellIndex(Dir(0.26, kPi / 2 + 0.1), o), 2 * 8 + 2);  // east of north-east
  EXPECT_EQ(DomeCellIndex(Dir(0.0, 2 * kPi - 0.01), o), 3 * 8 + 7);  // horizon, a hair west of north
  EXPECT_EQ(DomeCellIndex(Eigen::Vector3d(0, 1, -0.1), o), -1);
  // Uniform directions on the hemisphere fall evenly: each cell gets 1/32 of them.
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::map<int, int> counts;
  const int n = 320000;
  for (int i = 0; i < n; ++i) ++counts[DomeCellIndex(Dir(u(rng), 2 * kPi * u(rng)), o)];
  ASSERT_EQ(counts.size(), 32u);
  for (const auto& [cell, count] : counts) EXPECT_NEAR(count, n / 32.0, 5 * std::sqrt(n / 32.0)) << cell;
  EXPECT_THROW(DomeCellIndex(Eigen::Vector3d::Zero(), o), InputError);
  o.max_per_cell = 0;
  EXPECT_THROW(SubsampleEvenlyOverDome({}, o), InputError);
}

struct Sky {
  double a, b, c, d, e;
};

double Perez(const Sky& s, const Eigen::Vector3d& dir, const Eigen::Vector3d& sun) {
  const auto f = [&](double cz, double g) {
    return (1 + s.a * std::exp(s.b / std::max(cz, 0.01))) *
           (1 + s.c * std::exp(s.d * g) + s.e * std::pow(std::cos(g), 2));
  };
  return f(dir.z(), std::acos(std::clamp(dir.dot(sun), -1.0, 1.0))) / f(1, std::acos(sun.z()));
}

// The patch is 9 whole cells of the default 16 x 32 partition (bands 12-14, sectors 2-4), so that
// capping keeps exactly its share of the dome.
constexpr double kPatchCos[2] = {1.0 / 16, 4.0 / 16};
constexpr double kPatchAz[2] = {2 * kPi * 2 / 32, 2 * kPi * 5 / 32};

// Uniform samples plus a dense patch in one corner (north-east, low), with 1 % noise; whatever
// falls in the patch is `bias` too bright (haze), as a region seen by many images with a bias.
std::vector<SkySample> Samples(int uniform, int dense, unsigned seed, double bias) {
  const Sky sky{-1.0, -0.32, 10.0, -3.0, 0.45};
  const Eigen::Vector3d sun = Dir(std::cos(0.7), 3.5);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.01);
  std::vector<SkySample> out;
  for (int i = 0; i < uniform + dense; ++i) {
    const bool corner = i >= uniform;
    const Eigen::Vector3d d =
        corner ? Dir(kPatchCos[0] + 0.1875 * u(rng), kPatchAz[0] + (kPatchAz[1] - kPatchAz[0]) * u(rng))
               : Dir(u(rng), 2 * kPi * u(rng));
    SkySample s;
    s.dir_enu = d;
    s.source_id = corner ? 1 : 0;
    const double cz = d.z(), az = std::atan2(d.x(), d.y());
    const bool in_patch = cz > kPatchCos[0] && cz <= kPatchCos[1] && az >= kPatchAz[0] && az < kPatchAz[1];
    s.rgb.setConstant(float(Perez(sky, d, sun) * (1 + noise(rng)) * (in_patch ? 1 + bias : 1)));
    out.push_back(s);
  }
  return out;
}

TEST(DomeSubsampling, CapsADenseCornerAndKeepsTheChoiceIndependentOfOrder) {
  auto samples = Samples(3000, 30000, 2, 0.0);
  DomeSubsamplingOptions o;
  const auto kept = SubsampleEvenlyOverDome(samples, o);
  std::map<int, int> counts;
  for (const auto& s : kept) ++counts[DomeCellIndex(s.dir_enu, o)];
  for (const auto& [cell, count] : counts) EXPECT_LE(count, o.max_per_cell);
  EXPECT_LT(kept.size(), 512u * 16u);
  EXPECT_GT(kept.size(), 2500u);
  // Shuffled input: the same samples are kept.
  std::mt19937 rng(3);
  std::shuffle(samples.begin(), samples.end(), rng);
  auto kept2 = SubsampleEvenlyOverDome(samples, o);
  const auto key = [](const SkySample& s) {
    return std::make_tuple(s.dir_enu.x(), s.dir_enu.y(), s.dir_enu.z());
  };
  const auto less = [&](const SkySample& l, const SkySample& r) { return key(l) < key(r); };
  auto a = kept;
  std::sort(a.begin(), a.end(), less);
  std::sort(kept2.begin(), kept2.end(), less);
  ASSERT_EQ(a.size(), kept2.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(key(a[i]), key(kept2[i]));
  // Below the horizon: dropped.
  std::vector<SkySample> below(3);
  for (auto& s : below) s.dir_enu = Eigen::Vector3d(1, 0, -0.2);
  EXPECT_TRUE(SubsampleEvenlyOverDome(below, o).empty());
}

// What the run relies on when fast's cap per cell is decided after the images (fit_sparse_samples):
// each image's samples thinned to 16 a cell and their union thinned to 4 keep exactly what
// thinning all the samples to 4 at once keeps (a cell's first 4 in the hash order are among the
// first 4, so the first 16, of their own image).
TEST(DomeSubsampling, ThinningEachImageTo16ThenAllTo4KeepsWhatThinningAllTo4Keeps) {
  std::vector<SkySample> all = Samples(4000, 6000, 5, 0.0);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> image(0, 5);
  for (SkySample& s : all) s.source_id = static_cast<std::uint32_t>(image(rng));
  DomeSubsamplingOptions at4, at16;
  at4.max_per_cell = 4;
  at16.max_per_cell = 16;
  std::vector<SkySample> union16;
  for (std::uint32_t k = 0; k < 6; ++k) {
    std::vector<SkySample> one;
    for (const SkySample& s : all) {
      if (s.source_id == k) one.push_back(s);
    }
    const std::vector<SkySample> kept = SubsampleEvenlyOverDome(one, at16);
    union16.insert(union16.end(), kept.begin(), kept.end());
  }
  const auto key = [](const SkySample& s) {
    return std::make_tuple(s.source_id, s.dir_enu.x(), s.dir_enu.y(), s.dir_enu.z());
  };
  const auto sorted_keys = [&](const std::vector<SkySample>& v) {
    std::vector<decltype(key(v[0]))> keys;
    for (const SkySample& s : v) keys.push_back(key(s));
    std::sort(keys.begin(), keys.end());
    return keys;
  };
  const auto direct = sorted_keys(SubsampleEvenlyOverDome(all, at4));
  const auto staged = sorted_keys(SubsampleEvenlyOverDome(union16, at4));
  ASSERT_GT(direct.size(), 1000u);
  EXPECT_EQ(direct, staged);
}

TEST(DomeSubsampling, FitOfACappedDenseSetMatchesTheFitOfAUniformSet) {
  const Eigen::Vector3d sun = Dir(std::cos(0.7), 3.5);
  PerezFitOptions fo;
  fo.loss = PerezFitLoss::kL2;  // the bias is mild: a robust loss would hide what is tested
  fo.compute_covariance = false;
  fo.starts = {{"cie-12", {-1.0, -0.32, 10.0, -3.0, 0.45}}};
  const PerezFitResult uniform = FitPerezSky(Samples(6000, 0, 4, 0.2), sun, fo);
  const auto dense = Samples(6000, 60000, 4, 0.2);
  const PerezFitResult raw = FitPerezSky(dense, sun, fo);
  DomeSubsamplingOptions cap;
  cap.max_per_cell = 8;  // under the ~12 per cell of the 6000 uniform samples: nearly every cell full
  const PerezFitResult capped = FitPerezSky(SubsampleEvenlyOverDome(dense, cap), sun, fo);
  // Relative radiance RMS over the dome against the uniform set's fit.
  const auto rms = [&](const PerezFitResult& f) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    double sum = 0;
    for (int i = 0; i < 4000; ++i) {
      const Eigen::Vector3d d = Dir(u(rng), 2 * kPi * u(rng));
      sum += std::pow(f.RadianceEnu(d)[0] / uniform.RadianceEnu(d)[0] - 1, 2);
    }
    return std::sqrt(sum / 4000);
  };
  // The same biased sky seen uniformly is the reference. Capped, the patch (1.8 % of the hemisphere)
  // keeps its share of the samples; raw, it holds 10 samples in 11.
  EXPECT_LT(rms(capped), 0.003) << rms(raw);
  EXPECT_GT(rms(raw), 3 * rms(capped));
}

}  // namespace
}  // namespace skydome
