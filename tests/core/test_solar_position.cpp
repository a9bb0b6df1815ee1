// SPA checked against the published example of Reda & Andreas (2004), Table A5.1, and against
// an independent low-precision formula (NOAA's solar calculator, after Meeus) at the extremes:
// subsolar point, night, polar day and night, southern hemisphere, the antimeridian.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/core/time.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

SolarPosition PublishedCase() {
  // 2003-10-17 12:30:30 local (UTC-7), 39.742476 N 105.1786 W, 1830.14 m, 820 mbar, 11 °C,
  // ΔT = 67 s, ΔUT1 = 0.
  SolarPositionOptions o;
  o.pressure_mbar = 820;
  o.temperature_C = 11;
  o.delta_t_s = 67;
  return ComputeSolarPosition(ParseIso8601("2003-10-17T12:30:30-07:00"),
                              {39.742476, -105.1786, 1830.14}, o);
}

// NOAA's solar position (the NOAA Solar Calculator spreadsheet, Meeus's low-precision
// formulas): geometric position, no refraction, no parallax; good to ~0.01 deg.
struct Noaa {
  double declination_deg, eot_min, zenith_deg, azimuth_deg;
};

Noaa NoaaSolarPosition(const UtcTime& t, double lat_deg, double lon_deg) {
  const double jc = (t.JulianDay() - 2451545.0) / 36525.0;
  const double l0 = std::fmod(280.46646 + jc * (36000.76983 + jc * 0.0003032), 360.0);
  const double m = 357.52911 + jc * (35999.05029 - 0.0001537 * jc);
  const double ecc = 0.016708634 - jc * (0.000042037 + 0.0000001267 * jc);
  const double c = std::sin(m * kDeg) * (1.914602 - jc * (0.004817 + 0.000014 * jc)) +
                   std::sin(2 * m * kDeg) * (0.019993 - 0.000101 * jc) +
                   std::sin(3 * m * kDeg) * 0.000289;
  const double omega = 125.04 - 1934.136 * jc;
  const double app_long = l0 + c - 0.00569 - 0.00478 * std::sin(omega * kDeg);
  const double mean_obliq =
      23 + (26 + (21.448 - jc * (46.815 + jc * (0.00059 - jc * 0.001813))) / 60) / 60;
  const double obliq = mean_obliq + 0.00256 * std::cos(omega * kDeg);
  const double decl = std::asin(std::sin(obliq * kDeg) * std::sin(app_long * kDeg)) / kDeg;
  const double y = std::pow(std::tan(obliq * kDeg / 2), 2);
  const double eot =
      4 / kDeg *
      (y * std::sin(2 * l0 * kDeg) - 2 * ecc * std::sin(m * kDeg) +
       4 * ecc * y * std::sin(m * kDeg) * std::cos(2 * l0 * kDeg) -
       0.5 * y * y * std::sin(4 * l0 * kDeg) - 1.25 * ecc * ecc * std::sin(2 * m * kDeg));
  const double minutes_utc =
      static_cast<double>(((t.unix_seconds % 86400) + 86400) % 86400) / 60.0 + t.fraction_s / 60;
  const double true_solar_min = std::fmod(minutes_utc + eot + 4 * lon_deg + 1440 * 2, 1440.0);
  const double hour_angle = true_solar_min / 4 - 180;
  const double cos_zen =
      std::sin(lat_deg * kDeg) * std::sin(decl * kDeg) +
      std::cos(lat_deg * kDeg) * std::cos(decl * kDeg) * std::cos(hour_angle * kDeg);
  const double zen = std::acos(std::clamp(cos_zen, -1.0, 1.0)) / kDeg;
  // Azimuth from north clockwise, from the ENU components of the direction.
  const double ha = hour_angle * kDeg, d = decl * kDeg, p = lat_deg * kDeg;
  const double east = -std::cos(d) * std::sin(ha);
  const double north = std::sin(d) * std::cos(p) - std::cos(d) * std::sin(p) * std::cos(ha);
  double az = std::atan2(east, north) / kDeg;
  if (az < 0) az += 360;
  return {decl, eot, zen, az};
}

double AngleDiffDeg(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d > 180) d -= 360;
  if (d < -180) d += 360;
  return std::abs(d);
}

SolarPositionOptions NoRefraction() {
  SolarPositionOptions o;
  o.pressure_mbar = 0;
  return o;
}

