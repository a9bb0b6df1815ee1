// The atmosphere against outside references: Bucholtz (1995) and Nicolet (1984) for Rayleigh
// scattering, the solar constant for the sun's spectrum, closed-form phase-function integrals, the
// plane-parallel single-scattering solution and Beer's law.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/simulation/atmosphere.hpp"
#include "skydome/sky/dome_grid.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// Bucholtz (1995), Appl. Opt. 34(15) 2765: his fit of the Rayleigh optical depth of the U.S.
// Standard Atmosphere 1962 at sea level, tau = A l^-(B + C l + D / l), l in um, with the
// coefficients of the 0.2-0.5 um and > 0.5 um ranges.
double BucholtzOpticalDepth(double wavelength_nm) {
  const double l = wavelength_nm / 1000;
  const bool short_wave = l <= 0.5;
  const double a = short_wave ? 6.50362e-3 : 8.64627e-3;
  const double b = short_wave ? 3.55212 : 3.99668;
  const double c = short_wave ? 1.35579 : 1.10298e-3;
  const double d = short_wave ? 0.11563 : 2.71393e-2;
  return a * std::pow(l, -(b + c * l + d / l));
}

// Bucholtz's fit of the cross-section (cm^2), same exponents.
double BucholtzCrossSectionCm2(double wavelength_nm) {
  const double l = wavelength_nm / 1000;
  const bool short_wave = l <= 0.5;
  const double a = short_wave ? 3.01577e-28 : 4.01061e-28;
  const double b = short_wave ? 3.55212 : 3.99668;
  const double c = short_wave ? 1.35579 : 1.10298e-3;
  const double d = short_wave ? 0.11563 : 2.71393e-2;
  return a * std::pow(l, -(b + c * l + d / l));
}

// Nicolet (1984), Planet. Space Sci. 32, 1467: sigma = 4.02e-28 / l^(4 + x) cm^2,
// x = 0.389 l + 0.09426 / l - 0.3228 below 0.55 um, x = 0.04 above (+-0.5 %).
double NicoletCrossSectionCm2(double wavelength_nm) {
  const double l = wavelength_nm / 1000;
  const double x = l < 0.55 ? 0.389 * l + 0.09426 / l - 0.3228 : 0.04;
  return 4.02e-28 / std::pow(l, 4 + x);
}

AtmosphereParams RayleighOnly(const Spectrum& wavelengths_nm) {
  AtmosphereParams p;
  p.wavelengths_nm = wavelengths_nm;
  p.angstrom_turbidity = 0;
  p.ozone_column_du = 0;
  return p;
}

Eigen::Vector3d Up() { return {0, 0, 1}; }

TEST(Atmosphere, RayleighOpticalDepthAtSeaLevelMatchesBucholtz1995) {
  const SingleScatteringSky sky(RayleighOnly({400, 500, 550, 700, 450, 600, 650, 1000}));
  const Spectrum tau =
      sky.OpticalDepth(sky.ColumnToTop(sky.PlanetFromEnu(Eigen::Vector3d::Zero()), Up(), 4000));
  for (int i = 0; i < kBandCount; ++i) {
    const double l = sky.params().wavelengths_nm[i];
    // Our column is p / (m g) at 1013.25 hPa; Bucholtz integrated the 1962 standard atmosphere.
    // Measured: 0.1 % to 0.4 % below his values from 400 to 1000 nm.
    EXPECT_NEAR(tau[i] / BucholtzOpticalDepth(l), 1.0, 0.006) << l << " nm: " << tau[i];
  }
  // The values themselves (Bucholtz's fit, U.S. 1962 at sea level): 0.361 at 400 nm, 0.143 at
  // 500, 0.0972 at 550, 0.0365 at 700.
  EXPECT_NEAR(tau[0], 0.361, 0.005);
  EXPECT_NEAR(tau[1], 0.1434, 0.002);
  EXPECT_NEAR(tau[2], 0.0972, 0.0015);
  EXPECT_NEAR(tau[3], 0.0365, 0.0006);
}

