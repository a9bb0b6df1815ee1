#pragma once
// The periodic-term tables of NREL's Solar Position Algorithm (Reda & Andreas 2004, Tables A4.2
// and A4.3): the earth's heliocentric longitude L, latitude B and radius R (VSOP87 terms, each
// A cos(B + C * JME)), and the nutation in longitude and obliquity. Private to core/.
#include <span>

namespace skydome::spa {

struct PeriodicTerm {
  double a;  ///< amplitude, 1e-8 rad (L, B) or 1e-8 AU (R)
  double b;  ///< phase, rad
  double c;  ///< frequency, rad per Julian millennium
};

/// Series L0..L5, B0..B1, R0..R4 (index = power of JME).
std::span<const std::span<const PeriodicTerm>> EarthLongitudeTerms();
std::span<const std::span<const PeriodicTerm>> EarthLatitudeTerms();
std::span<const std::span<const PeriodicTerm>> EarthRadiusTerms();

/// One row of the nutation table: the multiples of X0..X4 (mean elongation of the moon from
/// the sun, mean anomalies of the sun and of the moon, the moon's argument of latitude, the
/// longitude of the moon's ascending node), and Δψ = (a + b JCE) sin(arg),
/// Δε = (c + d JCE) cos(arg), in 0.0001 arc seconds.
struct NutationTerm {
  int y[5];
  double a, b, c, d;
};

std::span<const NutationTerm> NutationTerms();

}  // namespace skydome::spa
