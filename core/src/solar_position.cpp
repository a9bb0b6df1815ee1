// NREL SPA (Reda & Andreas 2004), section 3 step by step; the equation of time from appendix A.1.
#include "skydome/core/solar_position.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "skydome/core/error.hpp"
#include "spa_terms.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadPerDeg = kPi / 180.0;
constexpr double kSunRadiusDeg = 0.26667;
constexpr double kJ2000 = 2451545.0;

double Rad(double deg) { return deg * kRadPerDeg; }
double Deg(double rad) { return rad / kRadPerDeg; }

double LimitDegrees(double deg) {
  const double r = std::fmod(deg, 360.0);
  return r < 0 ? r + 360.0 : r;
}

double Polynomial(std::initializer_list<double> coefficients, double x) {
  // Coefficients from the highest power down (Horner).
  double value = 0;
  for (double c : coefficients) value = value * x + c;
  return value;
}

// Σ_i (Σ_terms A cos(B + C JME)) JME^i / 1e8 (SPA eq. 9-11).
double EarthSeries(std::span<const std::span<const spa::PeriodicTerm>> series, double jme) {
  double total = 0;
  double power = 1;
  for (const auto& terms : series) {
    double sum = 0;
    for (const spa::PeriodicTerm& t : terms) sum += t.a * std::cos(t.b + t.c * jme);
    total += sum * power;
    power *= jme;
  }
  return total / 1e8;
}

struct Nutation {
  double longitude_deg;  // Δψ
  double obliquity_deg;  // Δε
};

Nutation ComputeNutation(double jce) {
  const double x[5] = {
      Polynomial({1.0 / 189474.0, -0.0019142, 445267.111480, 297.85036}, jce),
      Polynomial({-1.0 / 300000.0, -0.0001603, 35999.050340, 357.52772}, jce),
      Polynomial({1.0 / 56250.0, 0.0086972, 477198.867398, 134.96298}, jce),
      Polynomial({1.0 / 327270.0, -0.0036825, 483202.017538, 93.27191}, jce),
      Polynomial({1.0 / 450000.0, 0.0020708, -1934.136261, 125.04452}, jce),
  };
  double psi = 0, eps = 0;
  for (const spa::NutationTerm& t : spa::NutationTerms()) {
    double arg = 0;
    for (int j = 0; j < 5; ++j) arg += x[j] * t.y[j];
    arg = Rad(arg);
    psi += (t.a + t.b * jce) * std::sin(arg);
    eps += (t.c + t.d * jce) * std::cos(arg);
  }
  return {psi / 36000000.0, eps / 36000000.0};
}

// Mean obliquity of the ecliptic, arc seconds (SPA eq. 24, Laskar's polynomial in U = JME / 10).
double MeanObliquityArcsec(double jme) {
  return Polynomial(
      {2.45, 5.79, 27.87, 7.12, -39.05, -249.67, -51.38, 1999.25, -1.55, -4680.93, 84381.448},
      jme / 10.0);
}

// Atmospheric refraction correction of the true elevation e0 (SPA eq. 42), deg.
double RefractionDeg(double e0_deg, const SolarPositionOptions& o) {
  if (e0_deg < -(kSunRadiusDeg + o.atmospheric_refraction_deg)) return 0.0;
  return (o.pressure_mbar / 1010.0) * (283.0 / (273.0 + o.temperature_C)) * 1.02 /
         (60.0 * std::tan(Rad(e0_deg + 10.3 / (e0_deg + 5.11))));
}

void CheckFiniteField(double value, const char* field) {
  if (!std::isfinite(value))
    throw InputError(std::string("solar position: ") + field + " not finite");
}

void CheckRange(double value, double lo, double hi, const char* field) {
  CheckFiniteField(value, field);
  if (value < lo || value > hi) {
    throw InputError(std::string("solar position: ") + field + " = " + std::to_string(value) +
                     " outside " + std::to_string(lo) + ".." + std::to_string(hi));
  }
}

}  // namespace

void SolarPositionOptions::Validate() const {
  CheckRange(pressure_mbar, 0.0, 2000.0, "pressure_mbar");
  CheckFiniteField(temperature_C, "temperature_C");
  if (temperature_C <= -273.15 || temperature_C > 100.0) {
    throw InputError("solar position: temperature_C = " + std::to_string(temperature_C) +
                     " outside (-273.15, 100]");
  }
  if (delta_t_s) CheckRange(*delta_t_s, -1e5, 1e5, "delta_t_s");
  CheckRange(delta_ut1_s, -1.0, 1.0, "delta_ut1_s");
  CheckRange(atmospheric_refraction_deg, 0.0, 5.0, "atmospheric_refraction_deg");
}

