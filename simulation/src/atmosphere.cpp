// Single scattering on a spherical shell. The optical constants are computed from first
// principles (Peck & Reeder refractivity, Bates King factor, the column p / (m g)) so that the
// tests can hold them against Bucholtz (1995), an independent computation.
#include "skydome/simulation/atmosphere.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kAvogadro = 6.02214076e23;        // 1/mol
constexpr double kDryAirMolarMassKg = 0.0289645;   // kg/mol, 360 ppm CO2 (Bodhaine 1999)
constexpr double kStandardGravity = 9.80665;       // m/s^2
// Number density of standard air (288.15 K, 1013.25 hPa), the state Peck & Reeder's n refers to.
constexpr double kStandardAirDensityPerM3 = 2.546899e25;
constexpr double kCo2Fraction = 360e-6;
constexpr double kDobsonUnitPerM2 = 2.686780e20;   // molecules m^-2 per DU

void Require(bool ok, const std::string& field, const std::string& why) {
  if (!ok) throw InputError("AtmosphereParams." + field + ": " + why);
}

Spectrum Exp(const Spectrum& optical_depth) {
  Spectrum t{};
  for (int i = 0; i < kBandCount; ++i) t[i] = std::exp(-optical_depth[i]);
  return t;
}

}  // namespace

void AtmosphereParams::Validate() const {
  for (int i = 0; i < kBandCount; ++i) {
    Require(std::isfinite(wavelengths_nm[i]) && wavelengths_nm[i] >= 300 &&
                wavelengths_nm[i] <= 1000,
            "wavelengths_nm", "each must be within 300..1000 nm");
  }
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  Require(positive(earth_radius_m), "earth_radius_m", "must be finite and > 0");
  Require(std::isfinite(top_altitude_m) && top_altitude_m >= 20e3, "top_altitude_m",
          "must be finite and >= 20 km");
  Require(std::isfinite(ground_altitude_m) && ground_altitude_m > -500 &&
              ground_altitude_m < top_altitude_m,
          "ground_altitude_m", "must be finite, > -500 m and below the top");
  Require(positive(surface_pressure_hpa), "surface_pressure_hpa", "must be finite and > 0");
  Require(positive(rayleigh_scale_height_m), "rayleigh_scale_height_m", "must be finite and > 0");
  Require(positive(aerosol_scale_height_m), "aerosol_scale_height_m", "must be finite and > 0");
  Require(std::isfinite(angstrom_turbidity) && angstrom_turbidity >= 0, "angstrom_turbidity",
          "must be finite and >= 0");
  Require(std::isfinite(angstrom_exponent), "angstrom_exponent", "must be finite");
  Require(std::isfinite(aerosol_single_scattering_albedo) &&
              aerosol_single_scattering_albedo > 0 && aerosol_single_scattering_albedo <= 1,
          "aerosol_single_scattering_albedo", "must be in (0, 1]");
  Require(std::isfinite(aerosol_asymmetry) && std::abs(aerosol_asymmetry) < 1,
          "aerosol_asymmetry", "must be in (-1, 1)");
  Require(std::isfinite(ozone_column_du) && ozone_column_du >= 0, "ozone_column_du",
          "must be finite and >= 0");
  Require(std::isfinite(ozone_peak_altitude_m), "ozone_peak_altitude_m", "must be finite");
  Require(positive(ozone_half_width_m), "ozone_half_width_m", "must be finite and > 0");
  Require(std::isfinite(ground_albedo) && ground_albedo >= 0 && ground_albedo <= 1,
          "ground_albedo", "must be in [0, 1]");
  Require(view_steps >= 1 && view_steps <= 4096, "view_steps", "must be in 1..4096");
  Require(sun_steps >= 1 && sun_steps <= 4096, "sun_steps", "must be in 1..4096");
  Require(positive(sun_distance_au) && sun_distance_au > 0.5 && sun_distance_au < 2,
          "sun_distance_au", "must be in (0.5, 2)");
}

double RayleighPhase(double cos_angle) {
  return 3.0 / (16.0 * kPi) * (1.0 + cos_angle * cos_angle);
}

double HenyeyGreensteinPhase(double cos_angle, double g) {
  const double denom = 1.0 + g * g - 2.0 * g * cos_angle;
  return (1.0 - g * g) / (4.0 * kPi * denom * std::sqrt(denom));
}

