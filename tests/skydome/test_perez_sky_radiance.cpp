// PerezSkyRadiance (the direction-free terms once) against the model written out from perez.hpp
// per direction, Lz f(theta, gamma) / f(0, theta_sun) with gamma = atan2(|d x s|, d . s): the
// same values to the bit, over random fits, suns and directions; the bags' mean as the sum in
// order over the count; and the refusals.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <random>

#include "skydome/core/error.hpp"
#include "skydome/sky/model_selection.hpp"
#include "skydome/sky/perez.hpp"
#include "skydome/sky/perez_fit.hpp"
#include "skydome/sky/perez_sky_radiance.hpp"

namespace skydome {
namespace {

PerezFitResult RandomFit(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PerezFitResult fit;
  const double sz = 1.5 * u(rng), sa = 6.28 * u(rng);
  fit.sun_dir_enu = Eigen::Vector3d(std::sin(sz) * std::sin(sa), std::sin(sz) * std::cos(sa), std::cos(sz));
  for (PerezChannelFit& c : fit.channels) {
    c.lz = 0.1 + 3 * u(rng);
    c.k = {-1 + 3 * u(rng), -0.1 - 3 * u(rng), 20 * u(rng), -0.1 - 5 * u(rng), u(rng) - 0.5};
  }
  return fit;
}

Eigen::Vector3d Written(const PerezFitResult& fit, const Eigen::Vector3d& dir) {
  const Eigen::Vector3d d = dir.normalized(), s = fit.sun_dir_enu;
  if (d.z() < 0) return Eigen::Vector3d::Zero();
  const double gamma = std::atan2(d.cross(s).norm(), d.dot(s));
  const double sun_zenith = std::atan2(std::hypot(s.x(), s.y()), s.z());
  Eigen::Vector3d out;
  for (int c = 0; c < 3; ++c)
    out[c] = fit.channels[c].lz * PerezRelativeToZenith(fit.channels[c].k, d.z(), gamma, sun_zenith);
  return out;
}

bool SameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

TEST(PerezSkyRadiance, TheSameValuesAsTheModelWrittenOutToTheBit) {
  std::mt19937 rng(17);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int f = 0; f < 50; ++f) {
    const PerezFitResult fit = RandomFit(rng);
    const PerezSkyRadiance sky(fit);
    for (int t = 0; t < 400; ++t) {
      Eigen::Vector3d d(g(rng), g(rng), t % 40 == 0 ? 0.0 : g(rng));  // some on the horizon
      d *= t % 3 == 0 ? 1.0 : 7.5;  // not unit
      EXPECT_TRUE(SameBits(sky(d), Written(fit, d))) << f << " " << t;
      EXPECT_TRUE(SameBits(fit.RadianceEnu(d), Written(fit, d)));
    }
  }
}

TEST(PerezSkyRadiance, TheBagsMeanIsTheSumInOrderOverTheCount) {
  std::mt19937 rng(3);
  std::vector<PerezFitResult> bags;
  for (int b = 0; b < 4; ++b) bags.push_back(RandomFit(rng));
  const PerezBagSkyRadiance mean(bags);
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(0.1, 0.2, 0.9), Eigen::Vector3d(1, 0, 0.01), Eigen::Vector3d(0, 0, 1)}) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const PerezFitResult& b : bags) sum += Written(b, d);
    EXPECT_TRUE(SameBits(mean(d), sum / 4.0));
    EXPECT_TRUE(SameBits(PerezBagRadiance(bags, d), sum / 4.0));
  }
}

TEST(PerezSkyRadiance, BadDirectionsAndNoBagsAreRefused) {
  std::mt19937 rng(1);
  const PerezSkyRadiance sky(RandomFit(rng));
  EXPECT_THROW(sky(Eigen::Vector3d::Zero()), InputError);
  EXPECT_THROW(sky(Eigen::Vector3d(std::nan(""), 0, 1)), InputError);
  EXPECT_TRUE(sky(Eigen::Vector3d(0, 1, -0.2)).isZero());
  EXPECT_THROW(PerezBagSkyRadiance(std::vector<PerezFitResult>{}), InputError);
}

}  // namespace
}  // namespace skydome
