// The model and the veil offsets fitted in turn (skydome/sky/veil_refit.hpp), on a constructed
// case with a closed form: a uniform sky L seen by two affected images A and B, B with a veil v,
// the fit the samples' weighted mean. With p = B's share of the weight, the first fit is
// L + p v; each round takes B's offset v (1 - p^k) (A's, negative, is 0) and fits L + p^(k+1) v,
// so after R rounds the model is L + p^(R+1) v and the offset v (1 - p^R): the veil leaves the
// model geometrically, anchored by the unveiled image.
#include <gtest/gtest.h>

#include <cmath>

#include "skydome/core/error.hpp"
#include "skydome/sky/veil_refit.hpp"

namespace skydome {
namespace {

const Eigen::Vector3d kSky(1.0, 2.0, 4.0);
const Eigen::Vector3d kVeil(0.4, 0.3, 0.2);

// `n` samples of source `id` at (kSky + veil) and weight `w`, straight up and round the dome.
void AddSource(std::vector<SkySample>& out, std::uint32_t id, int n, float w, const Eigen::Vector3d& veil) {
  for (int i = 0; i < n; ++i) {
    SkySample s;
    const double az = 0.1 * i;
    s.dir_enu = {0.5 * std::cos(az), 0.5 * std::sin(az), 0.8};
    s.rgb = (kSky + veil).cast<float>();
    s.weight = w;
    s.source_id = id;
    s.reliable = false;
    out.push_back(s);
  }
}

// The uniform sky's fit: the weighted mean of the blue samples.
SkyModelRgb MeanFit(const std::vector<SkySample>& blue, const std::vector<SkySample>&) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double w = 0;
  for (const SkySample& s : blue) {
    sum += s.weight * s.rgb.cast<double>();
    w += s.weight;
  }
  const Eigen::Vector3d mean = sum / w;
  return [mean](const Eigen::Vector3d&) { return mean; };
}

struct Case {
  std::vector<SkySample> samples;
  double p = 0;  // B's share of the weight
};

Case TwoImages(int n_a, float w_a, int n_b, float w_b) {
  Case c;
  AddSource(c.samples, 0, n_a, w_a, Eigen::Vector3d::Zero());
  AddSource(c.samples, 1, n_b, w_b, kVeil);
  c.p = double(n_b) * w_b / (double(n_a) * w_a + double(n_b) * w_b);
  return c;
}

TEST(VeilRefit, TheVeilLeavesTheModelAsTheClosedFormSays) {
  for (const Case& c : {TwoImages(100, 1.0f, 100, 1.0f), TwoImages(60, 1.0f, 100, 3.0f)}) {
    const SkyModelRgb first = MeanFit(c.samples, c.samples);
    ASSERT_LT((first(Eigen::Vector3d::UnitZ()) - (kSky + c.p * kVeil)).norm(), 1e-6);
    for (int rounds : {1, 3, 8}) {
      VeilRefitOptions o;
      o.rounds = rounds;
      o.min_samples = 10;
      const VeilRefitResult r = RefitWithoutVeil(c.samples, c.samples, {0, 1}, first, o, MeanFit);
      EXPECT_EQ(r.rounds_run, rounds);
      const Eigen::Vector3d model = r.model(Eigen::Vector3d::UnitZ());
      const Eigen::Vector3d want = kSky + std::pow(c.p, rounds + 1) * kVeil;
      EXPECT_LT((model - want).cwiseAbs().maxCoeff(), 1e-5) << "p " << c.p << ", rounds " << rounds;
      ASSERT_EQ(r.offsets.count(0), 0u);  // A lies below the model: no offset
      ASSERT_EQ(r.offsets.count(1), 1u);
      const Eigen::Vector3d offset_want = (1 - std::pow(c.p, rounds)) * kVeil;
      EXPECT_LT((r.offsets.at(1) - offset_want).cwiseAbs().maxCoeff(), 1e-5);
    }
  }
}

TEST(VeilRefit, NoRoundsOrNoVeilKeepTheFirstFit) {
  Case veiled = TwoImages(50, 1.0f, 50, 1.0f);
  const SkyModelRgb first = MeanFit(veiled.samples, veiled.samples);
  int calls = 0;
  const auto counted = [&](const std::vector<SkySample>& b, const std::vector<SkySample>& s) {
    ++calls;
    return MeanFit(b, s);
  };
  VeilRefitOptions none;  // rounds 0
  VeilRefitResult r = RefitWithoutVeil(veiled.samples, veiled.samples, {0, 1}, first, none, counted);
  EXPECT_EQ(r.rounds_run, 0);
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(r.offsets.empty());
  EXPECT_EQ(r.model(Eigen::Vector3d::UnitZ()), first(Eigen::Vector3d::UnitZ()));

  // Both images alike: every offset is 0, so the first round stops before refitting.
  std::vector<SkySample> alike;
  AddSource(alike, 0, 50, 1.0f, Eigen::Vector3d::Zero());
  AddSource(alike, 1, 50, 1.0f, Eigen::Vector3d::Zero());
  VeilRefitOptions many;
  many.rounds = 16;
  r = RefitWithoutVeil(alike, alike, {0, 1}, MeanFit(alike, alike), many, counted);
  EXPECT_EQ(r.rounds_run, 0);
  EXPECT_EQ(calls, 0);

  // Too few samples in B (min_samples above its count): no offset, nothing refitted.
  many.min_samples = 51;
  r = RefitWithoutVeil(veiled.samples, veiled.samples, {0, 1}, first, many, counted);
  EXPECT_EQ(r.rounds_run, 0);
  // An unaffected B is never offset either.
  many.min_samples = 1;
  r = RefitWithoutVeil(veiled.samples, veiled.samples, {0}, first, many, counted);
  EXPECT_EQ(r.rounds_run, 0);
  EXPECT_EQ(calls, 0);
}

TEST(VeilRefit, SubtractingClampsAtZeroAndLeavesOtherSources) {
  std::vector<SkySample> s;
  AddSource(s, 0, 1, 1.0f, Eigen::Vector3d::Zero());
  AddSource(s, 1, 1, 1.0f, Eigen::Vector3d::Zero());
  const std::vector<SkySample> out = SubtractVeilOffsets(s, {{1, Eigen::Vector3d(0.5, 3.0, 0.0)}});
  EXPECT_EQ(out[0].rgb, s[0].rgb);
  EXPECT_FLOAT_EQ(out[1].rgb[0], 0.5f);
  EXPECT_FLOAT_EQ(out[1].rgb[1], 0.0f);  // 2 - 3, read as 0
  EXPECT_FLOAT_EQ(out[1].rgb[2], 4.0f);
}

TEST(VeilRefit, BadOptionsThrow) {
  Case c = TwoImages(10, 1.0f, 10, 1.0f);
  const SkyModelRgb first = MeanFit(c.samples, c.samples);
  VeilRefitOptions o;
  o.rounds = -1;
  EXPECT_THROW(RefitWithoutVeil(c.samples, c.samples, {0, 1}, first, o, MeanFit), InputError);
  o.rounds = 1;
  o.min_samples = 0;
  EXPECT_THROW(RefitWithoutVeil(c.samples, c.samples, {0, 1}, first, o, MeanFit), InputError);
  o.min_samples = 1;
  EXPECT_THROW(RefitWithoutVeil(c.samples, c.samples, {0, 1}, SkyModelRgb{}, o, MeanFit), InputError);
}

}  // namespace
}  // namespace skydome