double DecimalYear(const UtcTime& time) {
  const CivilUtc c = ToCivilUtc(time);
  return static_cast<double>(c.year) + (c.month - 0.5) / 12.0;
}

double DeltaTEspenakMeeus(double y) {
  if (y < -500) return Polynomial({32.0, 0.0, -20.0}, (y - 1820) / 100);
  if (y < 500) {
    return Polynomial(
        {0.0090316521, 0.022174192, -0.1798452, -5.952053, 33.78311, -1014.41, 10583.6}, y / 100);
  }
  if (y < 1600) {
    return Polynomial({0.0083572073, -0.005050998, -0.8503463, 0.319781, 71.23472, -556.01, 1574.2},
                      (y - 1000) / 100);
  }
  if (y < 1700) return Polynomial({1.0 / 7129, -0.01532, -0.9808, 120}, y - 1600);
  if (y < 1800) {
    return Polynomial({-1.0 / 1174000, 0.00013336, -0.0059285, 0.1603, 8.83}, y - 1700);
  }
  if (y < 1860) {
    return Polynomial({0.000000000875, -0.0000001699, 0.0000121272, -0.00037436, 0.0041116,
                       0.0068612, -0.332447, 13.72},
                      y - 1800);
  }
  if (y < 1900) {
    return Polynomial({1.0 / 233174, -0.0004473624, 0.01680668, -0.251754, 0.5737, 7.62}, y - 1860);
  }
  if (y < 1920) return Polynomial({-0.000197, 0.0061966, -0.0598939, 1.494119, -2.79}, y - 1900);
  if (y < 1941) return Polynomial({0.0020936, -0.076100, 0.84493, 21.20}, y - 1920);
  if (y < 1961) return Polynomial({1.0 / 2547, -1.0 / 233, 0.407, 29.07}, y - 1950);
  if (y < 1986) return Polynomial({-1.0 / 718, -1.0 / 260, 1.067, 45.45}, y - 1975);
  if (y < 2005) {
    return Polynomial({0.00002373599, 0.000651814, 0.0017275, -0.060374, 0.3345, 63.86}, y - 2000);
  }
  if (y < 2050) return Polynomial({0.005589, 0.32217, 62.92}, y - 2000);
  if (y < 2150) {
    const double u = (y - 1820) / 100;
    return -20 + 32 * u * u - 0.5628 * (2150 - y);
  }
  return Polynomial({32.0, 0.0, -20.0}, (y - 1820) / 100);
}

