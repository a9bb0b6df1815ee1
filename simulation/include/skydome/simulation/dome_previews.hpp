#pragma once
// Pictures of `skydome eval --previews` (docs/results.md): tone-mapped domes and a map of where a
// result dome differs from the truth. For looking at, not for measuring.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "skydome/sky/dome_grid.hpp"

namespace skydome {

/// The white point shared by the truth and the result previews: the 99th percentile of the
/// truth's brightest channel over the upper hemisphere (the circumsolar peak would darken all the
/// rest). Positive; 1 for an all-zero truth.
double PreviewWhite(const Dome& truth);

struct DifferenceMapInputs {
  Eigen::Vector3d sun_dir_enu = Eigen::Vector3d::UnitZ();
  double sun_exclusion_deg = 3.0;
  /// One per pixel of the truth's grid, 1 where observed; empty: everything observed.
  std::vector<std::uint8_t> observed;
  /// |(D - T) / T| at which the colour saturates. Default 0.5 (50 %).
  double full_scale = 0.5;
};

/// Linear RGB (interleaved, row-major) on the truth's grid of (mean_c D - mean_c T) / mean_c T:
/// white at 0, red where the result is brighter, blue where darker; unobserved directions at half
/// brightness, the sun cap yellow, below the horizon black. `result` on the truth's grid, in its
/// units. Throws InputError on grids that differ or an `observed` of the wrong size.
std::vector<float> RelativeDifferenceRgb(const Dome& result, const Dome& truth,
                                         const DifferenceMapInputs& inputs);

}  // namespace skydome
