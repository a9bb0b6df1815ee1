// Evaluation, validation and description of the sky models.
#include "skydome/sky/sky_model.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/sky/cie_standard_skies.hpp"

namespace skydome {
namespace {

constexpr const char* kChannelNames[3] = {"R", "G", "B"};

void CheckDirection(const Eigen::Vector3d& d, const char* what) {
  if (!d.allFinite() || d.squaredNorm() == 0) {
    throw InputError(std::string("sky model: the ") + what + " must be finite and non-zero");
  }
}

void CheckFinite(double value, const std::string& name) {
  if (!std::isfinite(value)) {
    std::ostringstream message;
    message << "sky model: " << name << " is " << value << ", not a finite number";
    throw InputError(message.str());
  }
}

std::string CoefficientName(char letter, int channel) {
  return std::string("Perez coefficient ") + letter + " of channel " + kChannelNames[channel];
}

std::string FormatCoefficients(const PerezCoefficients<double>& k) {
  std::ostringstream out;
  out.precision(6);
  out << "a=" << k.a << " b=" << k.b << " c=" << k.c << " d=" << k.d << " e=" << k.e;
  return out.str();
}

bool SameCoefficients(const PerezCoefficients<double>& p, const PerezCoefficients<double>& q) {
  return p.a == q.a && p.b == q.b && p.c == q.c && p.d == q.d && p.e == q.e;
}

}  // namespace

double AngleBetweenRad(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

SkyModel SkyModel::Uniform(const Eigen::Vector3d& radiance_rgb) {
  SkyModel m;
  m.kind = Kind::kUniform;
  m.zenith_radiance_rgb = radiance_rgb;
  m.Validate();
  return m;
}

SkyModel SkyModel::Cie(int type, const Eigen::Vector3d& zenith_rgb) {
  SkyModel m;
  m.kind = Kind::kCie;
  m.cie_type = type;
  const PerezCoefficients<double> k = CiePerezCoefficients(type);
  m.coefficients = {k, k, k};
  m.zenith_radiance_rgb = zenith_rgb;
  m.Validate();
  return m;
}

SkyModel SkyModel::Perez(const PerezCoefficients<double>& k, const Eigen::Vector3d& zenith_rgb) {
  return PerezRgb({k, k, k}, zenith_rgb);
}

SkyModel SkyModel::PerezRgb(const std::array<PerezCoefficients<double>, 3>& k_rgb,
                            const Eigen::Vector3d& zenith_rgb) {
  SkyModel m;
  m.kind = Kind::kPerez;
  m.coefficients = k_rgb;
  m.zenith_radiance_rgb = zenith_rgb;
  m.Validate();
  return m;
}

void SkyModel::Validate() const {
  for (int c = 0; c < 3; ++c) {
    const std::string name = std::string("zenith radiance of channel ") + kChannelNames[c];
    CheckFinite(zenith_radiance_rgb[c], name);
    if (zenith_radiance_rgb[c] < 0) throw InputError("sky model: " + name + " is negative");
  }
  if (kind == Kind::kUniform) return;
  if (kind == Kind::kCie) {
    const PerezCoefficients<double> table = CiePerezCoefficients(cie_type);  // checks the type
    for (const auto& k : coefficients) {
      if (!SameCoefficients(k, table)) {
        throw InputError("sky model: the coefficients of CIE type " + std::to_string(cie_type) +
                         " are not the standard's");
      }
    }
    return;
  }
  for (int c = 0; c < 3; ++c) {
    const PerezCoefficients<double>& k = coefficients[c];
    CheckFinite(k.a, CoefficientName('a', c));
    CheckFinite(k.b, CoefficientName('b', c));
    CheckFinite(k.c, CoefficientName('c', c));
    CheckFinite(k.d, CoefficientName('d', c));
    CheckFinite(k.e, CoefficientName('e', c));
  }
}

Eigen::Vector3d SkyModel::RadianceRgb(const Eigen::Vector3d& dir_enu,
                                      const Eigen::Vector3d& sun_dir_enu) const {
  CheckDirection(dir_enu, "view direction");
  CheckDirection(sun_dir_enu, "sun direction");
  if (dir_enu.z() < 0) return Eigen::Vector3d::Zero();
  if (kind == Kind::kUniform) return zenith_radiance_rgb;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const double cos_zenith = dir_enu.z() / dir_enu.norm();
  const double gamma_rad = AngleBetweenRad(dir_enu, sun_dir_enu);
  const double sun_zenith_rad = AngleBetweenRad(up, sun_dir_enu);
  Eigen::Vector3d out;
  for (int c = 0; c < 3; ++c) {
    const PerezCoefficients<double>& k = coefficients[c];
    const double zenith_value = PerezRelative(k, 1.0, sun_zenith_rad);
    if (!(zenith_value > 0) || !std::isfinite(zenith_value)) {
      throw InputError("sky model " + Describe() + ": channel " + kChannelNames[c] +
                       " is not positive at the zenith for this sun (f(0, theta_sun) = " +
                       std::to_string(zenith_value) + ")");
    }
    out[c] = zenith_radiance_rgb[c] * PerezRelative(k, cos_zenith, gamma_rad) / zenith_value;
  }
  return out;
}

int SkyModel::ShapeParameterCountPerChannel() const { return kind == Kind::kPerez ? 5 : 0; }

std::string SkyModel::Name() const {
  switch (kind) {
    case Kind::kUniform:
      return "uniform";
    case Kind::kCie:
      return "cie:" + std::to_string(cie_type);
    case Kind::kPerez:
      return "perez";
  }
  return "?";
}

std::string SkyModel::Describe() const {
  switch (kind) {
    case Kind::kUniform:
      return "uniform";
    case Kind::kCie: {
      const CieGradation g = CieGradationOfType(cie_type);
      const CieIndicatrix i = CieIndicatrixOfType(cie_type);
      std::ostringstream out;
      out << Name() << " (" << CieSkyOfType(cie_type).name << "; ISO 15469 a=" << g.a
          << " b=" << g.b << " c=" << i.c << " d=" << i.d << " e=" << i.e << ")";
      return out.str();
    }
    case Kind::kPerez: {
      const bool grey = SameCoefficients(coefficients[0], coefficients[1]) &&
                        SameCoefficients(coefficients[0], coefficients[2]);
      if (grey) return "perez " + FormatCoefficients(coefficients[0]);
      std::string out = "perez";
      for (int c = 0; c < 3; ++c) {
        out += std::string(" ") + kChannelNames[c] + "(" + FormatCoefficients(coefficients[c]) + ")";
      }
      return out;
    }
  }
  return "?";
}

}  // namespace skydome
