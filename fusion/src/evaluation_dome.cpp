// Relative RMSE, resampling, observed directions and irradiance errors of a result dome
// (docs/evaluation.md, "Dome measures" and "Irradiance").
#include "skydome/fusion/evaluation_dome.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

void CheckRgbSize(const Dome& dome, const char* what) {
  dome.grid.Validate();
  if (dome.rgb.size() != std::size_t(3) * dome.grid.PixelCount()) {
    throw InputError(std::string(what) + ": the dome holds " + std::to_string(dome.rgb.size()) +
                     " values, its grid needs " + std::to_string(3 * dome.grid.PixelCount()));
  }
}

bool SameGrid(const DomeGrid& a, const DomeGrid& b) {
  return a.width_px == b.width_px && a.height_px == b.height_px;
}

// The relative error of a result against a truth that must be > 0.
double RelativeError(double result, double truth, const char* plane, int channel) {
  if (!(truth > 0) || !std::isfinite(truth)) {
    std::ostringstream message;
    message << "irradiance: the truth's " << plane << " irradiance is " << truth
            << " in channel " << channel << "; a relative error needs it > 0";
    throw InputError(message.str());
  }
  return (result - truth) / truth;
}

PlaneIrradianceError ComparePlane(const Eigen::Vector3d& result, const Eigen::Vector3d& truth,
                                  const char* plane) {
  PlaneIrradianceError e;
  e.result = result;
  e.truth = truth;
  for (int c = 0; c < 3; ++c) e.rel_err_per_channel[c] = RelativeError(result[c], truth[c], plane, c);
  e.rel_err = RelativeError(result.mean(), truth.mean(), plane, -1);
  return e;
}

}  // namespace

std::vector<double> HemisphereWeightsSr(const DomeGrid& grid, const Eigen::Vector3d& sun_dir_enu,
                                        double sun_exclusion_deg) {
  grid.Validate();
  if (!sun_dir_enu.allFinite() || sun_dir_enu.squaredNorm() == 0) {
    throw InputError("dome measures: the sun direction must be finite and non-zero");
  }
  if (!std::isfinite(sun_exclusion_deg) || sun_exclusion_deg < 0 || sun_exclusion_deg >= 180) {
    throw InputError("dome measures: the sun exclusion radius " +
                     std::to_string(sun_exclusion_deg) + " deg is outside [0, 180)");
  }
  const Eigen::Vector3d sun = sun_dir_enu.normalized();
  const double cos_exclusion = std::cos(sun_exclusion_deg * kDegToRad);
  std::vector<double> weights(std::size_t(grid.PixelCount()), 0.0);
  for (int y = 0; y < grid.height_px; ++y) {
    const double share = grid.UpperHemisphereShare(y);
    if (share == 0) continue;
    for (int x = 0; x < grid.width_px; ++x) {
      // Strictly inside the cap is "within"; a pixel centre exactly on its rim stays in S.
      if (grid.DirectionEnu(x, y).dot(sun) > cos_exclusion) continue;
      weights[std::size_t(y) * grid.width_px + x] = grid.PixelSolidAngleSr(x, y) * share;
    }
  }
  return weights;
}

std::optional<RelativeRmse> ComputeRelativeRmse(const Dome& result, const Dome& truth,
                                                std::span<const double> weights_sr) {
  CheckRgbSize(result, "relative RMSE (result)");
  CheckRgbSize(truth, "relative RMSE (truth)");
  if (!SameGrid(result.grid, truth.grid)) {
    throw InputError("relative RMSE: the result's grid " + std::to_string(result.grid.width_px) +
                     " x " + std::to_string(result.grid.height_px) + " is not the truth's " +
                     std::to_string(truth.grid.width_px) + " x " +
                     std::to_string(truth.grid.height_px));
  }
  if (weights_sr.size() != std::size_t(truth.grid.PixelCount())) {
    throw InputError("relative RMSE: " + std::to_string(weights_sr.size()) + " weights for " +
                     std::to_string(truth.grid.PixelCount()) + " pixels");
  }
  Eigen::Vector3d error_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d truth_sum = Eigen::Vector3d::Zero();
  double weight_sum = 0;
  for (std::size_t i = 0; i < weights_sr.size(); ++i) {
    const double w = weights_sr[i];
    if (!std::isfinite(w) || w < 0) {
      throw InputError("relative RMSE: weight " + std::to_string(w) + " at pixel " +
                       std::to_string(i) + " is not finite and >= 0");
    }
    if (w == 0) continue;
    weight_sum += w;
    for (int c = 0; c < 3; ++c) {
      const double t = truth.rgb[3 * i + c];
      const double d = double(result.rgb[3 * i + c]) - t;
      if (!std::isfinite(d)) {
        throw InputError("relative RMSE: a value at pixel " + std::to_string(i) +
                         " is not finite");
      }
      error_sum[c] += w * d * d;
      truth_sum[c] += w * t * t;
    }
  }
  if (weight_sum == 0 || !(truth_sum.minCoeff() > 0)) return std::nullopt;
  RelativeRmse rmse;
  rmse.joint = std::sqrt(error_sum.sum() / truth_sum.sum());
  rmse.per_channel = (error_sum.array() / truth_sum.array()).sqrt().matrix();
  rmse.solid_angle_sr = weight_sum;
  return rmse;
}