double AirRefractivity(double wavelength_nm) {
  const double s2 = std::pow(1000.0 / wavelength_nm, 2);  // (1/lambda)^2, um^-2
  const double n300 = (8060.51 + 2480990.0 / (132.274 - s2) + 17455.7 / (39.32957 - s2)) * 1e-8;
  return n300 * (1.0 + 0.54 * (kCo2Fraction - 300e-6));  // Bodhaine eq. 19: to 360 ppm
}

double AirKingFactor(double wavelength_nm) {
  const double s2 = std::pow(1000.0 / wavelength_nm, 2);
  const double f_n2 = 1.034 + 3.17e-4 * s2;
  const double f_o2 = 1.096 + 1.385e-3 * s2 + 1.448e-4 * s2 * s2;
  const double co2_percent = kCo2Fraction * 100;
  return (78.084 * f_n2 + 20.946 * f_o2 + 0.934 * 1.0 + co2_percent * 1.15) /
         (78.084 + 20.946 + 0.934 + co2_percent);
}

double RayleighCrossSectionM2(double wavelength_nm) {
  const double n = 1.0 + AirRefractivity(wavelength_nm);
  const double l = wavelength_nm * 1e-9;
  const double a = (n * n - 1) / (n * n + 2);
  return 24.0 * std::pow(kPi, 3) * a * a /
         (std::pow(l, 4) * kStandardAirDensityPerM3 * kStandardAirDensityPerM3) *
         AirKingFactor(wavelength_nm);
}

double OzoneCrossSectionM2(double wavelength_nm) {
  // Chappuis band at room temperature, cm^2, every 50 nm from 400 to 700 nm: rounded values,
  // good to ~20 % (cf. Serdyuchenko et al. 2014); log-linear in between, held beyond the ends.
  static constexpr double kCm2[] = {1.5e-23, 2.3e-22, 1.5e-21, 3.5e-21, 5.0e-21, 2.2e-21, 7.5e-22};
  const double x = std::clamp((wavelength_nm - 400.0) / 50.0, 0.0, 6.0);
  const int i = std::min(int(x), 5);
  const double f = x - i;
  const double log_sigma = (1 - f) * std::log(kCm2[i]) + f * std::log(kCm2[i + 1]);
  return std::exp(log_sigma) * 1e-4;
}

SingleScatteringSky::SingleScatteringSky(const AtmosphereParams& params)
    : params_((params.Validate(), params)),
      rgb_map_(params.wavelengths_nm, params.sun_distance_au) {
  const double column_per_m2 =
      params_.surface_pressure_hpa * 100 * kAvogadro / (kDryAirMolarMassKg * kStandardGravity);
  // Exponential profiles are integrated to the atmosphere's top, not to infinity.
  const double rayleigh_depth_m =
      params_.rayleigh_scale_height_m *
      -std::expm1(-params_.top_altitude_m / params_.rayleigh_scale_height_m);
  const double aerosol_depth_m =
      params_.aerosol_scale_height_m *
      -std::expm1(-params_.top_altitude_m / params_.aerosol_scale_height_m);
  const double ozone_peak_per_m3 =
      params_.ozone_column_du * kDobsonUnitPerM2 / params_.ozone_half_width_m;
  for (int i = 0; i < kBandCount; ++i) {
    const double l = params_.wavelengths_nm[i];
    beta_rayleigh_[i] = RayleighCrossSectionM2(l) * column_per_m2 / rayleigh_depth_m;
    const double tau_aerosol =
        params_.angstrom_turbidity * std::pow(l / 1000.0, -params_.angstrom_exponent);
    beta_aerosol_ext_[i] = tau_aerosol / aerosol_depth_m;
    beta_aerosol_sca_[i] = beta_aerosol_ext_[i] * params_.aerosol_single_scattering_albedo;
    beta_ozone_[i] = OzoneCrossSectionM2(l) * ozone_peak_per_m3;
    solar_[i] = SolarSpectralIrradiance(l, params_.sun_distance_au);
  }
  const int steps = std::max(params_.sun_steps, 32);
  sun_table_.resize(std::size_t(kTableAltitudes) * kTableCosines);
  for (int i = 0; i < kTableAltitudes; ++i) {
    const double x = double(i) / (kTableAltitudes - 1);
    const Eigen::Vector3d p(0, 0, params_.earth_radius_m + params_.top_altitude_m * x * x);
    for (int j = 0; j < kTableCosines; ++j) {
      const double y = 2.0 * j / (kTableCosines - 1) - 1;
      const double mu = std::copysign(y * y, y);
      const Eigen::Vector3d dir(std::sqrt(std::max(0.0, 1 - mu * mu)), 0, mu);
      ColumnDensities& c = sun_table_[std::size_t(i) * kTableCosines + j];
      if (HitsGround(p, dir)) {
        c = {1e12, 1e12, 1e12};  // the Earth's shadow: no sunlight
      } else {
        c = ColumnToTop(p, dir, steps);
      }
    }
  }
}

