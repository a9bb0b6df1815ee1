// Lookup of the CIE standard sky table and its mapping onto Perez coefficients.
#include "skydome/sky/cie_standard_skies.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "skydome/core/error.hpp"

namespace skydome {

const CieStandardSky& CieSkyOfType(int type) {
  if (type < 1 || type > kCieSkyTypeCount) {
    throw InputError("CIE standard sky type " + std::to_string(type) +
                     " does not exist: the valid types are 1, 2, ..., 15 (ISO 15469)");
  }
  return kCieStandardSkies[type - 1];
}

CieGradation CieGradationOfType(int type) {
  return kCieGradationGroups[CieSkyOfType(type).gradation_group - 1];
}

CieIndicatrix CieIndicatrixOfType(int type) {
  return kCieIndicatrixGroups[CieSkyOfType(type).indicatrix_group - 1];
}

PerezCoefficients<double> CiePerezCoefficients(int type) {
  const CieGradation g = CieGradationOfType(type);
  const CieIndicatrix i = CieIndicatrixOfType(type);
  const double k = 1.0 - i.c * std::exp(i.d * std::numbers::pi / 2);
  return {g.a, g.b, i.c / k, i.d, i.e / k};
}

}  // namespace skydome