Dome ScaleChannels(const Dome& dome, const Eigen::Vector3d& scale) {
  CheckRgbSize(dome, "scale channels");
  if (!scale.allFinite()) throw InputError("scale channels: the scale must be finite");
  Dome out = dome;
  for (std::size_t i = 0; i < out.rgb.size(); ++i) {
    out.rgb[i] = float(double(out.rgb[i]) * scale[int(i % 3)]);
  }
  return out;
}

Dome ResampleDome(const Dome& dome, const DomeGrid& grid) {
  CheckRgbSize(dome, "resample dome");
  if (SameGrid(dome.grid, grid)) return dome;
  Dome out(grid);
  for (int y = 0; y < grid.height_px; ++y) {
    if (grid.UpperHemisphereShare(y) == 0) continue;
    for (int x = 0; x < grid.width_px; ++x) {
      out.Set(x, y, dome.LookupEnu(grid.DirectionEnu(x, y)).cast<float>());
    }
  }
  return out;
}

std::vector<std::uint8_t> ObservedOnGrid(std::span<const float> coverage,
                                         const DomeGrid& coverage_grid, const DomeGrid& grid) {
  coverage_grid.Validate();
  grid.Validate();
  if (coverage.size() != std::size_t(coverage_grid.PixelCount())) {
    throw InputError("coverage: " + std::to_string(coverage.size()) + " values for a " +
                     std::to_string(coverage_grid.width_px) + " x " +
                     std::to_string(coverage_grid.height_px) + " grid");
  }
  std::vector<std::uint8_t> source(coverage.size(), 0);
  for (std::size_t i = 0; i < coverage.size(); ++i) {
    if (!std::isfinite(coverage[i])) {
      throw InputError("coverage: value at pixel " + std::to_string(i) + " is not finite");
    }
    source[i] = coverage[i] > 0 ? 1 : 0;
  }
  if (SameGrid(coverage_grid, grid)) return source;
  // Bilinear lookup of the 0/1 indicator is 1 exactly when every contributor of non-zero weight
  // is 1: the same lookup that resamples the dome decides which resampled values are observed.
  Dome indicator(coverage_grid);
  for (std::size_t i = 0; i < source.size(); ++i) {
    for (int c = 0; c < 3; ++c) indicator.rgb[3 * i + c] = float(source[i]);
  }
  std::vector<std::uint8_t> observed(std::size_t(grid.PixelCount()), 0);
  for (int y = 0; y < grid.height_px; ++y) {
    if (grid.UpperHemisphereShare(y) == 0) continue;
    for (int x = 0; x < grid.width_px; ++x) {
      const double value = indicator.LookupEnu(grid.DirectionEnu(x, y)).x();
      observed[std::size_t(y) * grid.width_px + x] = value >= 1.0 - 1e-9 ? 1 : 0;
    }
  }
  return observed;
}

IrradianceErrors CompareIrradiance(const FacadeIrradiance& result, const FacadeIrradiance& truth) {
  IrradianceErrors e;
  e.horizontal = ComparePlane(result.horizontal, truth.horizontal, "horizontal");
  e.north = ComparePlane(result.north, truth.north, "north facade");
  e.east = ComparePlane(result.east, truth.east, "east facade");
  e.south = ComparePlane(result.south, truth.south, "south facade");
  e.west = ComparePlane(result.west, truth.west, "west facade");
  return e;
}

DomeMeasures MeasureDome(const Dome& result, std::span<const float> coverage,
                         const DomeMeasureInputs& inputs) {
  if (inputs.truth == nullptr) throw InputError("dome measures: no truth dome");
  const Dome& truth = *inputs.truth;
  CheckRgbSize(truth, "dome measures (truth)");
  CheckRgbSize(result, "dome measures (result)");
  DomeMeasures m;
  m.result_grid = result.grid;
  m.resampled = !SameGrid(result.grid, truth.grid);
  const Dome result_truth_units = ScaleChannels(result, inputs.relative_to_truth);
  const Dome on_truth_grid = ResampleDome(result_truth_units, truth.grid);

  std::vector<double> weights =
      HemisphereWeightsSr(truth.grid, inputs.sun_dir_enu, inputs.sun_exclusion_deg);
  const std::optional<RelativeRmse> hemisphere =
      ComputeRelativeRmse(on_truth_grid, truth, weights);
  if (!hemisphere) {
    throw InputError("dome measures: the truth dome is zero over the upper hemisphere (less the "
                     "sun cap) in some channel");
  }
  m.hemisphere = *hemisphere;

  std::vector<std::uint8_t> observed(weights.size(), 0);
  if (!coverage.empty()) observed = ObservedOnGrid(coverage, result.grid, truth.grid);
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (observed[i] == 0) weights[i] = 0;
  }
  m.observed = ComputeRelativeRmse(on_truth_grid, truth, weights);

  // Both on the truth's grid: the same directions and solid angles, so the quadrature's own error
  // (O(h^2), docs/dome_grid.md) cancels from the comparison.
  m.irradiance = CompareIrradiance(ComputeFacadeIrradiance(on_truth_grid),
                                   ComputeFacadeIrradiance(truth));
  return m;
}

}  // namespace skydome
