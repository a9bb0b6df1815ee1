#include "skydome/simulation/spectrum.hpp"

#include <cmath>
#include <numbers>

namespace skydome {
namespace {

constexpr double kPlanck = 6.62607015e-34;     // J s
constexpr double kLightSpeed = 299792458.0;    // m/s
constexpr double kBoltzmann = 1.380649e-23;    // J/K
constexpr double kSunTemperatureK = 5778.0;
constexpr double kSunRadiusM = 6.957e8;        // IAU 2015 nominal
constexpr double kAstronomicalUnitM = 1.495978707e11;

double Gaussian(double x, double mean, double sigma) {
  const double z = (x - mean) / sigma;
  return std::exp(-0.5 * z * z);
}

}  // namespace

Spectrum DefaultWavelengthsNm() {
  Spectrum w{};
  for (int i = 0; i < kBandCount; ++i) w[i] = 400.0 + 300.0 * i / (kBandCount - 1);
  return w;
}

double SolarSpectralIrradiance(double wavelength_nm, double distance_au) {
  const double l = wavelength_nm * 1e-9;
  const double radiance = 2 * kPlanck * kLightSpeed * kLightSpeed / std::pow(l, 5) /
                          std::expm1(kPlanck * kLightSpeed / (l * kBoltzmann * kSunTemperatureK));
  const double ratio = kSunRadiusM / (distance_au * kAstronomicalUnitM);
  return std::numbers::pi * radiance * ratio * ratio * 1e-9;  // per m -> per nm
}

Eigen::Vector3d CameraSensitivity(double wavelength_nm) {
  return {Gaussian(wavelength_nm, 615, 30), Gaussian(wavelength_nm, 540, 30),
          Gaussian(wavelength_nm, 455, 25)};
}

CameraRgbMap::CameraRgbMap(const Spectrum& wavelengths_nm, double sun_distance_au)
    : wavelengths_nm_(wavelengths_nm) {
  Eigen::Vector3d sun_response = Eigen::Vector3d::Zero();
  for (int i = 0; i < kBandCount; ++i) {
    sun_response += CameraSensitivity(wavelengths_nm[i]) *
                    SolarSpectralIrradiance(wavelengths_nm[i], sun_distance_au);
  }
  const double reference = SolarSpectralIrradiance(550.0, sun_distance_au);
  for (int i = 0; i < kBandCount; ++i) {
    weights_[i] = reference * CameraSensitivity(wavelengths_nm[i]).cwiseQuotient(sun_response);
  }
}

Eigen::Vector3d CameraRgbMap::Rgb(const Spectrum& x) const {
  Eigen::Vector3d rgb = Eigen::Vector3d::Zero();
  for (int i = 0; i < kBandCount; ++i) rgb += weights_[i] * x[i];
  return rgb;
}

}  // namespace skydome
