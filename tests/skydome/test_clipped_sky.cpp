// CheckAgainstClippedSky: the factor that makes a model meet the clipped open sky's lower bounds,
// on cases whose answer is known in closed form, and the lower-bound property on an overcast sky
// (Moon and Spencer's (1 + 2 cos theta) / 3) seen through a camera that clips it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/sky/clipped_sky.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;

SkyModelRgb Uniform(const Eigen::Vector3d& rgb) {
  return [rgb](const Eigen::Vector3d&) { return rgb; };
}

// Moon and Spencer's overcast gradation times `scale`, zero below the horizon.
SkyModelRgb MoonSpencer(const Eigen::Vector3d& scale) {
  return [scale](const Eigen::Vector3d& d) -> Eigen::Vector3d {
    const double cos_theta = d.normalized().z();
    if (cos_theta < 0) return Eigen::Vector3d::Zero();
    return scale * (1 + 2 * cos_theta) / 3;
  };
}

SkySample At(double zenith_rad, double azimuth_rad, const Eigen::Vector3f& rgb) {
  SkySample s;
  s.dir_enu = {std::sin(zenith_rad) * std::sin(azimuth_rad), std::sin(zenith_rad) * std::cos(azimuth_rad),
               std::cos(zenith_rad)};
  s.rgb = rgb;
  return s;
}

// Samples whose bound is k times the uniform model 1 for k = 1 .. n (channel c only).
std::vector<SkySample> Ramp(int n) {
  std::vector<SkySample> samples;
  for (int k = 1; k <= n; ++k) samples.push_back(At(0.3 + 0.01 * k, 0.1 * k, Eigen::Vector3f::Constant(float(k))));
  return samples;
}

TEST(ClippedSky, BoundsAFixedFactorAboveTheModelGiveThatFactor) {
  std::vector<SkySample> samples;
  for (int i = 0; i < 40; ++i) samples.push_back(At(0.02 * i, 0.7 * i, Eigen::Vector3f(2.5f, 5.0f, 7.5f)));
  const ClippedSkyCheck c = CheckAgainstClippedSky(Uniform({1, 2, 3}), samples, 100, 95);
  EXPECT_TRUE(c.lifted);
  EXPECT_NEAR(c.lift[0], 2.5, 1e-6);
  EXPECT_NEAR(c.lift[1], 2.5, 1e-6);
  EXPECT_NEAR(c.lift[2], 2.5, 1e-6);
  EXPECT_EQ(c.below_share, Eigen::Vector3d::Ones());
  EXPECT_DOUBLE_EQ(c.clipped_share, 0.95);
  EXPECT_EQ(c.samples, 40);
}

TEST(ClippedSky, TheLiftMeetsTheAskedShareOfTheBoundsAndNoMore) {
  // Bounds 1 .. 40 over a model of 1: meeting 90 % of them takes 36, all of them 40, half 20.
  const std::vector<SkySample> samples = Ramp(40);
  for (const auto& [share, expected] : std::vector<std::pair<double, double>>{{0.9, 36}, {1.0, 40}, {0.5, 20}}) {
    ClippedSkyOptions o;
    o.met_share = share;
    const ClippedSkyCheck c = CheckAgainstClippedSky(Uniform({1, 1, 1}), samples, 40, 40, o);
    EXPECT_NEAR(c.lift[0], expected, 1e-9) << share;
    // The property itself, counted on the raised model.
    const SkyModelRgb raised = ScaledSkyModel(Uniform({1, 1, 1}), c.lift);
    int met = 0;
    for (const SkySample& s : samples) met += raised(s.dir_enu)[0] >= s.rgb[0];
    EXPECT_GE(met, std::ceil(share * 40)) << share;
    EXPECT_LT(met - 1, std::ceil(share * 40)) << share << ": a smaller factor would have done";
  }
}