SolarPosition ComputeSolarPosition(const UtcTime& time, const Geodetic& site,
                                   const SolarPositionOptions& options) {
  options.Validate();
  CheckFiniteField(site.lat_deg, "latitude");
  CheckFiniteField(site.lon_deg, "longitude");
  CheckFiniteField(site.height_m, "height");
  CheckFiniteField(time.fraction_s, "time fraction");
  if (std::abs(site.lat_deg) > 90.0) {
    throw InputError("solar position: latitude " + std::to_string(site.lat_deg) +
                     " deg outside -90..90");
  }
  if (std::abs(site.lon_deg) > 180.0) {
    throw InputError("solar position: longitude " + std::to_string(site.lon_deg) +
                     " deg outside -180..180");
  }
  const std::int64_t year = ToCivilUtc(time).year;
  if (year < -2000 || year > 6000) {
    throw InputError("solar position: year " + std::to_string(year) +
                     " outside SPA's range -2000..6000");
  }
  const double jd_utc = time.JulianDay();

  SolarPosition p;
  p.delta_t_s = options.delta_t_s ? *options.delta_t_s : DeltaTEspenakMeeus(DecimalYear(time));

  // Step 1: time scales.
  const double jd = jd_utc + options.delta_ut1_s / 86400.0;
  const double jde = jd + p.delta_t_s / 86400.0;
  const double jc = (jd - kJ2000) / 36525.0;
  const double jce = (jde - kJ2000) / 36525.0;
  const double jme = jce / 10.0;
  p.julian_day = jd;

  // Steps 2-3: earth heliocentric position; geocentric position of the sun.
  p.heliocentric_longitude_deg = LimitDegrees(Deg(EarthSeries(spa::EarthLongitudeTerms(), jme)));
  p.heliocentric_latitude_deg = Deg(EarthSeries(spa::EarthLatitudeTerms(), jme));
  p.earth_radius_au = EarthSeries(spa::EarthRadiusTerms(), jme);
  const double theta = LimitDegrees(p.heliocentric_longitude_deg + 180.0);
  const double beta = -p.heliocentric_latitude_deg;

  // Steps 4-5: nutation and the true obliquity.
  const Nutation nutation = ComputeNutation(jce);
  p.nutation_longitude_deg = nutation.longitude_deg;
  p.nutation_obliquity_deg = nutation.obliquity_deg;
  p.true_obliquity_deg = MeanObliquityArcsec(jme) / 3600.0 + nutation.obliquity_deg;
  const double eps = Rad(p.true_obliquity_deg);

  // Steps 6-7: aberration and the apparent sun longitude.
  const double aberration = -20.4898 / (3600.0 * p.earth_radius_au);
  const double lambda = Rad(theta + nutation.longitude_deg + aberration);

  // Step 8: apparent sidereal time at Greenwich.
  const double nu0 = LimitDegrees(280.46061837 + 360.98564736629 * (jd - kJ2000) +
                                  jc * jc * (0.000387933 - jc / 38710000.0));
  const double nu = nu0 + nutation.longitude_deg * std::cos(eps);

  // Steps 9-10: geocentric right ascension and declination.
  const double b = Rad(beta);
  const double alpha = LimitDegrees(Deg(std::atan2(
      std::sin(lambda) * std::cos(eps) - std::tan(b) * std::sin(eps), std::cos(lambda))));
  const double delta =
      Deg(std::asin(std::sin(b) * std::cos(eps) + std::cos(b) * std::sin(eps) * std::sin(lambda)));
  p.geocentric_right_ascension_deg = alpha;
  p.geocentric_declination_deg = delta;

  // Step 11: observer local hour angle.
  const double h = LimitDegrees(nu + site.lon_deg - alpha);
  p.observer_hour_angle_deg = h;

  // Step 12: topocentric right ascension (parallax of the sun).
  const double xi = Rad(8.794 / (3600.0 * p.earth_radius_au));
  const double phi = Rad(site.lat_deg);
  const double u = std::atan(0.99664719 * std::tan(phi));
  const double x = std::cos(u) + site.height_m / 6378140.0 * std::cos(phi);
  const double y = 0.99664719 * std::sin(u) + site.height_m / 6378140.0 * std::sin(phi);
  const double hr = Rad(h);
  const double dr = Rad(delta);
  const double d_alpha =
      std::atan2(-x * std::sin(xi) * std::sin(hr), std::cos(dr) - x * std::sin(xi) * std::cos(hr));
  const double delta_prime = std::atan2((std::sin(dr) - y * std::sin(xi)) * std::cos(d_alpha),
                                        std::cos(dr) - x * std::sin(xi) * std::cos(hr));
  p.right_ascension_deg = LimitDegrees(alpha + Deg(d_alpha));
  p.declination_deg = Deg(delta_prime);

  // Step 13: topocentric local hour angle.
  const double h_prime = hr - d_alpha;
  p.hour_angle_deg = LimitDegrees(Deg(h_prime));

  // Steps 14-16: elevation, refraction, zenith.
  const double e0 = Deg(std::asin(std::sin(phi) * std::sin(delta_prime) +
                                  std::cos(phi) * std::cos(delta_prime) * std::cos(h_prime)));
  const double e = e0 + RefractionDeg(e0, options);
  p.zenith_geometric_deg = 90.0 - e0;
  p.zenith_deg = 90.0 - e;
  p.elevation_deg = e;

  // Step 17: azimuth, astronomers' (from south, westward) turned to navigators' (from north).
  const double gamma =
      Deg(std::atan2(std::sin(h_prime),
                     std::cos(h_prime) * std::sin(phi) - std::tan(delta_prime) * std::cos(phi)));
  p.azimuth_deg = LimitDegrees(gamma + 180.0);

  // Appendix A.1: equation of time, from the sun's mean longitude.
  const double m = LimitDegrees(Polynomial(
      {-1.0 / 2000000.0, -1.0 / 15300.0, 1.0 / 49931.0, 0.03032028, 360007.6982779, 280.4664567},
      jme));
  double eot = 4.0 * LimitDegrees(m - 0.0057183 - alpha + nutation.longitude_deg * std::cos(eps));
  if (eot > 20.0) eot -= 1440.0;
  if (eot < -20.0) eot += 1440.0;
  p.equation_of_time_min = eot;
  return p;
}

Eigen::Vector3d SunDirectionEnu(double zenith_deg, double azimuth_deg) {
  const double z = Rad(zenith_deg), a = Rad(azimuth_deg);
  return {std::sin(z) * std::sin(a), std::sin(z) * std::cos(a), std::cos(z)};
}

}  // namespace skydome