TEST(Spa, PublishedExampleIntermediateValues) {
  const SolarPosition p = PublishedCase();
  EXPECT_NEAR(p.julian_day, 2452930.312847, 5e-7);
  EXPECT_NEAR(p.heliocentric_longitude_deg, 24.0182616917, 5e-10);
  EXPECT_NEAR(p.heliocentric_latitude_deg, -0.0001011219, 5e-11);
  EXPECT_NEAR(p.earth_radius_au, 0.9965422974, 5e-11);
  EXPECT_NEAR(p.nutation_longitude_deg, -0.00399840, 5e-9);
  EXPECT_NEAR(p.nutation_obliquity_deg, 0.00166657, 5e-9);
  EXPECT_NEAR(p.true_obliquity_deg, 23.440465, 5e-7);
  EXPECT_NEAR(p.geocentric_right_ascension_deg, 202.22741, 5e-6);
  EXPECT_NEAR(p.geocentric_declination_deg, -9.31434, 5e-6);
  EXPECT_NEAR(p.observer_hour_angle_deg, 11.105900, 5e-6);
  EXPECT_NEAR(p.right_ascension_deg, 202.22704, 5e-6);
  EXPECT_NEAR(p.declination_deg, -9.316179, 5e-7);
  EXPECT_NEAR(p.hour_angle_deg, 11.10627, 5e-6);
  EXPECT_NEAR(90.0 - p.zenith_geometric_deg, 39.872046, 5e-7);
  EXPECT_NEAR(p.elevation_deg, 39.888378, 5e-7);
}

TEST(Spa, PublishedExampleZenithAndAzimuth) {
  const SolarPosition p = PublishedCase();
  EXPECT_NEAR(p.zenith_deg, 50.11162, 1e-5);
  EXPECT_NEAR(p.azimuth_deg, 194.34024, 1e-5);
  EXPECT_DOUBLE_EQ(p.delta_t_s, 67.0);
  // The published equation of time, 14.641503 min; NOAA's formula agrees to a few seconds.
  EXPECT_NEAR(p.equation_of_time_min, 14.641503, 5e-5);
  const Noaa noaa = NoaaSolarPosition(ParseIso8601("2003-10-17T19:30:30Z"), 39.742476, -105.1786);
  EXPECT_NEAR(p.equation_of_time_min, noaa.eot_min, 0.05);
}

TEST(Spa, AgreesWithNoaaFormulaAroundTheWorld) {
  const double lats[] = {-77.85, -33.87, 0.0, 23.44, 48.8443, 78.2};
  const double lons[] = {-179.99, -105.1786, 2.4237, 151.21, 179.99};
  for (const char* when : {"2011-07-19T09:12:31Z", "2003-10-17T19:30:30Z", "2024-02-29T23:59:59Z",
                           "1987-12-21T06:00:00Z"}) {
    const UtcTime t = ParseIso8601(when);
    for (double lat : lats) {
      for (double lon : lons) {
        const SolarPosition p = ComputeSolarPosition(t, {lat, lon, 0}, NoRefraction());
        const Noaa noaa = NoaaSolarPosition(t, lat, lon);
        // SPA includes parallax (<= 0.0025 deg); NOAA's low-precision terms ~0.01 deg.
        EXPECT_NEAR(p.zenith_deg, noaa.zenith_deg, 0.03) << when << " " << lat << " " << lon;
        if (noaa.zenith_deg > 1.0 && std::abs(lat) < 89) {
          EXPECT_LT(AngleDiffDeg(p.azimuth_deg, noaa.azimuth_deg),
                    0.05 / std::sin(noaa.zenith_deg * kDeg))
              << when << " " << lat << " " << lon;
        }
        EXPECT_NEAR(p.geocentric_declination_deg, noaa.declination_deg, 0.01);
      }
    }
  }
}

TEST(Spa, SunAtTheZenithOfTheSubsolarPoint) {
  // Subsolar point from NOAA's formula: latitude = declination, longitude where the true solar
  // time is noon. 2011-05-10T10:00Z: declination ~ +17.6, in the tropics.
  const UtcTime t = ParseIso8601("2011-05-10T10:00:00Z");
  const Noaa at_greenwich = NoaaSolarPosition(t, 0, 0);
  const double lon = -(600.0 + at_greenwich.eot_min - 720.0) / 4.0;
  const double lat = at_greenwich.declination_deg;
  EXPECT_GT(lat, 17.0);
  EXPECT_LT(lat, 23.44);
  const SolarPosition p = ComputeSolarPosition(t, {lat, lon, 0});
  EXPECT_LT(p.zenith_deg, 0.5);
  EXPECT_LT(p.zenith_geometric_deg, 0.05);
  const Eigen::Vector3d up = SunDirectionEnu(p);
  EXPECT_GT(up.z(), std::cos(0.5 * kDeg));
}