ColumnDensities SingleScatteringSky::SunColumnFromTable(const Eigen::Vector3d& p,
                                                        const Eigen::Vector3d& sun_dir) const {
  const double r = p.norm();
  const double a = std::clamp(r - params_.earth_radius_m, 0.0, params_.top_altitude_m);
  const double mu = std::clamp(p.dot(sun_dir) / r, -1.0, 1.0);
  const double fx = std::sqrt(a / params_.top_altitude_m) * (kTableAltitudes - 1);
  const double fy =
      (0.5 + 0.5 * std::copysign(std::sqrt(std::abs(mu)), mu)) * (kTableCosines - 1);
  const int i = std::min(int(fx), kTableAltitudes - 2);
  const int j = std::min(int(fy), kTableCosines - 2);
  const double u = fx - i, v = fy - j;
  const auto at = [&](int ii, int jj) -> const ColumnDensities& {
    return sun_table_[std::size_t(ii) * kTableCosines + jj];
  };
  const auto mix = [&](double ColumnDensities::*m) {
    return (1 - u) * ((1 - v) * at(i, j).*m + v * at(i, j + 1).*m) +
           u * ((1 - v) * at(i + 1, j).*m + v * at(i + 1, j + 1).*m);
  };
  return {mix(&ColumnDensities::rayleigh_m), mix(&ColumnDensities::aerosol_m),
          mix(&ColumnDensities::ozone_m)};
}

Eigen::Vector3d SingleScatteringSky::PlanetFromEnu(const Eigen::Vector3d& enu_m) const {
  return enu_m + Eigen::Vector3d(0, 0, params_.earth_radius_m + params_.ground_altitude_m);
}

double SingleScatteringSky::AltitudeM(const Eigen::Vector3d& p) const {
  return p.norm() - params_.earth_radius_m;
}

double SingleScatteringSky::DistanceToTopM(const Eigen::Vector3d& p,
                                           const Eigen::Vector3d& dir) const {
  const double r_top = params_.earth_radius_m + params_.top_altitude_m;
  const double b = p.dot(dir);
  const double c = p.squaredNorm() - r_top * r_top;
  const double disc = b * b - c;
  if (disc <= 0) return 0;
  return std::max(0.0, -b + std::sqrt(disc));
}

bool SingleScatteringSky::HitsGround(const Eigen::Vector3d& p, const Eigen::Vector3d& dir) const {
  const double r = params_.earth_radius_m;
  const double b = p.dot(dir);
  if (b >= 0) return false;  // heading away from the centre (from on or above the ground)
  const double c = p.squaredNorm() - r * r;
  return c <= 0 || b * b - c > 0;
}

ColumnDensities SingleScatteringSky::ColumnToTop(const Eigen::Vector3d& p,
                                                 const Eigen::Vector3d& dir, int steps) const {
  const double length = DistanceToTopM(p, dir);
  ColumnDensities c;
  for (int i = 0; i < steps; ++i) {
    const double u = (i + 0.5) / steps;
    const double dt = length * 2 * u / steps;
    const double a = AltitudeM(p + length * u * u * dir);
    c.rayleigh_m += std::exp(-a / params_.rayleigh_scale_height_m) * dt;
    c.aerosol_m += std::exp(-a / params_.aerosol_scale_height_m) * dt;
    c.ozone_m += std::max(
        0.0, 1.0 - std::abs(a - params_.ozone_peak_altitude_m) / params_.ozone_half_width_m) * dt;
  }
  return c;
}

