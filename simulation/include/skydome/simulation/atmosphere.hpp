#pragma once
// A single-scattering atmosphere on a spherical Earth: Rayleigh (molecules), Mie (aerosol, with a
// Henyey-Greenstein phase) and ozone absorption, integrated along each view ray and towards the
// sun, in kBandCount wavelengths. Multiple scattering is left out (docs/true_sky.md says what that
// does). Positions are "planet" coordinates: the ENU axes of the segment origin, with the origin
// at the Earth's centre, so the segment origin is (0, 0, earth_radius_m + ground_altitude_m).
#include <Eigen/Core>
#include <vector>

#include "skydome/simulation/spectrum.hpp"

namespace skydome {

/// The atmosphere. Defaults: a clear mid-latitude day at sea level.
struct AtmosphereParams {
  Spectrum wavelengths_nm = DefaultWavelengthsNm();
  double earth_radius_m = 6360e3;
  double top_altitude_m = 100e3;
  /// Altitude above sea level of the ENU origin (the ground of the segment).
  double ground_altitude_m = 0;
  /// Sea-level pressure: sets the molecular column p / (m_air g) (2.148e29 m^-2 at 1013.25 hPa).
  double surface_pressure_hpa = 1013.25;
  /// The molecules fall off as exp(-altitude / this); the sea-level density is the column over it,
  /// so the optical depth does not depend on it.
  double rayleigh_scale_height_m = 8000;
  double aerosol_scale_height_m = 1200;
  /// Angstrom's law: aerosol optical depth tau_a = turbidity (lambda / 1 um)^-exponent (turbidity
  /// 0.04 gives tau_a(550 nm) = 0.087, a clean clear day with a visibility of ~40 km).
  double angstrom_turbidity = 0.04;
  double angstrom_exponent = 1.3;
  double aerosol_single_scattering_albedo = 0.9;
  /// Henyey-Greenstein asymmetry g of the aerosol phase function.
  double aerosol_asymmetry = 0.76;
  /// Ozone: a tent profile peaking at `ozone_peak_altitude_m`, zero beyond +-ozone_half_width_m.
  double ozone_column_du = 300;
  double ozone_peak_altitude_m = 25e3;
  double ozone_half_width_m = 15e3;
  /// Unused by single scattering; kept for the renderer's ground.
  double ground_albedo = 0.15;
  /// Ray-marching steps along the view ray and along each path to the sun.
  int view_steps = 48;
  int sun_steps = 16;
  /// Earth-sun distance, for the extraterrestrial irradiance.
  double sun_distance_au = 1.0;

  /// Throws InputError naming the field: non-finite values, wavelengths outside 300..1000 nm,
  /// non-positive radius, heights, pressure or steps, turbidity < 0, g outside (-1, 1), albedo
  /// outside [0, 1], an atmosphere top below 20 km.
  void Validate() const;
};

/// Rayleigh phase function 3/(16 pi) (1 + cos^2), per steradian (integrates to 1).
double RayleighPhase(double cos_angle);
/// Henyey-Greenstein (1 - g^2) / (4 pi (1 + g^2 - 2 g cos)^1.5), per steradian.
double HenyeyGreensteinPhase(double cos_angle, double g);

/// (n - 1) of standard dry air (15 C, 1013.25 hPa, 300 ppm CO2) by Peck & Reeder (1972).
double AirRefractivity(double wavelength_nm);
/// The King correction factor of air (depolarisation) by Bates (1984), as Bodhaine et al. (1999)
/// eq. 23 combine N2, O2, Ar and CO2 (360 ppm).
double AirKingFactor(double wavelength_nm);
/// Rayleigh scattering cross-section of an air molecule, m^2:
/// 24 pi^3 (n^2 - 1)^2 / (lambda^4 N_s^2 (n^2 + 2)^2) F_King, N_s the number density (2.547e25
/// m^-3) at which n was measured.
double RayleighCrossSectionM2(double wavelength_nm);
/// Absorption cross-section of ozone, m^2, in the Chappuis band (a coarse table, ~20 %).
double OzoneCrossSectionM2(double wavelength_nm);

/// Column densities along a path: integral of each relative density profile, metres.
struct ColumnDensities {
  double rayleigh_m = 0;
  double aerosol_m = 0;
  double ozone_m = 0;
};

/// What a view ray collects between two of its points: the single-scattered radiance (W m^-2
/// sr^-1 nm^-1) and the transmittance of that stretch.
struct PathRadiance {
  Spectrum radiance{};
  Spectrum transmittance{};
};

/// Something between the air and the sun (the cloud layer): the share of sunlight it lets through
/// to a point. 1 when there is none.
class SunOccluder {
 public:
  virtual ~SunOccluder() = default;
  virtual double SunTransmittance(const Eigen::Vector3d& point_planet,
                                  const Eigen::Vector3d& sun_dir) const = 0;
};

class SingleScatteringSky {
 public:
  /// Throws InputError on bad parameters (AtmosphereParams::Validate).
  explicit SingleScatteringSky(const AtmosphereParams& params);

