#pragma once
// The nearest seed pixel of every pixel of the upper dome rows, by great-circle angle (internal to
// skydome/src; used by the hole filling).
#include <Eigen/Core>
#include <vector>

#include "skydome/sky/dome_grid.hpp"

namespace skydome::detail {

struct NearestSeeds {
  /// Row-major over rows 0..last_row, W per row: the index of the nearest seed pixel (-1 when
  /// there is no seed at all) and the angle to it, radians.
  std::vector<int> seed;
  std::vector<double> angle_rad;
};

/// `dirs_enu` are the unit directions of the pixel centres of rows 0..last_row, `is_seed` marks the
/// seeds, both row-major with W per row. A vector-propagation distance transform: raster passes
/// (forward and backward, longitude wrapping through the shared south meridian) hand each pixel
/// its neighbours' nearest seed when that seed is closer by the exact angle, until nothing
/// changes. Exact angles make it correct on the sphere whatever the pixel width (the pole row is
/// one point, and propagates through its own row); ties keep the first seed found, so the
/// result depends only on the input.
NearestSeeds NearestSeedOnSphere(const DomeGrid& grid, int last_row,
                                 const std::vector<Eigen::Vector3d>& dirs_enu,
                                 const std::vector<char>& is_seed);

}  // namespace skydome::detail