TEST(Spa, BelowTheHorizonAtNight) {
  // Paris, 01:00 local summer time: the sun is well below the horizon, no refraction applied.
  const SolarPosition p =
      ComputeSolarPosition(ParseIso8601("2011-07-19T01:00:00+02:00"), {48.8443, 2.4237, 35});
  EXPECT_GT(p.zenith_deg, 100.0);
  EXPECT_DOUBLE_EQ(p.zenith_deg, p.zenith_geometric_deg);
  EXPECT_LT(SunDirectionEnu(p).z(), 0.0);
}

TEST(Spa, PolarDayAndPolarNight) {
  // Longyearbyen, 78.2 N 15.6 E. Local solar midnight is ~22:58 UTC.
  const Geodetic site{78.2, 15.6, 0};
  const SolarPosition midnight_sun =
      ComputeSolarPosition(ParseIso8601("2011-06-21T22:58:00Z"), site);
  EXPECT_LT(midnight_sun.zenith_deg, 90.0);
  // At solar midnight the sun is due north, elevation ~ declination - colatitude = 23.44 - 11.8.
  EXPECT_LT(AngleDiffDeg(midnight_sun.azimuth_deg, 0.0), 1.0);
  EXPECT_NEAR(midnight_sun.elevation_deg, 23.44 - 11.8, 0.2);
  // The sun stays up all day: every hour of 21 June.
  for (int h = 0; h < 24; ++h) {
    UtcTime t = ParseIso8601("2011-06-21T00:00:00Z");
    t.unix_seconds += h * 3600;
    EXPECT_LT(ComputeSolarPosition(t, site).zenith_deg, 90.0) << h;
  }
  // Polar night: at solar noon of the winter solstice the sun is ~11.6 deg below the horizon.
  const SolarPosition noon = ComputeSolarPosition(ParseIso8601("2011-12-21T10:56:00Z"), site);
  EXPECT_GT(noon.zenith_deg, 90.0);
  EXPECT_NEAR(noon.elevation_deg, -23.44 + 11.8, 0.2);
  EXPECT_LT(AngleDiffDeg(noon.azimuth_deg, 180.0), 1.0);
}

TEST(Spa, SouthernHemisphereSunIsNorthAtNoon) {
  // Sydney, 33.87 S 151.21 E; solar noon on 19 July is ~02:00 UTC.
  const UtcTime t = ParseIso8601("2011-07-19T12:00:00+10:00");
  const SolarPosition p = ComputeSolarPosition(t, {-33.87, 151.21, 0});
  EXPECT_LT(AngleDiffDeg(p.azimuth_deg, 0.0), 5.0);
  EXPECT_LT(p.zenith_deg, 90.0);
  // Winter noon: zenith ~ latitude - declination = 33.87 + 20.8.
  EXPECT_NEAR(p.zenith_deg, 33.87 + 20.8, 1.0);
  const Eigen::Vector3d d = SunDirectionEnu(p);
  EXPECT_GT(d.y(), 0.5);  // north
}

TEST(Spa, BothSidesOfTheAntimeridianAgree) {
  for (const char* when : {"2011-07-19T00:00:00Z", "2011-07-19T06:00:00Z", "2011-07-19T12:00:00Z",
                           "2011-12-31T23:59:59Z"}) {
    const UtcTime t = ParseIso8601(when);
    for (double lat : {-40.0, 0.0, 52.0}) {
      const SolarPosition east = ComputeSolarPosition(t, {lat, 179.99, 0});
      const SolarPosition west = ComputeSolarPosition(t, {lat, -179.99, 0});
      // 0.02 deg of longitude moves the sun by at most 0.02 deg.
      EXPECT_NEAR(east.zenith_deg, west.zenith_deg, 0.025) << when << " " << lat;
      EXPECT_LT(AngleDiffDeg(east.azimuth_deg, west.azimuth_deg), 0.1) << when << " " << lat;
    }
  }
}

TEST(Spa, RefractionIsAboutHalfADegreeAtTheHorizon) {
  // Paris sunset, 19 July 2011 (~19:55 UTC): scan until the refracted sun sits on the horizon.
  const Geodetic site{48.8443, 2.4237, 35};
  UtcTime t = ParseIso8601("2011-07-19T19:30:00Z");
  double best = 1e9, refraction = 0;
  for (int s = 0; s < 3600; s += 5) {
    UtcTime ts = t;
    ts.unix_seconds += s;
    const SolarPosition with = ComputeSolarPosition(ts, site);
    const SolarPosition without = ComputeSolarPosition(ts, site, NoRefraction());
    EXPECT_DOUBLE_EQ(without.zenith_deg, without.zenith_geometric_deg);
    EXPECT_NEAR(with.zenith_geometric_deg, without.zenith_deg, 1e-12);
    if (std::abs(with.zenith_deg - 90.0) < best) {
      best = std::abs(with.zenith_deg - 90.0);
      refraction = without.zenith_deg - with.zenith_deg;
    }
  }
  EXPECT_LT(best, 0.02);
  // SPA's 0.5667 deg is the refraction of a body seen on the horizon (1010 mbar, 10 °C).
  EXPECT_NEAR(refraction, 0.57, 0.02);
}

