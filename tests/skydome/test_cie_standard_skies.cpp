// The CIE standard skies against the standard's own formula written here in (Z, chi) with
// phi(90 deg) = 1 exactly, against the classical Moon & Spencer overcast sky and Radiance's gensky
// CIE clear sky (skybright.cal), and for the symmetry about the solar meridian.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/sky/cie_standard_skies.hpp"
#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/sky_model.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// ISO 15469 / CIE S 011, restated independently of the library: zenith angles in radians, the
// angular distance chi from the spherical law of cosines with azimuths (not ENU vectors).
double IsoRelativeLuminance(double a, double b, double c, double d, double e, double z,
                            double alpha, double zs, double alpha_s) {
  auto gradation = [&](double zz) {
    return zz >= kPi / 2 ? 1.0 : 1.0 + a * std::exp(b / std::cos(zz));
  };
  auto indicatrix = [&](double chi) {
    return 1.0 + c * (std::exp(d * chi) - std::exp(d * kPi / 2)) + e * std::cos(chi) * std::cos(chi);
  };
  const double cos_chi = std::cos(zs) * std::cos(z) +
                         std::sin(zs) * std::sin(z) * std::cos(std::abs(alpha - alpha_s));
  const double chi = std::acos(std::clamp(cos_chi, -1.0, 1.0));
  return indicatrix(chi) * gradation(z) / (indicatrix(zs) * gradation(0));
}

double ModelRelative(const SkyModel& m, double z, double alpha, double zs, double alpha_s) {
  return m.RadianceRgb(EnuFromZenithAzimuth(z, alpha), EnuFromZenithAzimuth(zs, alpha_s)).y();
}

TEST(CieStandardSkies, TableHoldsTheStandardsGroups) {
  // Spot checks of ISO 15469 Table 1 (Darula & Kittler 2002 give the same numbers).
  EXPECT_EQ(CieGradationOfType(1).a, 4.0);
  EXPECT_EQ(CieGradationOfType(1).b, -0.70);
  EXPECT_EQ(CieIndicatrixOfType(1).c, 0.0);
  EXPECT_EQ(CieGradationOfType(12).b, -0.32);
  EXPECT_EQ(CieIndicatrixOfType(12).c, 10.0);
  EXPECT_EQ(CieIndicatrixOfType(12).d, -3.0);
  EXPECT_EQ(CieIndicatrixOfType(12).e, 0.45);
  EXPECT_EQ(CieIndicatrixOfType(13).c, 16.0);
  EXPECT_EQ(CieIndicatrixOfType(15).c, 24.0);
  EXPECT_EQ(CieIndicatrixOfType(15).d, -2.8);
  EXPECT_EQ(CieGradationOfType(15).b, -0.15);
  EXPECT_EQ(CieGradationOfType(9).b, -0.55);
  EXPECT_EQ(CieGradationOfType(3).a, 1.1);
  for (int t = 1; t <= 15; ++t) EXPECT_EQ(CieSkyOfType(t).type, t);
  EXPECT_NE(std::string(CieSkyOfType(1).name).find("overcast"), std::string::npos);
  EXPECT_NE(std::string(CieSkyOfType(12).name).find("clear sky, low luminance turbidity"),
            std::string::npos);
  EXPECT_NE(std::string(CieSkyOfType(13).name).find("polluted"), std::string::npos);
  EXPECT_NE(std::string(CieSkyOfType(5).name).find("uniform"), std::string::npos);
}

TEST(CieStandardSkies, EveryTypeMatchesTheIsoFormula) {
  for (int t = 1; t <= 15; ++t) {
    const CieGradation g = CieGradationOfType(t);
    const CieIndicatrix i = CieIndicatrixOfType(t);
    const SkyModel m = SkyModel::Cie(t);
    for (double zs_deg : {0.0, 15.0, 35.0, 60.0, 85.0, 90.0}) {
      for (double z_deg : {0.0, 5.0, 30.0, 55.0, 75.0, 89.0, 90.0}) {
        for (double alpha_deg : {0.0, 45.0, 100.0, 180.0, 270.0, 333.0}) {
          const double zs = zs_deg * kDeg, z = z_deg * kDeg, alpha = alpha_deg * kDeg;
          const double alpha_s = 120 * kDeg;
          const double expected = IsoRelativeLuminance(g.a, g.b, i.c, i.d, i.e, z, alpha, zs, alpha_s);
          // 3.1e-7: the horizon guard's 1 + a exp(100 b) instead of 1 (types 14, 15).
          EXPECT_NEAR(ModelRelative(m, z, alpha, zs, alpha_s), expected, 1e-6 * expected)
              << "type " << t << " Z " << z_deg << " alpha " << alpha_deg << " Zs " << zs_deg;
        }
      }
    }
  }
}

TEST(CieStandardSkies, OvercastType1HorizonToZenithRatio) {
  // 1 / (1 + 4 e^-0.7) = 0.33486: the 1:3 of Moon & Spencer's overcast sky.
  const SkyModel m = SkyModel::Cie(1);
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(40 * kDeg, 0);
  const double horizon = m.RadianceRgb(EnuFromZenithAzimuth(kPi / 2, 1.0), sun).x();
  EXPECT_NEAR(horizon, 0.33486, 1e-5);
  EXPECT_NEAR(horizon, 1.0 / 3.0, 0.0016);
  EXPECT_DOUBLE_EQ(m.RadianceRgb(Eigen::Vector3d::UnitZ(), sun).x(), 1.0);
}

