#pragma once
// What a sky model gives on the sky rows of a dome grid, before anything makes it positive: so that
// a model that goes negative (a fitted Perez indicatrix below zero somewhere the samples did not
// reach) is counted and refused, never clamped into a dome (issue 6).
#include <Eigen/Core>

#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/sky_radiance_function.hpp"

namespace skydome {

/// The model at every pixel centre of the sky rows (0 .. (H-1)/2, the horizon row of an odd H
/// taken at the horizon), the directions the dome's model and hole filling evaluate.
struct ModelGridCheck {
  long long pixels = 0;                ///< pixels evaluated
  long long negative_values = 0;       ///< pixel-channels below zero
  long long negative_pixels = 0;       ///< pixels with any channel below zero
  long long non_finite_values = 0;     ///< pixel-channels NaN or infinite
  /// Pixels closer to the horizon than perez.hpp's guard (cos zenith < kPerezMinCosZenith): a
  /// Perez or CIE model is evaluated there at the guard, not at the pixel's zenith angle.
  long long horizon_guard_pixels = 0;
  double most_negative_value = 0;      ///< the lowest value met when below zero, else 0
  Eigen::Vector3d most_negative_dir_enu = Eigen::Vector3d::Zero();  ///< where (zero if none)

  bool Physical() const { return negative_values == 0 && non_finite_values == 0; }
};

/// Evaluates `model` on the grid's sky rows. Throws InputError on a bad grid or an empty model.
ModelGridCheck CheckModelOnGrid(const DomeGrid& grid, const SkyModelRgb& model);

}  // namespace skydome
