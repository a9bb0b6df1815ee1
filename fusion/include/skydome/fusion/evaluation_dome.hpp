#pragma once
// The dome measures of `skydome eval` (CONTRACT.md, "Measures"; docs/evaluation.md): the relative
// RMSE of a result dome against the truth over the upper hemisphere less the sun's 3 deg cap, over
// all of it and over the observed directions only, and the diffuse irradiance on a horizontal
// plane and on four facades. Everything here works on domes in memory, in the truth's units.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/irradiance.hpp"

namespace skydome {

/// The contract's sun exclusion: directions within 3 deg (radius) of the sun's centre.
inline constexpr double kSunExclusionRadiusDeg = 3.0;

/// The weight w (sr) of each pixel of `grid` in the set S, row-major: PixelSolidAngleSr times
/// UpperHemisphereShare (1 above the horizon, 1/2 on an odd grid's horizon row, 0 below), and 0
/// for a pixel whose centre lies within `sun_exclusion_deg` (< 180) of `sun_dir_enu` (any
/// length). Throws InputError on a bad grid, a zero or non-finite sun direction or a bad radius.
std::vector<double> HemisphereWeightsSr(const DomeGrid& grid, const Eigen::Vector3d& sun_dir_enu,
                                        double sun_exclusion_deg = kSunExclusionRadiusDeg);

/// sqrt(sum w |D - T|^2 / sum w |T|^2), |.| over the three channels together (`joint`) and per
/// channel, and sum w (the solid angle of the set, sr).
struct RelativeRmse {
  double joint = 0;
  Eigen::Vector3d per_channel = Eigen::Vector3d::Zero();
  double solid_angle_sr = 0;
};

/// `result` and `truth` on one grid, `weights_sr` one per pixel (>= 0, finite). nullopt when the
/// weights sum to 0 or the truth is 0 over them in any channel (the ratio has no meaning).
/// Throws InputError on grids or sizes that differ, or a bad weight.
std::optional<RelativeRmse> ComputeRelativeRmse(const Dome& result, const Dome& truth,
                                                std::span<const double> weights_sr);

/// `dome` with channel c multiplied by scale[c] (the result's units into the truth's: the truth's
/// relative_to_truth). Throws InputError on a non-finite scale.
Dome ScaleChannels(const Dome& dome, const Eigen::Vector3d& scale);

/// `dome` sampled bilinearly (Dome::LookupEnu) at the pixel centres of `grid`; `dome` itself when
/// the grids are equal. The lower hemisphere of the result is zero.
Dome ResampleDome(const Dome& dome, const DomeGrid& grid);

/// Per pixel of `grid` (row-major), 1 where the direction counts as observed: on the coverage's
/// own grid where coverage > 0; on another grid where every coverage pixel that the bilinear
/// lookup at the pixel's centre weighs by more than zero is observed (so a resampled value is made
/// of observed values only). Throws InputError if `coverage` does not hold W H values of
/// `coverage_grid` or a value is not finite.
std::vector<std::uint8_t> ObservedOnGrid(std::span<const float> coverage,
                                         const DomeGrid& coverage_grid, const DomeGrid& grid);

/// Irradiance on one plane from the result and from the truth, per channel (truth units x sr),
/// and their relative errors (result - truth) / truth: per channel, and of the channel means
/// (mean_c result_c - mean_c truth_c) / mean_c truth_c, the one number the contract reports.
struct PlaneIrradianceError {
  Eigen::Vector3d result = Eigen::Vector3d::Zero();
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  Eigen::Vector3d rel_err_per_channel = Eigen::Vector3d::Zero();
  double rel_err = 0;
};

struct IrradianceErrors {
  PlaneIrradianceError horizontal, north, east, south, west;
};

/// Throws InputError when a truth irradiance is not > 0 in some channel (no relative error).
IrradianceErrors CompareIrradiance(const FacadeIrradiance& result, const FacadeIrradiance& truth);

/// The measures of one result dome.
struct DomeMeasures {
  DomeGrid result_grid;     ///< the result's own grid
  bool resampled = false;   ///< the result was resampled to the truth's grid for the RMSE
  RelativeRmse hemisphere;  ///< S: the upper hemisphere less the sun cap
  /// S and observed; nullopt when no direction of S is observed (or the truth is 0 there).
  std::optional<RelativeRmse> observed;
  IrradianceErrors irradiance;
};

struct DomeMeasureInputs {
  const Dome* truth = nullptr;            ///< the truth dome, its units
  Eigen::Vector3d relative_to_truth = Eigen::Vector3d::Ones();  ///< result units -> truth units
  Eigen::Vector3d sun_dir_enu = Eigen::Vector3d::UnitZ();
  double sun_exclusion_deg = kSunExclusionRadiusDeg;
};

/// Measures `result` (in its own units, on any grid) with `coverage` on the result's grid
/// (empty: no direction observed). The irradiance of both domes is integrated over the whole
/// upper hemisphere (sun cap included: the truth dome has no sun disk) on the truth's grid, the
/// result resampled to it, both in the truth's units. Throws InputError when the truth is 0 over S
/// in some channel, or on the errors of the functions above.
DomeMeasures MeasureDome(const Dome& result, std::span<const float> coverage,
                         const DomeMeasureInputs& inputs);

}  // namespace skydome