TEST(Atmosphere, RayleighCrossSectionMatchesBucholtzAndNicolet) {
  for (double l : {400.0, 450.0, 500.0, 550.0, 600.0, 700.0, 800.0}) {
    const double ours_cm2 = RayleighCrossSectionM2(l) * 1e4;
    EXPECT_NEAR(ours_cm2 / BucholtzCrossSectionCm2(l), 1.0, 0.01) << l;
    EXPECT_NEAR(ours_cm2 / NicoletCrossSectionCm2(l), 1.0, 0.01) << l;
  }
  // The King factor against (6 + 3 rho) / (6 - 7 rho) with Young's (1980) depolarisation of air
  // in the visible, rho = 0.0279.
  const double rho = 0.0279;
  EXPECT_NEAR(AirKingFactor(550), (6 + 3 * rho) / (6 - 7 * rho), 0.002);
  // Peck & Reeder's refractivity against Edlen's (1966) for standard air at 550 nm:
  // (n - 1) 1e8 = 8342.13 + 2406030 / (130 - s^2) + 15997 / (38.9 - s^2), s = 1 / l (um^-1).
  const double s2 = std::pow(1 / 0.55, 2);
  EXPECT_NEAR(AirRefractivity(550) * 1e8, 8342.13 + 2406030 / (130 - s2) + 15997 / (38.9 - s2),
              5.0);
}

TEST(Atmosphere, OpticalDepthScalesWithPressureNotScaleHeight) {
  AtmosphereParams p = RayleighOnly({400, 450, 500, 550, 600, 650, 700, 750});
  const SingleScatteringSky base(p);
  p.rayleigh_scale_height_m = 8500;
  const SingleScatteringSky taller(p);
  p.rayleigh_scale_height_m = 8000;
  p.surface_pressure_hpa = 800;
  const SingleScatteringSky high(p);
  const Eigen::Vector3d o = base.PlanetFromEnu(Eigen::Vector3d::Zero());
  const Spectrum t0 = base.OpticalDepth(base.ColumnToTop(o, Up(), 4000));
  const Spectrum t1 = taller.OpticalDepth(taller.ColumnToTop(o, Up(), 4000));
  const Spectrum t2 = high.OpticalDepth(high.ColumnToTop(o, Up(), 4000));
  for (int i = 0; i < kBandCount; ++i) {
    EXPECT_NEAR(t1[i] / t0[i], 1.0, 1e-4);
    EXPECT_NEAR(t2[i] / t0[i], 800 / 1013.25, 1e-4);
  }
}

TEST(Atmosphere, AerosolAndOzoneColumnsFollowTheirLaws) {
  AtmosphereParams p;
  p.wavelengths_nm = {550, 400, 450, 500, 600, 650, 700, 1000};
  p.angstrom_turbidity = 0.1;
  p.angstrom_exponent = 1.3;
  p.ozone_column_du = 0;
  const SingleScatteringSky aerosol(p);
  // Aerosol extinction integrated through the column: beta (l / 1 um)^-alpha.
  const Eigen::Vector3d o = aerosol.PlanetFromEnu(Eigen::Vector3d::Zero());
  const ColumnDensities c = aerosol.ColumnToTop(o, Up(), 4000);
  for (int i = 0; i < kBandCount; ++i) {
    const double l_um = p.wavelengths_nm[i] / 1000;
    EXPECT_NEAR(aerosol.aerosol_extinction_per_m()[i] * c.aerosol_m,
                0.1 * std::pow(l_um, -1.3), 2e-4)
        << p.wavelengths_nm[i];
  }
  // Ozone: the tent's column, in Dobson units (2.687e20 molecules m^-2 each), is the parameter.
  p.angstrom_turbidity = 0;
  p.ozone_column_du = 300;
  const SingleScatteringSky ozone(p);
  const double molecules_per_m2 = ozone.ozone_absorption_per_m()[0] / OzoneCrossSectionM2(550) *
                                  ozone.ColumnToTop(o, Up(), 4000).ozone_m;
  EXPECT_NEAR(molecules_per_m2 / 2.687e20, 300, 1.0);
  // Chappuis band: ozone's optical depth at 600 nm for 300 DU is ~0.04 (e.g. Gueymard's SMARTS
  // tables give 0.035-0.045), negligible at 400 nm.
  EXPECT_NEAR(OzoneCrossSectionM2(600) * 300 * 2.687e20, 0.04, 0.008);
  EXPECT_LT(OzoneCrossSectionM2(400) * 300 * 2.687e20, 1e-3);
}

TEST(Atmosphere, PhaseFunctionsIntegrateToOne) {
  // 2 pi int_{-1}^{1} P(mu) dmu by the composite Simpson rule on 20000 intervals.
  const auto integrate = [](auto f) {
    const int n = 20000;
    double s = 0;
    for (int i = 0; i <= n; ++i) {
      const double mu = -1 + 2.0 * i / n;
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      s += w * f(mu);
    }
    return 2 * kPi * s * (2.0 / n) / 3;
  };
  EXPECT_NEAR(integrate([](double mu) { return RayleighPhase(mu); }), 1.0, 1e-10);
  EXPECT_NEAR(integrate([](double mu) { return mu * RayleighPhase(mu); }), 0.0, 1e-12);
  for (double g : {-0.3, 0.0, 0.5, 0.76, 0.85}) {
    EXPECT_NEAR(integrate([g](double mu) { return HenyeyGreensteinPhase(mu, g); }), 1.0, 1e-6)
        << g;
    // HG's mean cosine is g.
    EXPECT_NEAR(integrate([g](double mu) { return mu * HenyeyGreensteinPhase(mu, g); }), g, 1e-6)
        << g;
  }
  EXPECT_DOUBLE_EQ(HenyeyGreensteinPhase(0.3, 0.0), 1 / (4 * kPi));
  EXPECT_DOUBLE_EQ(RayleighPhase(1.0), 2 * RayleighPhase(0.0));
}