  const AtmosphereParams& params() const { return params_; }
  const CameraRgbMap& rgb_map() const { return rgb_map_; }
  /// Sea-level Rayleigh scattering, aerosol extinction and scattering, ozone peak absorption, m^-1.
  const Spectrum& rayleigh_scattering_per_m() const { return beta_rayleigh_; }
  const Spectrum& aerosol_extinction_per_m() const { return beta_aerosol_ext_; }
  const Spectrum& ozone_absorption_per_m() const { return beta_ozone_; }
  /// The extraterrestrial solar irradiance in the bands, W m^-2 nm^-1.
  const Spectrum& solar_irradiance() const { return solar_; }

  /// The planet position of an ENU point (metres from the segment origin).
  Eigen::Vector3d PlanetFromEnu(const Eigen::Vector3d& enu_m) const;
  double AltitudeM(const Eigen::Vector3d& point_planet) const;
  /// Distance from a point inside the atmosphere to its top along a unit direction.
  double DistanceToTopM(const Eigen::Vector3d& point_planet, const Eigen::Vector3d& dir) const;
  /// True if the ray meets the sea-level sphere ahead.
  bool HitsGround(const Eigen::Vector3d& point_planet, const Eigen::Vector3d& dir) const;

  /// Column densities from a point to the top of the atmosphere along `dir`, by the midpoint rule
  /// in u, with t = length u^2 (denser near the start, where the air is): `steps` points.
  ColumnDensities ColumnToTop(const Eigen::Vector3d& point_planet, const Eigen::Vector3d& dir,
                              int steps) const;
  /// Spectral optical depth of a column.
  Spectrum OpticalDepth(const ColumnDensities& c) const;
  /// Transmittance from a point to the sun (0 when the Earth is in the way), marched with
  /// `sun_steps`.
  Spectrum SunTransmittance(const Eigen::Vector3d& point_planet,
                            const Eigen::Vector3d& sun_dir) const;
  /// The column from a point to the top towards the sun, interpolated (bilinear) in a table over
  /// altitude and the cosine of the sun's zenith angle there, built once with max(sun_steps, 32)
  /// steps per entry: what March uses at each of its samples. Huge where the Earth is in the way.
  ColumnDensities SunColumnFromTable(const Eigen::Vector3d& point_planet,
                                     const Eigen::Vector3d& sun_dir) const;

  /// Single scattering along the view ray from `start_planet` over t in [t0_m, t1_m], sunlit from
  /// `sun_dir` (unit, planet = ENU axes), with the sunlight of each point scaled by `occluder`
  /// (may be null). Radiance per unit extraterrestrial irradiance times that irradiance.
  PathRadiance March(const Eigen::Vector3d& start_planet, const Eigen::Vector3d& view_dir,
                     double t0_m, double t1_m, const Eigen::Vector3d& sun_dir,
                     const SunOccluder* occluder) const;

  /// The clear-sky radiance seen from an ENU point along a unit view direction, up to the top of
  /// the atmosphere (0 below the horizon plane: the contract's lower hemisphere).
  Spectrum Radiance(const Eigen::Vector3d& observer_enu_m, const Eigen::Vector3d& view_dir,
                    const Eigen::Vector3d& sun_dir) const;
  /// The direct solar irradiance at normal incidence at an ENU point, W m^-2 nm^-1.
  Spectrum DirectIrradiance(const Eigen::Vector3d& observer_enu_m,
                            const Eigen::Vector3d& sun_dir) const;

 private:
  AtmosphereParams params_;
  CameraRgbMap rgb_map_;
  Spectrum beta_rayleigh_{};
  Spectrum beta_aerosol_ext_{};
  Spectrum beta_aerosol_sca_{};
  Spectrum beta_ozone_{};
  Spectrum solar_{};
  // Sun columns on (altitude = top x^2, cosine = sign(2y-1) (2y-1)^2) nodes: dense near the
  // ground and near the horizon, where the columns change fastest.
  static constexpr int kTableAltitudes = 64;
  static constexpr int kTableCosines = 128;
  std::vector<ColumnDensities> sun_table_;
};

}  // namespace skydome
