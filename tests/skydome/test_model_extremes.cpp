// Model skies at the extremes of issue 6: the sun at the zenith, on the horizon and below it,
// Perez parameters at the edge of the physical domain, and directions at 85-90 deg where
// exp(b / cos theta) underflows, overflows or the horizon guard acts. The reference is Perez's
// formula typed here in long double, not the library's.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_io.hpp"
#include "skydome/sky/irradiance.hpp"
#include "skydome/sky/sky_model.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct K {
  double a, b, c, d, e;
};

long double Typed(const K& k, double cos_z, double gamma) {
  const long double cz = std::max(cos_z, 0.01);
  const long double g = 1 + k.a * std::exp(static_cast<long double>(k.b) / cz);
  const long double i = 1 + k.c * std::exp(static_cast<long double>(k.d) * gamma) +
                        k.e * std::cos(static_cast<long double>(gamma)) * std::cos(static_cast<long double>(gamma));
  return g * i;
}

long double TypedRelative(const K& k, const Eigen::Vector3d& d, const Eigen::Vector3d& sun) {
  const double gamma = std::acos(std::clamp(d.normalized().dot(sun.normalized()), -1.0, 1.0));
  const double sun_zenith = std::acos(std::clamp(sun.normalized().z(), -1.0, 1.0));
  return Typed(k, d.normalized().z(), gamma) / Typed(k, 1.0, sun_zenith);
}

void ExpectFiniteNonNegative(const Dome& dome, const std::string& what) {
  for (float v : dome.rgb) {
    ASSERT_TRUE(std::isfinite(v)) << what;
    ASSERT_GE(v, 0.0f) << what;
  }
}

TEST(ModelExtremes, EdgeOfThePhysicalDomainMatchesTheTypedFormulaEverywhere) {
  const K cases[] = {
      {-1.0, -1e-4, 0.0, -1.0, 0.0},    // b -> 0 with a = -1: the gradation is ~1e-4 at every zenith
      {-1.0, -0.32, 30.0, -10.0, 0.3},  // large c with steep d: a needle of circumsolar light
      {4.0, -100.0, 0.0, -1.0, 0.0},    // exp(-100 / cos) underflows already at the zenith
      {-0.99, -0.01, 100.0, -50.0, -0.9},
  };
  const double sun_zeniths_deg[] = {0.0, 45.0, 85.0, 89.99, 90.0, 94.0};
  for (const K& k : cases) {
    const SkyModel m = SkyModel::Perez({k.a, k.b, k.c, k.d, k.e});
    for (double sz : sun_zeniths_deg) {
      const Eigen::Vector3d sun = EnuFromZenithAzimuth(sz * kDeg, 200 * kDeg);
      const Dome dome = RenderModelDome(m, sun, 64);
      ExpectFiniteNonNegative(dome, m.Describe());
      for (double z : {0.0, 30.0, 85.0, 88.0, 89.5, 89.9, 90.0}) {
        for (double az : {0.0, 200.0, 20.0}) {
          const Eigen::Vector3d d = EnuFromZenithAzimuth(z * kDeg, az * kDeg);
          const long double want = TypedRelative(k, d, sun);
          const double got = m.RadianceRgb(d, sun).x();
          ASSERT_TRUE(std::isfinite(got));
          EXPECT_NEAR(got, static_cast<double>(want), 1e-9 * static_cast<double>(want) + 1e-300)
              << m.Describe() << " sun " << sz << " dir " << z << "," << az;
        }
      }
    }
  }
}

TEST(ModelExtremes, AnOverflowingOrNegativeUserSkyIsRefusedNotClamped) {
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(40 * kDeg, 0);
  // b = +10: exp(10 / 0.01) = exp(1000) overflows at the horizon guard.
  try {
    RenderModelDome(SkyModel::Perez({0.5, 10.0, 0.0, -1.0, 0.0}), sun, 32);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("zenith"), std::string::npos) << e.what();
  }
  // c = -2, d = -3: the indicatrix 1 - 2 exp(-3 gamma) is 0.755 at the zenith (gamma = 40 deg)
  // but -1 towards the sun.
  try {
    RenderModelDome(SkyModel::Perez({0.0, -1.0, -2.0, -3.0, 0.0}), sun, 32);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("negative"), std::string::npos) << e.what();
  }
}

TEST(ModelExtremes, CieSkiesWithTheSunAtTheZenithHorizonAndInTwilightStayPhysical) {
  for (int type = 1; type <= 15; ++type) {
    for (double sz : {0.0, 60.0, 90.0, 93.0, 96.0}) {
      const Eigen::Vector3d sun = EnuFromZenithAzimuth(sz * kDeg, 135 * kDeg);
      const SkyModel m = SkyModel::Cie(type);
      const Dome dome = RenderModelDome(m, sun, 48);
      ExpectFiniteNonNegative(dome, m.Name() + " sun " + std::to_string(sz));
      const Eigen::Vector3d e = IrradianceOnPlane(dome, Eigen::Vector3d::UnitZ());
      EXPECT_GT(e.x(), 0.0);
      EXPECT_TRUE(e.allFinite());
    }
  }
}

TEST(ModelExtremes, WithTheSunAtTheZenithTheSkyIsSymmetricInAzimuth) {
  // gamma equals the zenith angle: every azimuth must give the same value (to rounding).
  const SkyModel m = SkyModel::Cie(12);
  const Eigen::Vector3d sun = Eigen::Vector3d::UnitZ();
  for (double z : {10.0, 50.0, 89.0}) {
    const double ref = m.RadianceRgb(EnuFromZenithAzimuth(z * kDeg, 0), sun).x();
    for (double az = 0; az < 360; az += 37) {
      EXPECT_NEAR(m.RadianceRgb(EnuFromZenithAzimuth(z * kDeg, az * kDeg), sun).x(), ref, 1e-12 * ref);
    }
  }
}

}  // namespace
}  // namespace skydome