TEST(Atmosphere, SolarSpectrumIntegratesToTheSolarConstant) {
  // Trapezoid from 100 nm to 100 um in 0.5 nm steps; a 5778 K blackbody of the sun's radius at
  // 1 AU gives sigma T^4 (R/AU)^2 = 1361 W m^-2, the measured total solar irradiance (Kopp & Lean
  // 2011, 1360.8 +- 0.5).
  double e = 0;
  for (double l = 100; l < 100000; l += 0.5) {
    e += 0.25 * (SolarSpectralIrradiance(l) + SolarSpectralIrradiance(l + 0.5));
  }
  EXPECT_NEAR(e, 1361, 8);
  EXPECT_NEAR(SolarSpectralIrradiance(500, 2.0), SolarSpectralIrradiance(500) / 4, 1e-12);
}

TEST(Atmosphere, CameraRgbIsWhiteForTheExtraterrestrialSun) {
  const CameraRgbMap map(DefaultWavelengthsNm());
  Spectrum sun{};
  for (int i = 0; i < kBandCount; ++i) sun[i] = SolarSpectralIrradiance(DefaultWavelengthsNm()[i]);
  const Eigen::Vector3d rgb = map.Rgb(sun);
  EXPECT_NEAR(rgb.x(), SolarSpectralIrradiance(550), 1e-12);
  EXPECT_NEAR(rgb.y(), SolarSpectralIrradiance(550), 1e-12);
  EXPECT_NEAR(rgb.z(), SolarSpectralIrradiance(550), 1e-12);
  // A lambda^-4 spectrum on top of the sun is bluer than the sun.
  Spectrum blue = sun;
  for (int i = 0; i < kBandCount; ++i) blue[i] *= std::pow(550 / DefaultWavelengthsNm()[i], 4);
  const Eigen::Vector3d b = map.Rgb(blue);
  EXPECT_GT(b.z() / b.x(), 2.0);
}

TEST(Atmosphere, DirectIrradianceFollowsBeersLaw) {
  // With the default 16 steps towards the sun the column is good to ~0.6 % of tau (the aerosol's
  // 1.2 km scale height is what the quadrature resolves worst); with 128 steps to 1e-3.
  for (int steps : {16, 128}) {
    AtmosphereParams p;
    p.sun_steps = steps;
    const double tolerance = steps == 16 ? 7e-3 : 1e-3;
    const SingleScatteringSky sky(p);
    const Eigen::Vector3d o = sky.PlanetFromEnu(Eigen::Vector3d::Zero());
    const Spectrum tau = sky.OpticalDepth(sky.ColumnToTop(o, Up(), 4000));
    const Spectrum overhead = sky.DirectIrradiance(Eigen::Vector3d::Zero(), Up());
    const Spectrum at60 =
        sky.DirectIrradiance(Eigen::Vector3d::Zero(), EnuFromZenithAzimuth(60 * kDeg, 1.0));
    for (int i = 0; i < kBandCount; ++i) {
      EXPECT_NEAR(overhead[i] / (sky.solar_irradiance()[i] * std::exp(-tau[i])), 1.0, tolerance)
          << steps;
      // Air mass 2 at 60 deg, less a little for the spherical shell (1.995 for 8 km).
      EXPECT_NEAR(at60[i] / (sky.solar_irradiance()[i] * std::exp(-2 * tau[i])), 1.0,
                  tolerance + 3e-3)
          << steps;
    }
    // The sun under the horizon is dark.
    const Spectrum set = sky.DirectIrradiance(Eigen::Vector3d::Zero(), {0, 1, -0.1});
    for (double v : set) EXPECT_EQ(v, 0.0);
  }
}

