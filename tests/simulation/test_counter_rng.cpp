// Counter-based noise: SplitMix64 against its reference outputs, the moments of the uniform, normal
// and Poisson draws against their closed forms (bounds from the sampling error), and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "skydome/simulation/counter_rng.hpp"

namespace skydome {
namespace {

constexpr int kSamples = 200000;

TEST(SplitMix64, MatchesTheReferenceSequenceFromSeedZero) {
  // Vigna's splitmix64.c, state 0: next() adds the golden gamma then mixes, as SplitMix64 does.
  EXPECT_EQ(SplitMix64(0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(SplitMix64(0x9E3779B97F4A7C15ULL), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(SplitMix64(2 * 0x9E3779B97F4A7C15ULL), 0x06C45D188009454FULL);
}

TEST(CounterRng, SameKeySameDrawsOtherKeysOtherDraws) {
  CounterRng a(7, 1, 1234, 2), b(7, 1, 1234, 2);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.NextBits(), b.NextBits());
  const std::uint64_t first = CounterRng(7, 1, 1234, 2).NextBits();
  EXPECT_NE(first, CounterRng(8, 1, 1234, 2).NextBits());
  EXPECT_NE(first, CounterRng(7, 2, 1234, 2).NextBits());
  EXPECT_NE(first, CounterRng(7, 1, 1235, 2).NextBits());
  EXPECT_NE(first, CounterRng(7, 1, 1234, 1).NextBits());
}

TEST(CounterRng, UniformHasTheMomentsOfU01) {
  double sum = 0, sum2 = 0;
  for (int i = 0; i < kSamples; ++i) {
    CounterRng rng(1, 0, i, 0);
    const double u = rng.NextUniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / kSamples, var = sum2 / kSamples - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12 / kSamples));
  EXPECT_NEAR(var, 1.0 / 12,
              5 * std::sqrt(1.0 / 180 / kSamples));  // Var(s^2) = (mu4 - sigma^4) / n, 1/80 - 1/144 = 1/180
}

TEST(CounterRng, NormalHasZeroMeanUnitVarianceAndNoSkew) {
  double s1 = 0, s2 = 0, s3 = 0;
  for (int i = 0; i < kSamples; ++i) {
    CounterRng rng(3, 4, i, 1);
    const double z = rng.NextNormal();
    s1 += z, s2 += z * z, s3 += z * z * z;
  }
  EXPECT_NEAR(s1 / kSamples, 0.0, 5 / std::sqrt(double(kSamples)));
  EXPECT_NEAR(s2 / kSamples, 1.0, 5 * std::sqrt(2.0 / kSamples));
  EXPECT_NEAR(s3 / kSamples, 0.0, 5 * std::sqrt(15.0 / kSamples));
}

void ExpectPoissonMoments(double lambda) {
  double s1 = 0, s2 = 0;
  for (int i = 0; i < kSamples; ++i) {
    CounterRng rng(11, 0, i, 0);
    const double k = SamplePoisson(lambda, rng);
    ASSERT_EQ(k, std::round(k));
    ASSERT_GE(k, 0.0);
    s1 += k, s2 += k * k;
  }
  const double mean = s1 / kSamples, var = s2 / kSamples - mean * mean;
  EXPECT_NEAR(mean, lambda, 5 * std::sqrt(lambda / kSamples)) << lambda;
  // Var(s^2) = (mu4 - sigma^4) / n with mu4 = lambda (1 + 3 lambda) for a Poisson.
  EXPECT_NEAR(var, lambda, 5 * std::sqrt((lambda + 2 * lambda * lambda) / kSamples)) << lambda;
}

TEST(SamplePoisson, MeanAndVarianceEqualLambdaOnBothPaths) {
  ExpectPoissonMoments(0.3);
  ExpectPoissonMoments(5.0);
  ExpectPoissonMoments(63.0);  // last exact inversion
  ExpectPoissonMoments(64.0);  // first normal approximation
  ExpectPoissonMoments(5000.0);
}

TEST(SamplePoisson, SmallMeanFollowsThePmf) {
  const double lambda = 2.0;
  std::vector<int> counts(12, 0);
  for (int i = 0; i < kSamples; ++i) {
    CounterRng rng(5, 0, i, 0);
    const int k = static_cast<int>(SamplePoisson(lambda, rng));
    if (k < 12) ++counts[k];
  }
  double pmf = std::exp(-lambda);
  for (int k = 0; k < 8; ++k) {
    const double expected = pmf * kSamples;
    EXPECT_NEAR(counts[k], expected, 5 * std::sqrt(expected) + 1) << k;
    pmf *= lambda / (k + 1);
  }
}

TEST(SamplePoisson, ZeroOrNegativeMeanGivesZero) {
  CounterRng rng(1, 1, 1, 1);
  EXPECT_EQ(SamplePoisson(0.0, rng), 0.0);
  EXPECT_EQ(SamplePoisson(-3.0, rng), 0.0);
}

}  // namespace
}  // namespace skydome
