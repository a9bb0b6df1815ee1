// The bagged Perez sky (ModelSelectionOptions::perez_bags): the deal of every cell's samples into
// disjoint bags, checked by counting; a known Perez sky (typed here, Perez 1993) seen only over
// part of the dome and unevenly, recovered by the bags' mean; and the mean's distance from the
// truth against the bags' own distances (the triangle inequality: a mean of models is no farther
// from any sky than their average distance).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <set>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_subsampling.hpp"
#include "skydome/sky/model_selection.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d Dir(double zenith_deg, double azimuth_deg) {
  const double z = zenith_deg * kPi / 180, a = azimuth_deg * kPi / 180;
  return {std::sin(z) * std::sin(a), std::sin(z) * std::cos(a), std::cos(z)};
}

// Perez et al. (1993), relative to the zenith, with the horizon guard of docs/perez_fit.md.
struct PerezTyped {
  double a, b, c, d, e;
  double F(double cos_z, double gamma) const {
    return (1 + a * std::exp(b / std::max(cos_z, 0.01))) *
           (1 + c * std::exp(d * gamma) + e * std::cos(gamma) * std::cos(gamma));
  }
  Eigen::Vector3d Radiance(const Eigen::Vector3d& d, const Eigen::Vector3d& sun, const Eigen::Vector3d& lz) const {
    const double gamma = std::acos(std::clamp(d.dot(sun), -1.0, 1.0));
    return lz * (F(d.z(), gamma) / F(1.0, std::acos(sun.z())));
  }
};

const Eigen::Vector3d kLz{0.5, 0.8, 1.4};
const PerezTyped kClear{-0.9, -0.25, 6.0, -2.0, 0.2};  // between CIE types: no CIE sky is it

// A street's view: sky only within `max_zenith_deg` of the zenith, uniform in solid angle there,
// plus `dense` more samples crowded into a 10 x 10 deg patch (the part every image sees).
std::vector<SkySample> StreetView(const Eigen::Vector3d& sun, double max_zenith_deg, int n, int dense,
                                  double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  const double cz_min = std::cos(max_zenith_deg * kPi / 180);
  std::vector<SkySample> out;
  for (int i = 0; i < n + dense; ++i) {
    Eigen::Vector3d d;
    if (i < n) {
      const double cz = cz_min + (1 - cz_min) * u(rng), phi = 2 * kPi * u(rng), sz = std::sqrt(1 - cz * cz);
      d = {sz * std::sin(phi), sz * std::cos(phi), cz};
    } else {
      d = Dir(20 + 10 * u(rng), 30 + 10 * u(rng));
    }
    SkySample s;
    s.dir_enu = d;
    s.source_id = static_cast<std::uint32_t>(i % 4);
    Eigen::Vector3d v = kClear.Radiance(d, sun, kLz);
    for (int c = 0; c < 3; ++c) v[c] *= 1 + noise * g(rng);
    s.rgb = v.cast<float>();
    s.weight = 1.0f;
    out.push_back(s);
  }
  return out;
}

// RMS over the upper hemisphere within `max_zenith_deg` of the zenith (equal solid angle: uniform
// in cos zenith) of the relative error of `model` against the typed truth, all channels.
double HemisphereRmsRelative(const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& model,
                             const Eigen::Vector3d& sun, double max_zenith_deg = 90) {
  const double cz_min = std::cos(max_zenith_deg * kPi / 180);
  double sum = 0;
  int n = 0;
  for (int i = 0; i < 40; ++i) {
    const double cz = cz_min + (1 - cz_min) * (i + 0.5) / 40;
    for (int j = 0; j < 72; ++j) {
      const Eigen::Vector3d d = Dir(std::acos(cz) * 180 / kPi, j * 5.0);
      const Eigen::Vector3d m = model(d), t = kClear.Radiance(d, sun, kLz);
      for (int c = 0; c < 3; ++c) {
        sum += std::pow(m[c] / t[c] - 1, 2);
        ++n;
      }
    }
  }
  return std::sqrt(sum / n);
}

