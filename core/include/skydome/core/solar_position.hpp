#pragma once
// The sun's topocentric position by NREL's Solar Position Algorithm (Reda & Andreas 2004,
// NREL/TP-560-34302; ±0.0003 deg for -2000..6000), with SPA's atmospheric refraction.
// Angles follow CONTRACT.md: zenith from up, azimuth from north, clockwise seen from above,
// 0..360 (90 = east). Details, defaults and ΔT: docs/solar.md.
#include <Eigen/Core>
#include <optional>

#include "skydome/core/geodesy.hpp"
#include "skydome/core/time.hpp"

namespace skydome {

/// Atmosphere and time-scale inputs of SPA.
struct SolarPositionOptions {
  /// Annual mean local pressure, mbar (= hPa). 0 disables refraction (no air, no bending).
  double pressure_mbar = 1013.25;
  /// Annual mean local temperature, °C (12 °C, pvlib's SPA default; it scales refraction by
  /// 283 / (273 + T), so 10 degrees change it by 3.5 %).
  double temperature_C = 12.0;
  /// ΔT = TT - UT1, seconds. When absent, DeltaTEspenakMeeus() of the instant's decimal year.
  std::optional<double> delta_t_s;
  /// UT1 - UTC, seconds (|value| < 0.9 s; 0.9 s of earth rotation moves the sun ~0.004 deg).
  double delta_ut1_s = 0.0;
  /// Refraction at the horizon, deg (SPA's 0.5667). Refraction is applied only while the sun's
  /// upper limb (radius 0.26667 deg) is above -this value, as in SPA.
  double atmospheric_refraction_deg = 0.5667;

  /// Throws InputError naming the field: non-finite values, pressure < 0 or > 2000 mbar,
  /// temperature <= -273.15 °C or > 100 °C, |ΔT| > 1e5 s, |ΔUT1| > 1 s, refraction outside 0..5.
  void Validate() const;
};

/// The sun seen from a site at an instant. Topocentric unless named geocentric.
struct SolarPosition {
  double zenith_deg = 0;            ///< with refraction
  double azimuth_deg = 0;           ///< from north, clockwise, 0..360
  double elevation_deg = 0;         ///< 90 - zenith_deg
  double zenith_geometric_deg = 0;  ///< without refraction
  double declination_deg = 0;       ///< topocentric δ'
  double right_ascension_deg = 0;   ///< topocentric α', 0..360
  double hour_angle_deg = 0;        ///< topocentric local hour angle H', 0..360
  double equation_of_time_min = 0;  ///< apparent minus mean solar time, minutes
  double delta_t_s = 0;             ///< ΔT used
  double julian_day = 0;            ///< JD (UT)
  // Intermediate values of SPA, as the paper's Table A5.1 lists them.
  double heliocentric_longitude_deg = 0;      ///< L, 0..360
  double heliocentric_latitude_deg = 0;       ///< B
  double earth_radius_au = 0;                 ///< R
  double nutation_longitude_deg = 0;          ///< Δψ
  double nutation_obliquity_deg = 0;          ///< Δε
  double true_obliquity_deg = 0;              ///< ε
  double geocentric_right_ascension_deg = 0;  ///< α
  double geocentric_declination_deg = 0;      ///< δ
  double observer_hour_angle_deg = 0;         ///< H (geocentric), 0..360
};

/// SPA at `site` (WGS84 latitude and longitude in deg, east positive; height in m above the
/// ellipsoid, taken as SPA's elevation). Throws InputError on |lat| > 90, |lon| > 180, any
/// non-finite input, bad options, or an instant outside SPA's years -2000..6000.
SolarPosition ComputeSolarPosition(const UtcTime& time, const Geodetic& site,
                                   const SolarPositionOptions& options = {});

/// Unit vector towards the sun in ENU (x east, y north, z up) from zenith and azimuth (deg).
Eigen::Vector3d SunDirectionEnu(double zenith_deg, double azimuth_deg);
inline Eigen::Vector3d SunDirectionEnu(const SolarPosition& p) {
  return SunDirectionEnu(p.zenith_deg, p.azimuth_deg);
}

/// ΔT (s) by the polynomials of Espenak & Meeus (NASA, Five Millennium Canon of Solar Eclipses,
/// 2006), for a decimal year y = year + (month - 0.5) / 12.
double DeltaTEspenakMeeus(double decimal_year);

/// The decimal year of an instant as the polynomials above expect it.
double DecimalYear(const UtcTime& time);

}  // namespace skydome