TEST(Atmosphere, RayleighSkyMatchesThePlaneParallelSingleScatteringSolution) {
  // One scatterer: the single-scattered radiance at the bottom of a plane-parallel layer of
  // optical depth tau, seen at cosine mu, sun at mu0, is
  // E0 P(cos gamma) mu0 / (mu0 - mu) (e^{-tau/mu0} - e^{-tau/mu}) whatever the vertical profile.
  AtmosphereParams p = RayleighOnly({400, 450, 500, 550, 600, 700, 850, 1000});
  p.view_steps = 256;
  p.sun_steps = 64;
  const SingleScatteringSky sky(p);
  const Eigen::Vector3d o = sky.PlanetFromEnu(Eigen::Vector3d::Zero());
  const Spectrum tau = sky.OpticalDepth(sky.ColumnToTop(o, Up(), 4000));
  const double sun_zenith = 40 * kDeg;
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(sun_zenith, 0.5);
  for (double view_zenith_deg : {0.0, 30.0, 50.0}) {
    for (double view_azimuth : {0.5, 2.0, 3.6}) {
      const Eigen::Vector3d view = EnuFromZenithAzimuth(view_zenith_deg * kDeg, view_azimuth);
      const Spectrum l = sky.Radiance(Eigen::Vector3d::Zero(), view, sun);
      const double mu = view.z(), mu0 = sun.z();
      for (int i = 0; i < kBandCount; ++i) {
        const double expected = sky.solar_irradiance()[i] * RayleighPhase(view.dot(sun)) * mu0 /
                                (mu0 - mu) * (std::exp(-tau[i] / mu0) - std::exp(-tau[i] / mu));
        EXPECT_NEAR(l[i] / expected, 1.0, 0.01)
            << view_zenith_deg << " deg, " << p.wavelengths_nm[i] << " nm";
      }
    }
  }
}

TEST(Atmosphere, SunColumnTableMatchesDirectMarching) {
  // The table March reads the sun's columns from, against a 2000-step march, at altitudes
  // 0-60 km and sun elevations from 2 to 90 deg: optical depth to 1 %, transmittance to 2e-3.
  const SingleScatteringSky sky{AtmosphereParams{}};
  for (double altitude : {0.0, 150.0, 900.0, 3000.0, 12000.0, 30000.0, 60000.0}) {
    for (double elevation_deg : {2.0, 5.0, 10.0, 25.0, 50.0, 90.0}) {
      const Eigen::Vector3d p(0, 0, sky.params().earth_radius_m + altitude);
      const Eigen::Vector3d s = EnuFromZenithAzimuth((90 - elevation_deg) * kDeg, 0.3);
      const Spectrum exact = sky.OpticalDepth(sky.ColumnToTop(p, s, 2000));
      const Spectrum table = sky.OpticalDepth(sky.SunColumnFromTable(p, s));
      for (int k = 0; k < kBandCount; ++k) {
        EXPECT_NEAR(table[k] / exact[k], 1.0, 1e-2) << altitude << " m, " << elevation_deg;
        EXPECT_NEAR(std::exp(-table[k]), std::exp(-exact[k]), 2e-3) << altitude << " m";
      }
    }
  }
  // Below the horizon of a point the table is in the Earth's shadow.
  const Eigen::Vector3d ground(0, 0, sky.params().earth_radius_m + 10);
  const Spectrum dark = sky.OpticalDepth(sky.SunColumnFromTable(ground, {0, 0.8, -0.6}));
  EXPECT_GT(dark[0], 1e3);
}

TEST(Atmosphere, LowerHemisphereIsZero) {
  const SingleScatteringSky sky{AtmosphereParams{}};
  const Spectrum l = sky.Radiance(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 1, -0.2).normalized(),
                                  Up());
  for (double v : l) EXPECT_EQ(v, 0.0);
}

TEST(Atmosphere, ValidateNamesTheField) {
  const auto fails_with = [](AtmosphereParams p, const char* field) {
    try {
      p.Validate();
    } catch (const InputError& e) {
      return std::string(e.what()).find(field) != std::string::npos;
    }
    return false;
  };
  AtmosphereParams p;
  p.aerosol_asymmetry = 1.0;
  EXPECT_TRUE(fails_with(p, "aerosol_asymmetry"));
  p = {};
  p.wavelengths_nm[3] = 200;
  EXPECT_TRUE(fails_with(p, "wavelengths_nm"));
  p = {};
  p.view_steps = 0;
  EXPECT_TRUE(fails_with(p, "view_steps"));
  p = {};
  p.angstrom_turbidity = NAN;
  EXPECT_TRUE(fails_with(p, "angstrom_turbidity"));
  p = {};
  p.earth_radius_m = -1;
  EXPECT_TRUE(fails_with(p, "earth_radius_m"));
  p = {};
  p.top_altitude_m = 5e3;
  EXPECT_TRUE(fails_with(p, "top_altitude_m"));
  EXPECT_THROW(SingleScatteringSky{p}, InputError);
  EXPECT_NO_THROW(AtmosphereParams{}.Validate());
}

}  // namespace
}  // namespace skydome