TEST(CieStandardSkies, OvercastType1ApproximatesMoonSpencer) {
  // Moon & Spencer (1942): L / Lz = (1 + 2 cos Z) / 3. The ISO type 1 follows it within 0.021 Lz
  // up to Z = 30 deg, 0.029 Lz up to 60 deg, and 0.092 Lz over the whole sky (it falls off faster
  // just above the horizon: largest gap near Z = 79 deg).
  const SkyModel m = SkyModel::Cie(1);
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(30 * kDeg, 2.0);
  double worst_30 = 0, worst_60 = 0, worst_90 = 0;
  for (int i = 0; i <= 900; ++i) {
    const double z = i * 0.1 * kDeg;
    const double moon_spencer = (1 + 2 * std::cos(z)) / 3;
    const double gap = std::abs(m.RadianceRgb(EnuFromZenithAzimuth(z, 0.7), sun).x() - moon_spencer);
    if (i <= 300) worst_30 = std::max(worst_30, gap);
    if (i <= 600) worst_60 = std::max(worst_60, gap);
    worst_90 = std::max(worst_90, gap);
  }
  EXPECT_LT(worst_30, 0.022);
  EXPECT_LT(worst_60, 0.029);
  EXPECT_LT(worst_90, 0.092);
  EXPECT_GT(worst_90, 0.09);  // the known departure near the horizon is there
}

TEST(CieStandardSkies, ClearType12MatchesGenskyCieClearSky) {
  // Radiance's skybright.cal (gensky -s/+s): (0.91 + 10 exp(-3 gamma) + 0.45 cos^2 gamma)
  // (1 - exp(-0.32 / cos Z)), normalised at the zenith. Its 0.91 rounds the standard's
  // 1 - 10 exp(-3 pi/2) = 0.910167, hence the 4e-4 tolerance.
  auto gensky = [](double z, double gamma) {
    const double cz = std::cos(z);
    const double g = cz > 0.01 ? 1 - std::exp(-0.32 / cz) : 1.0;
    return (0.91 + 10 * std::exp(-3 * gamma) + 0.45 * std::cos(gamma) * std::cos(gamma)) * g;
  };
  const SkyModel m = SkyModel::Cie(12);
  for (double zs_deg : {10.0, 30.0, 50.0, 70.0}) {
    const Eigen::Vector3d sun = EnuFromZenithAzimuth(zs_deg * kDeg, 200 * kDeg);
    const double zenith = gensky(0, zs_deg * kDeg);
    for (double z_deg = 0; z_deg < 89.5; z_deg += 7) {
      for (double a_deg = 0; a_deg < 360; a_deg += 30) {
        const Eigen::Vector3d w = EnuFromZenithAzimuth(z_deg * kDeg, a_deg * kDeg);
        const double gamma = std::acos(std::clamp(w.dot(sun), -1.0, 1.0));
        const double expected = gensky(z_deg * kDeg, gamma) / zenith;
        EXPECT_NEAR(m.RadianceRgb(w, sun).z(), expected, 4e-4 * expected) << z_deg << " " << a_deg;
      }
    }
  }
}

TEST(CieStandardSkies, Type5IsUniform) {
  const SkyModel m = SkyModel::Cie(5);
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(50 * kDeg, 1.0);
  for (double z_deg : {0.0, 40.0, 80.0, 90.0}) {
    EXPECT_NEAR(m.RadianceRgb(EnuFromZenithAzimuth(z_deg * kDeg, 3.0), sun).x(), 1.0, 1e-12);
  }
}

TEST(CieStandardSkies, SymmetricAboutTheSolarMeridian) {
  for (int t : {2, 7, 11, 12, 15}) {
    const SkyModel m = SkyModel::Cie(t);
    const double alpha_s = 135 * kDeg;
    const Eigen::Vector3d sun = EnuFromZenithAzimuth(45 * kDeg, alpha_s);
    for (double z_deg : {10.0, 45.0, 80.0}) {
      for (double delta_deg : {5.0, 60.0, 150.0}) {
        const Eigen::Vector3d left = EnuFromZenithAzimuth(z_deg * kDeg, alpha_s - delta_deg * kDeg);
        const Eigen::Vector3d right = EnuFromZenithAzimuth(z_deg * kDeg, alpha_s + delta_deg * kDeg);
        const double l = m.RadianceRgb(left, sun).x();
        EXPECT_NEAR(l, m.RadianceRgb(right, sun).x(), 1e-12 * l) << t;
      }
    }
  }
}

TEST(CieStandardSkies, ClearSkiesPeakAtTheSunAndDipNinetyDegreesAway) {
  const SkyModel m = SkyModel::Cie(12);
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(40 * kDeg, 90 * kDeg);
  const double at_sun = m.RadianceRgb(sun, sun).x();
  // By hand from ISO 15469: f(0) phi(40) / (f(40) phi(0)) = 11.360 x 0.34144 / (2.4062 x 0.27385).
  EXPECT_NEAR(at_sun, 5.888, 0.002);
  // The darkest region lies on the solar meridian opposite the sun, about 90 deg from it.
  const double dark = m.RadianceRgb(EnuFromZenithAzimuth(50 * kDeg, 270 * kDeg), sun).x();
  EXPECT_LT(dark, 1.0);
  EXPECT_GT(dark, 0.0);
}

TEST(CieStandardSkies, BadTypesAreRefusedListingTheValidOnes) {
  for (int t : {0, 16, -3}) {
    try {
      (void)CieSkyOfType(t);
      ADD_FAILURE() << t;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("1, 2, ..., 15"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::to_string(t)), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(SkyModel::Cie(16), InputError);
}

}  // namespace
}  // namespace skydome