TEST(DealEvenlyOverDome, EverySampleAboveTheHorizonLandsInOneBagAndEveryCellIsDealtEvenly) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<SkySample> samples;
  for (int i = 0; i < 5000; ++i) {
    SkySample s;
    s.dir_enu = Eigen::Vector3d(u(rng), u(rng), i < 4000 ? std::abs(u(rng)) : -0.1 - std::abs(u(rng)));
    s.source_id = static_cast<std::uint32_t>(i);  // unique: identifies the sample
    s.rgb = Eigen::Vector3f::Ones();
    s.weight = 1.0f;
    samples.push_back(s);
  }
  const DomeSubsamplingOptions cells;
  const auto bags = DealEvenlyOverDome(samples, 3, cells);
  ASSERT_EQ(bags.size(), 3u);
  std::set<std::uint32_t> seen;
  std::map<int, std::array<int, 3>> per_cell;
  for (int b = 0; b < 3; ++b) {
    for (const SkySample& s : bags[b]) {
      EXPECT_TRUE(seen.insert(s.source_id).second) << "sample " << s.source_id << " dealt twice";
      EXPECT_LT(s.source_id, 4000u) << "a sample below the horizon was dealt";
      ++per_cell[DomeCellIndex(s.dir_enu, cells)][b];
    }
    // Each bag keeps the input order.
    EXPECT_TRUE(std::is_sorted(bags[b].begin(), bags[b].end(),
                               [](const SkySample& l, const SkySample& r) { return l.source_id < r.source_id; }));
  }
  EXPECT_EQ(seen.size(), 4000u);
  for (const auto& [cell, counts] : per_cell) {
    const auto [lo, hi] = std::minmax_element(counts.begin(), counts.end());
    EXPECT_LE(*hi - *lo, 1) << "cell " << cell;
    EXPECT_EQ(counts[0], *hi) << "cell " << cell << ": the first bag is dealt first";
  }
  // The input order does not matter.
  std::vector<SkySample> reversed(samples.rbegin(), samples.rend());
  const auto again = DealEvenlyOverDome(reversed, 3, cells);
  for (int b = 0; b < 3; ++b) {
    std::set<std::uint32_t> l, r;
    for (const SkySample& s : bags[b]) l.insert(s.source_id);
    for (const SkySample& s : again[b]) r.insert(s.source_id);
    EXPECT_EQ(l, r) << "bag " << b;
  }
  EXPECT_EQ(DealEvenlyOverDome(samples, 1, cells).front().size(), 4000u);
  EXPECT_THROW(DealEvenlyOverDome(samples, 0, cells), InputError);
}

TEST(PerezBagging, AKnownSkySeenUnevenlyOverHalfTheDomeIsRecoveredByTheBagsMean) {
  // Exact data: each bag's fit is the truth, so their mean is too, also where no sample lies.
  const Eigen::Vector3d sun = Dir(45, 120);
  const auto samples = StreetView(sun, 50, 1600, 1600, 0.0, 1);
  ModelSelectionOptions o;
  o.perez_bags = 4;
  const ModelSelectionResult r = SelectSkyModel(samples, samples, sun, o);
  ASSERT_EQ(r.chosen, "perez") << r.reason;
  ASSERT_EQ(r.perez_bags.size(), 4u) << r.reason;
  EXPECT_NE(r.reason.find("the model is the mean of 4 Perez fits"), std::string::npos) << r.reason;
  for (double zen : {0.0, 30.0, 50.0, 70.0, 85.0}) {
    for (double az : {0.0, 120.0, 250.0}) {
      const Eigen::Vector3d d = Dir(zen, az);
      const Eigen::Vector3d m = PerezBagRadiance(r.perez_bags, d), t = kClear.Radiance(d, sun, kLz);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c] / t[c], 1.0, 1e-3) << zen << " " << az << " " << c;
    }
  }
}