Spectrum SingleScatteringSky::OpticalDepth(const ColumnDensities& c) const {
  Spectrum tau{};
  for (int i = 0; i < kBandCount; ++i) {
    tau[i] = beta_rayleigh_[i] * c.rayleigh_m + beta_aerosol_ext_[i] * c.aerosol_m +
             beta_ozone_[i] * c.ozone_m;
  }
  return tau;
}

Spectrum SingleScatteringSky::SunTransmittance(const Eigen::Vector3d& p,
                                               const Eigen::Vector3d& sun_dir) const {
  if (HitsGround(p, sun_dir)) return Spectrum{};
  return Exp(OpticalDepth(ColumnToTop(p, sun_dir, params_.sun_steps)));
}

PathRadiance SingleScatteringSky::March(const Eigen::Vector3d& start, const Eigen::Vector3d& dir,
                                        double t0_m, double t1_m, const Eigen::Vector3d& sun_dir,
                                        const SunOccluder* occluder) const {
  PathRadiance out;
  const double cos_angle = dir.dot(sun_dir);
  const double phase_r = RayleighPhase(cos_angle);
  const double phase_m = HenyeyGreensteinPhase(cos_angle, params_.aerosol_asymmetry);
  const double length = std::max(0.0, t1_m - t0_m);
  const int steps = params_.view_steps;
  ColumnDensities column;
  for (int i = 0; i < steps; ++i) {
    // t = t0 + length u^2: most samples near the start, where the air is densest.
    const double u = (i + 0.5) / steps;
    const double dt = length * 2 * u / steps;
    const Eigen::Vector3d p = start + (t0_m + length * u * u) * dir;
    const double a = AltitudeM(p);
    const double rho_r = std::exp(-a / params_.rayleigh_scale_height_m);
    const double rho_m = std::exp(-a / params_.aerosol_scale_height_m);
    const double rho_o = std::max(
        0.0, 1.0 - std::abs(a - params_.ozone_peak_altitude_m) / params_.ozone_half_width_m);
    ColumnDensities half = column;  // the column up to this sample's middle
    half.rayleigh_m += 0.5 * rho_r * dt;
    half.aerosol_m += 0.5 * rho_m * dt;
    half.ozone_m += 0.5 * rho_o * dt;
    column.rayleigh_m += rho_r * dt;
    column.aerosol_m += rho_m * dt;
    column.ozone_m += rho_o * dt;
    if (HitsGround(p, sun_dir)) continue;  // in the Earth's shadow
    const double shadow = occluder ? occluder->SunTransmittance(p, sun_dir) : 1.0;
    if (shadow <= 0) continue;
    const Spectrum t_view = Exp(OpticalDepth(half));
    const Spectrum t_sun = Exp(OpticalDepth(SunColumnFromTable(p, sun_dir)));
    for (int k = 0; k < kBandCount; ++k) {
      const double scattering =
          beta_rayleigh_[k] * rho_r * phase_r + beta_aerosol_sca_[k] * rho_m * phase_m;
      out.radiance[k] += solar_[k] * t_view[k] * t_sun[k] * shadow * scattering * dt;
    }
  }
  out.transmittance = Exp(OpticalDepth(column));
  return out;
}

Spectrum SingleScatteringSky::Radiance(const Eigen::Vector3d& observer_enu_m,
                                       const Eigen::Vector3d& view_dir,
                                       const Eigen::Vector3d& sun_dir) const {
  if (view_dir.z() < 0) return Spectrum{};
  const Eigen::Vector3d p = PlanetFromEnu(observer_enu_m);
  return March(p, view_dir, 0, DistanceToTopM(p, view_dir), sun_dir, nullptr).radiance;
}

Spectrum SingleScatteringSky::DirectIrradiance(const Eigen::Vector3d& observer_enu_m,
                                               const Eigen::Vector3d& sun_dir) const {
  const Spectrum t = SunTransmittance(PlanetFromEnu(observer_enu_m), sun_dir);
  Spectrum e{};
  for (int i = 0; i < kBandCount; ++i) e[i] = solar_[i] * t[i];
  return e;
}

}  // namespace skydome