TEST(ClippedSky, NothingIsRaisedBelowTheClippedShareOrWhereTheModelIsBrighter) {
  const std::vector<SkySample> samples = Ramp(40);
  // 80 % of the open sky clipped: below the default 90 %, counted but not acted on.
  const ClippedSkyCheck few = CheckAgainstClippedSky(Uniform({1, 1, 1}), samples, 1000, 800);
  EXPECT_FALSE(few.lifted);
  EXPECT_EQ(few.lift, Eigen::Vector3d::Ones());
  EXPECT_NEAR(few.below_share[0], 39.0 / 40.0, 1e-12);  // all but the bound equal to the model
  // A model above every bound needs nothing.
  const ClippedSkyCheck bright = CheckAgainstClippedSky(Uniform({50, 50, 50}), samples, 40, 40);
  EXPECT_FALSE(bright.lifted);
  EXPECT_EQ(bright.below_share, Eigen::Vector3d::Zero());
  // Too few samples to conclude anything.
  const ClippedSkyCheck thin = CheckAgainstClippedSky(Uniform({1, 1, 1}), Ramp(5), 5, 5);
  EXPECT_FALSE(thin.lifted);
}

TEST(ClippedSky, AZeroBoundSaysNothingAboutItsChannel) {
  std::vector<SkySample> samples;
  for (int i = 0; i < 30; ++i) samples.push_back(At(0.5, 0.2 * i, Eigen::Vector3f(3.0f, 0.0f, 0.0f)));
  const ClippedSkyCheck c = CheckAgainstClippedSky(Uniform({1, 1, 1}), samples, 30, 30);
  EXPECT_NEAR(c.lift[0], 3.0, 1e-6);
  EXPECT_EQ(c.lift[1], 1.0);
  EXPECT_EQ(c.lift[2], 1.0);
}

TEST(ClippedSky, AnOvercastSkyClippedByTheCameraIsRaisedToALowerBoundOfItself) {
  // The true deck is 5 x (1 + 2 cos theta) / 3 in every channel; the camera clips at 1, below all
  // of it, so every direction stores 1. The model from what little was left unclipped has the
  // right shape at a fifth of the scale. Raised, it must reach the clip level at 90 % of the
  // directions and stay at or below the true sky everywhere: a lower bound, never above the truth.
  const SkyModelRgb truth = MoonSpencer(Eigen::Vector3d::Constant(5));
  const SkyModelRgb model = MoonSpencer(Eigen::Vector3d::Constant(1));
  std::vector<SkySample> clipped;
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < 12; ++j) clipped.push_back(At((i + 0.5) / 30 * kPi / 2, j * kPi / 6, Eigen::Vector3f::Ones()));
  }
  const ClippedSkyCheck c = CheckAgainstClippedSky(model, clipped, 400, 390);
  ASSERT_TRUE(c.lifted);
  const SkyModelRgb raised = ScaledSkyModel(model, c.lift);
  int met = 0;
  for (const SkySample& s : clipped) met += raised(s.dir_enu)[1] >= 1.0 - 1e-12;
  EXPECT_GE(met, 0.9 * clipped.size());
  for (int i = 0; i <= 90; ++i) {
    const SkySample s = At(i * kPi / 180, 0.4, Eigen::Vector3f::Zero());
    EXPECT_LE(raised(s.dir_enu)[1], truth(s.dir_enu)[1]) << "zenith " << i << " deg";
  }
  // The bound 1 over (1 + 2 cos theta) / 3: its 90 % quantile over these zenith angles lies
  // between 1 (the zenith) and 3 (the horizon).
  EXPECT_GT(c.lift[1], 1.0);
  EXPECT_LT(c.lift[1], 3.0);
}

TEST(ClippedSky, BadInputIsNamed) {
  std::vector<SkySample> samples = Ramp(30);
  samples[7].rgb[1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(CheckAgainstClippedSky(Uniform({1, 1, 1}), samples, 30, 30), InputError);
  EXPECT_THROW(CheckAgainstClippedSky(Uniform({1, 1, 1}), Ramp(30), 10, 30), InputError);
  EXPECT_THROW(CheckAgainstClippedSky(SkyModelRgb{}, Ramp(30), 30, 30), InputError);
  // A model of zero where the sky clipped: no factor raises it.
  EXPECT_THROW(CheckAgainstClippedSky(Uniform({0, 1, 1}), Ramp(30), 30, 30), ProcessingError);
  ClippedSkyOptions bad;
  bad.met_share = 0;
  EXPECT_THROW(CheckAgainstClippedSky(Uniform({1, 1, 1}), Ramp(30), 30, 30, bad), InputError);
}

}  // namespace
}  // namespace skydome