TEST(PerezBagging, TheBagsMeanIsNoFartherFromTheTruthThanTheBagsAreOnAverage) {
  // 3 % noise, sky within 55 deg of the zenith: the fits extrapolate to the horizon, each its own
  // way; the mean's error over the hemisphere is at most the bags' mean error (Minkowski).
  const Eigen::Vector3d sun = Dir(50, 200);
  const auto samples = StreetView(sun, 55, 1200, 800, 0.03, 2);
  ModelSelectionOptions o;
  o.perez_bags = 4;
  const ModelSelectionResult r = SelectSkyModel(samples, samples, sun, o);
  ASSERT_EQ(r.perez_bags.size(), 4u) << r.reason;
  double members = 0;
  for (const PerezFitResult& f : r.perez_bags)
    members += HemisphereRmsRelative([&](const Eigen::Vector3d& d) { return f.RadianceEnu(d); }, sun) / 4;
  const auto mean_model = [&](const Eigen::Vector3d& d) { return PerezBagRadiance(r.perez_bags, d); };
  const double bagged = HemisphereRmsRelative(mean_model, sun);
  EXPECT_LE(bagged, members + 1e-12);
  EXPECT_LT(bagged, 0.10);  // 0.076 here; the bags' mean 0.113, the one fit on all samples 0.097
  // Where the samples are, the mean is the truth to about the noise over sqrt(samples per bag).
  EXPECT_LT(HemisphereRmsRelative(mean_model, sun, 55), 0.01);
  // Deterministic: the same samples give the same bags.
  const ModelSelectionResult again = SelectSkyModel(samples, samples, sun, o);
  for (int b = 0; b < 4; ++b)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(again.perez_bags[b].channels[c].lz, r.perez_bags[b].channels[c].lz);
}

// ModelSelectionOptions::perez_bags_from_fit: the bags start from the whole fit's channel shapes.
// Exact data: every bag still lands on the truth; noisy data over half the dome: the mean keeps
// the convexity bound and the error of the bags started from the 16 starts (0.076).
TEST(PerezBagging, BagsStartedFromTheWholeFitRecoverTheSameSky) {
  ModelSelectionOptions o;
  o.perez_bags = 4;
  o.perez_bags_from_fit = true;
  {
    const Eigen::Vector3d sun = Dir(45, 120);
    const auto samples = StreetView(sun, 50, 1600, 1600, 0.0, 1);
    const ModelSelectionResult r = SelectSkyModel(samples, samples, sun, o);
    ASSERT_EQ(r.perez_bags.size(), 4u) << r.reason;
    for (const PerezFitResult& bag : r.perez_bags) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(bag.channels[c].start_name.rfind("fit-", 0), 0u) << bag.channels[c].start_name;
    }
    for (double zen : {0.0, 30.0, 50.0, 70.0, 85.0}) {
      for (double az : {0.0, 120.0, 250.0}) {
        const Eigen::Vector3d d = Dir(zen, az);
        const Eigen::Vector3d m = PerezBagRadiance(r.perez_bags, d), t = kClear.Radiance(d, sun, kLz);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c] / t[c], 1.0, 1e-3) << zen << " " << az << " " << c;
      }
    }
  }
  const Eigen::Vector3d sun = Dir(50, 200);
  const auto samples = StreetView(sun, 55, 1200, 800, 0.03, 2);
  const ModelSelectionResult r = SelectSkyModel(samples, samples, sun, o);
  ASSERT_EQ(r.perez_bags.size(), 4u) << r.reason;
  double members = 0;
  for (const PerezFitResult& f : r.perez_bags)
    members += HemisphereRmsRelative([&](const Eigen::Vector3d& d) { return f.RadianceEnu(d); }, sun) / 4;
  const double bagged = HemisphereRmsRelative([&](const Eigen::Vector3d& d) { return PerezBagRadiance(r.perez_bags, d); }, sun);
  std::printf("bags from the fit: mean %.4f, members %.4f\n", bagged, members);
  EXPECT_LE(bagged, members + 1e-12);
  EXPECT_LT(bagged, 0.10);
}

TEST(PerezBagging, BagsTooSmallForAFitAreNotMadeAndTheReasonSaysSo) {
  const Eigen::Vector3d sun = Dir(40, 60);
  const auto samples = StreetView(sun, 60, 400, 0, 0.01, 3);
  ModelSelectionOptions o;
  o.perez_bags = 8;  // 400 samples: bags of about 50, under min_perez_samples (60)
  const ModelSelectionResult r = SelectSkyModel(samples, samples, sun, o);
  ASSERT_EQ(r.chosen, "perez") << r.reason;
  EXPECT_TRUE(r.perez_bags.empty());
  EXPECT_NE(r.reason.find("not bagged: a bag of"), std::string::npos) << r.reason;
  o.perez_bags = 0;
  EXPECT_THROW(SelectSkyModel(samples, samples, sun, o), InputError);
  EXPECT_THROW(PerezBagRadiance({}, Dir(0, 0)), InputError);
}

}  // namespace
}  // namespace skydome
