#pragma once
// The 15 CIE standard general skies of ISO 15469:2004 / CIE S 011/E:2003. Relative luminance
//   L(Z, chi) / Lz = f(chi) phi(Z) / (f(Zs) phi(0)),
//   gradation  phi(Z)  = 1 + a exp(b / cos Z)   for 0 <= Z < pi/2,  phi(pi/2) = 1,
//   indicatrix f(chi)  = 1 + c (exp(d chi) - exp(d pi/2)) + e cos^2 chi,
// Z the zenith angle of the sky element, Zs the sun's, chi the angle between them (ISO 15469,
// clause 3). The numbers: six gradation groups (a, b), six indicatrix groups (c, d, e) and the 15
// types as pairs of them, as tabulated in the standard and by Darula & Kittler, "CIE general sky
// standard defining luminance distributions", Proc. eSim 2002, Montreal. docs/sky_models.md.
#include <array>
#include <string_view>

#include "skydome/sky/perez.hpp"

namespace skydome {

/// Gradation parameters (a, b) of one of the six groups I..VI.
struct CieGradation {
  double a, b;
};
/// Indicatrix parameters (c, d, e) of one of the six groups 1..6.
struct CieIndicatrix {
  double c, d, e;
};

/// One standard sky: its gradation group (1..6 for I..VI), indicatrix group (1..6) and name.
struct CieStandardSky {
  int type;
  int gradation_group;
  int indicatrix_group;
  std::string_view name;
};

inline constexpr int kCieSkyTypeCount = 15;

/// Groups I..VI, index 0..5.
inline constexpr std::array<CieGradation, 6> kCieGradationGroups{{
    {4.0, -0.70},   // I
    {1.1, -0.80},   // II
    {0.0, -1.00},   // III
    {-1.0, -0.55},  // IV
    {-1.0, -0.32},  // V
    {-1.0, -0.15},  // VI
}};

/// Groups 1..6, index 0..5.
inline constexpr std::array<CieIndicatrix, 6> kCieIndicatrixGroups{{
    {0.0, -1.0, 0.00},
    {2.0, -1.5, 0.15},
    {5.0, -2.5, 0.30},
    {10.0, -3.0, 0.45},
    {16.0, -3.0, 0.30},
    {24.0, -2.8, 0.15},
}};

/// The 15 types, index type - 1.
inline constexpr std::array<CieStandardSky, kCieSkyTypeCount> kCieStandardSkies{{
    {1, 1, 1, "CIE standard overcast sky, steep gradation towards zenith, azimuthal uniformity"},
    {2, 1, 2, "overcast, with steep gradation and slight brightening towards the sun"},
    {3, 2, 1, "overcast, moderately graded with azimuthal uniformity"},
    {4, 2, 2, "overcast, moderately graded and slight brightening towards the sun"},
    {5, 3, 1, "sky of uniform luminance"},
    {6, 3, 2, "partly cloudy sky, no gradation towards zenith, slight brightening towards the sun"},
    {7, 3, 3, "partly cloudy sky, no gradation towards zenith, brighter circumsolar region"},
    {8, 3, 4, "partly cloudy sky, no gradation towards zenith, distinct solar corona"},
    {9, 4, 2, "partly cloudy, with the obscured sun"},
    {10, 4, 3, "partly cloudy, with brighter circumsolar region"},
    {11, 4, 4, "white-blue sky with distinct solar corona"},
    {12, 5, 4, "CIE standard clear sky, low luminance turbidity"},
    {13, 5, 5, "CIE standard clear sky, polluted atmosphere"},
    {14, 6, 5, "cloudless turbid sky with broad solar corona"},
    {15, 6, 6, "white-blue turbid sky with broad solar corona"},
}};

/// The table row of a type. Throws InputError unless 1 <= type <= 15, listing the valid values.
const CieStandardSky& CieSkyOfType(int type);
CieGradation CieGradationOfType(int type);
CieIndicatrix CieIndicatrixOfType(int type);

/// The CIE sky as Perez coefficients. The CIE indicatrix differs from Perez's by its constant:
/// 1 + c (exp(d chi) - exp(d pi/2)) + e cos^2 chi = K (1 + (c/K) exp(d chi) + (e/K) cos^2 chi)
/// with K = 1 - c exp(d pi/2) (> 0.70 for every type). K cancels in L / Lz, so the Perez model
/// with (a, b, c/K, d, e/K) is the CIE sky. The gradations are the same formula; Perez's horizon
/// guard evaluates phi(pi/2) as 1 + a exp(b / 0.01), which differs from the standard's 1 by
/// |a| exp(100 b) <= 3.1e-7 (type 14 and 15, b = -0.15).
PerezCoefficients<double> CiePerezCoefficients(int type);

}  // namespace skydome
