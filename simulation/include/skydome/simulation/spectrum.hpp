#pragma once
// The few wavelengths the true sky is computed in, the extraterrestrial sun at them, and their
// mapping to linear camera RGB. Model and constants: docs/true_sky.md.
#include <Eigen/Core>
#include <array>

namespace skydome {

inline constexpr int kBandCount = 8;
/// One value per band (a spectral radiance, an irradiance, an optical depth...).
using Spectrum = std::array<double, kBandCount>;

/// 400, 442.9, ..., 700 nm: 8 evenly spaced wavelengths over the visible.
Spectrum DefaultWavelengthsNm();

/// The extraterrestrial solar spectral irradiance at normal incidence, W m^-2 nm^-1: a 5778 K
/// blackbody seen with the sun's radius (695700 km) from `distance_au` (1.79 W m^-2 nm^-1 at
/// 500 nm and 1 AU; the measured spectrum is ~1.9 there and bumpier).
double SolarSpectralIrradiance(double wavelength_nm, double distance_au = 1.0);

/// The camera's channel sensitivities: Gaussians in wavelength, R 615 nm, G 540 nm, B 455 nm,
/// standard deviations 30, 30, 25 nm (a generic sensor behind an RGB filter array, with the
/// colour matrix folded in: narrower than raw filters, so that a blue sky comes out blue).
Eigen::Vector3d CameraSensitivity(double wavelength_nm);

/// Maps band values to linear camera RGB, white-balanced to the extraterrestrial sun: the sun's
/// spectrum outside the atmosphere gives R = G = B = its value at 550 nm. Channel c of a spectrum
/// X is E0(550) sum_i s_c(l_i) X_i / sum_i s_c(l_i) E0(l_i): a spectral radiance in W m^-2 sr^-1
/// nm^-1 becomes RGB in the same unit, "as the sun's 550 nm".
class CameraRgbMap {
 public:
  explicit CameraRgbMap(const Spectrum& wavelengths_nm, double sun_distance_au = 1.0);
  Eigen::Vector3d Rgb(const Spectrum& x) const;
  const Spectrum& wavelengths_nm() const { return wavelengths_nm_; }

 private:
  Spectrum wavelengths_nm_{};
  std::array<Eigen::Vector3d, kBandCount> weights_{};
};

}  // namespace skydome