TEST(Spa, DefaultDeltaTFollowsObservedValues) {
  // Observed ΔT (IERS / Espenak & Meeus tables): 1900 -2.7 s, 1950 29.1 s, 2000 63.8 s,
  // 2005 64.7 s; the polynomial fits them within ~1 s.
  EXPECT_NEAR(DeltaTEspenakMeeus(1900.0), -2.7, 1.0);
  EXPECT_NEAR(DeltaTEspenakMeeus(1950.0), 29.1, 1.0);
  EXPECT_NEAR(DeltaTEspenakMeeus(2000.0), 63.8, 1.0);
  EXPECT_NEAR(DeltaTEspenakMeeus(2005.0), 64.7, 1.0);
  EXPECT_NEAR(DecimalYear(ParseIso8601("2003-10-17T19:30:30Z")), 2003.0 + 9.5 / 12, 1e-12);
  // The polynomial pieces join without jumps at their boundaries.
  for (double y : {1600.0, 1700.0, 1800.0, 1860.0, 1900.0, 1920.0, 1941.0, 1961.0, 1986.0, 2005.0,
                   2050.0, 2150.0}) {
    EXPECT_NEAR(DeltaTEspenakMeeus(y - 1e-6), DeltaTEspenakMeeus(y), 2.0) << y;
  }
  // Defaulted ΔT changes the published case by far less than the tolerance of a dome.
  SolarPositionOptions o;
  o.pressure_mbar = 820;
  o.temperature_C = 11;
  const SolarPosition p = ComputeSolarPosition(ParseIso8601("2003-10-17T12:30:30-07:00"),
                                               {39.742476, -105.1786, 1830.14}, o);
  EXPECT_NEAR(p.delta_t_s, 64.6, 0.5);
  EXPECT_NEAR(p.zenith_deg, 50.11162, 1e-4);
}

TEST(Spa, SunDirectionEnuClosedForm) {
  const Eigen::Vector3d east = SunDirectionEnu(90, 90);
  EXPECT_NEAR(east.x(), 1, 1e-15);
  EXPECT_NEAR(east.z(), 0, 1e-15);
  const Eigen::Vector3d north = SunDirectionEnu(60, 0);
  EXPECT_NEAR(north.y(), std::sin(60 * kDeg), 1e-15);
  EXPECT_NEAR(north.z(), 0.5, 1e-15);
  const SolarPosition p = PublishedCase();
  const Eigen::Vector3d d = SunDirectionEnu(p);
  EXPECT_NEAR(d.norm(), 1, 1e-15);
  // Azimuth 194 deg: south and slightly west.
  EXPECT_LT(d.x(), 0);
  EXPECT_LT(d.y(), 0);
}

TEST(Spa, RejectsBadInputs) {
  const UtcTime t = ParseIso8601("2011-07-19T09:12:31Z");
  EXPECT_THROW(ComputeSolarPosition(t, {95, 0, 0}), InputError);
  EXPECT_THROW(ComputeSolarPosition(t, {-90.01, 0, 0}), InputError);
  EXPECT_THROW(ComputeSolarPosition(t, {0, 181, 0}), InputError);
  EXPECT_THROW(ComputeSolarPosition(t, {NAN, 0, 0}), InputError);
  EXPECT_THROW(ComputeSolarPosition(t, {0, 0, INFINITY}), InputError);
  SolarPositionOptions o;
  o.pressure_mbar = -1;
  EXPECT_THROW(ComputeSolarPosition(t, {0, 0, 0}, o), InputError);
  o = {};
  o.temperature_C = -300;
  EXPECT_THROW(ComputeSolarPosition(t, {0, 0, 0}, o), InputError);
  o = {};
  o.delta_t_s = NAN;
  EXPECT_THROW(ComputeSolarPosition(t, {0, 0, 0}, o), InputError);
  try {
    o = {};
    o.pressure_mbar = NAN;
    o.Validate();
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pressure_mbar"), std::string::npos);
  }
  EXPECT_THROW(ComputeSolarPosition(ParseIso8601("6001-01-01T00:00:00Z"), {0, 0, 0}), InputError);
  EXPECT_NO_THROW(ComputeSolarPosition(t, {90, 180, 0}));
  EXPECT_NO_THROW(ComputeSolarPosition(t, {-90, -180, 0}));
}

}  // namespace
}  // namespace skydome
