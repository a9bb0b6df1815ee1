// SkyModel: normalisation at the zenith, the lower hemisphere, per-channel coefficients, the
// horizon guard, validation that names the parameter, and the description and parameter counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/sky_model.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;
const PerezCoefficients<double> kClear{-1.0, -0.32, 10.0, -3.0, 0.45};

// The Perez formula written out here (Perez, Seals & Michalsky 1993, eq. 1), away from the horizon.
double PerezByHand(const PerezCoefficients<double>& k, double z, double gamma, double zs) {
  auto f = [&](double zz, double g) {
    return (1 + k.a * std::exp(k.b / std::cos(zz))) *
           (1 + k.c * std::exp(k.d * g) + k.e * std::cos(g) * std::cos(g));
  };
  return f(z, gamma) / f(0, zs);
}

void ExpectInputErrorMentioning(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one mentioning " << part;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(SkyModel, UniformIsItsRadianceAboveTheHorizonAndZeroBelow) {
  const SkyModel m = SkyModel::Uniform({2.0, 3.0, 4.0});
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(30 * kDeg, 0);
  EXPECT_EQ(m.RadianceRgb({0.3, -0.2, 0.9}, sun), Eigen::Vector3d(2, 3, 4));
  EXPECT_EQ(m.RadianceRgb({1, 0, 0}, sun), Eigen::Vector3d(2, 3, 4));  // the horizon itself
  EXPECT_EQ(m.RadianceRgb({1, 0, -1e-9}, sun), Eigen::Vector3d::Zero());
  EXPECT_EQ(m.ShapeParameterCountPerChannel(), 0);
  EXPECT_EQ(m.ParameterCount(), 3);
  EXPECT_EQ(m.Describe(), "uniform");
}

TEST(SkyModel, PerezIsLzAtTheZenithAndFollowsThePublishedFormula) {
  const SkyModel m = SkyModel::Perez(kClear, {1.5, 1.0, 0.5});
  for (double zs_deg : {0.0, 20.0, 60.0, 89.0}) {
    const Eigen::Vector3d sun = EnuFromZenithAzimuth(zs_deg * kDeg, 1.2);
    const Eigen::Vector3d zenith = m.RadianceRgb(Eigen::Vector3d::UnitZ(), sun);
    EXPECT_NEAR(zenith.x(), 1.5, 1e-14);
    EXPECT_NEAR(zenith.z(), 0.5, 1e-14);
    for (double z_deg : {10.0, 45.0, 80.0, 88.0}) {
      const Eigen::Vector3d w = EnuFromZenithAzimuth(z_deg * kDeg, 3.0);
      const double gamma = std::acos(std::clamp(w.dot(sun), -1.0, 1.0));
      const double expected = PerezByHand(kClear, z_deg * kDeg, gamma, zs_deg * kDeg);
      EXPECT_NEAR(m.RadianceRgb(w, sun).y(), expected, 1e-9 * expected);
    }
  }
  EXPECT_EQ(m.ShapeParameterCountPerChannel(), 5);
  EXPECT_EQ(m.ParameterCount(), 18);
  EXPECT_NE(m.Describe().find("a=-1 b=-0.32 c=10 d=-3 e=0.45"), std::string::npos) << m.Describe();
}

TEST(SkyModel, DirectionsNeedNotBeUnit) {
  const SkyModel m = SkyModel::Perez(kClear);
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(35 * kDeg, 2.0);
  const Eigen::Vector3d w(0.2, 0.5, 0.6);
  EXPECT_NEAR(m.RadianceRgb(7.0 * w, 0.1 * sun).x(), m.RadianceRgb(w.normalized(), sun).x(), 1e-12);
}

TEST(SkyModel, ChannelsKeepTheirOwnCoefficients) {
  const PerezCoefficients<double> overcast{4.0, -0.7, 0.0, -1.0, 0.0};
  const SkyModel m = SkyModel::PerezRgb({kClear, overcast, kClear});
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(40 * kDeg, 0);
  const Eigen::Vector3d near_sun = EnuFromZenithAzimuth(45 * kDeg, 0);
  const Eigen::Vector3d v = m.RadianceRgb(near_sun, sun);
  EXPECT_GT(v.x(), 3.0);
  EXPECT_LT(v.y(), 1.0);
  EXPECT_DOUBLE_EQ(v.x(), v.z());
  EXPECT_NE(m.Describe().find("G("), std::string::npos) << m.Describe();
}

TEST(SkyModel, HorizonGuardKeepsAnyBFinite) {
  // No indicatrix (c = e = 0), so only the gradation varies.
  // b > 0 would blow up as exp(b / cos Z) at the horizon; the guard caps cos Z at 0.01.
  const SkyModel m = SkyModel::Perez({0.5, 0.05, 0.0, -2.0, 0.0});
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(30 * kDeg, 0);
  const double horizon = m.RadianceRgb({0, 1, 0}, sun).x();
  const double guard_row = m.RadianceRgb(EnuFromZenithAzimuth(std::acos(kPerezMinCosZenith), 0), sun).x();
  EXPECT_TRUE(std::isfinite(horizon));
  EXPECT_NEAR(horizon, guard_row, 1e-12 * guard_row);
}

TEST(SkyModel, ValidationNamesTheParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  ExpectInputErrorMentioning([&] { SkyModel::Perez({-1, nan, 10, -3, 0.45}); }, "coefficient b");
  ExpectInputErrorMentioning([&] { SkyModel::Perez({-1, -0.3, 10, -3, inf}); }, "coefficient e");
  ExpectInputErrorMentioning(
      [&] { SkyModel::PerezRgb({kClear, kClear, {nan, -0.3, 1, -3, 0}}); }, "channel B");
  ExpectInputErrorMentioning([&] { SkyModel::Uniform({1, nan, 1}); }, "zenith radiance of channel G");
  ExpectInputErrorMentioning([&] { SkyModel::Uniform({1, -1, 1}); }, "negative");
  ExpectInputErrorMentioning([&] { SkyModel::Cie(0); }, "1, 2, ..., 15");
  SkyModel tampered = SkyModel::Cie(12);
  tampered.coefficients[1].c = 3;
  ExpectInputErrorMentioning([&] { tampered.Validate(); }, "not the standard's");
}

TEST(SkyModel, BadDirectionsAndUnnormalisableSkiesThrow) {
  const SkyModel m = SkyModel::Perez(kClear);
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(30 * kDeg, 0);
  EXPECT_THROW(m.RadianceRgb(Eigen::Vector3d::Zero(), sun), InputError);
  EXPECT_THROW(m.RadianceRgb({0, 0, 1}, {0, std::nan(""), 1}), InputError);
  // a = -2, b = 0: the gradation is -1 at the zenith, so no sky can be 1 there.
  const SkyModel negative = SkyModel::Perez({-2.0, 0.0, 0.0, -1.0, 0.0});
  ExpectInputErrorMentioning([&] { negative.RadianceRgb({0, 0, 1}, sun); }, "not positive at the zenith");
}

TEST(SkyModel, CieDescriptionCarriesTheNameAndTheTableNumbers) {
  const SkyModel m = SkyModel::Cie(13);
  EXPECT_EQ(m.Name(), "cie:13");
  EXPECT_NE(m.Describe().find("polluted atmosphere"), std::string::npos) << m.Describe();
  EXPECT_NE(m.Describe().find("c=16"), std::string::npos) << m.Describe();
  EXPECT_EQ(m.ParameterCount(), 3);
}

}  // namespace
}  // namespace skydome
