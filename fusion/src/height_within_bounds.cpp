// MaxZWithin bounded per cell (height_within_bounds.hpp).
#include "height_within_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace skydome::fusion_internal {
namespace {

// The highest value within `k` cells (chessboard distance) of each cell: rows, then columns.
std::vector<float> SquareMax(const std::vector<float>& z, int nx, int ny, int k) {
  std::vector<float> rows(z.size()), out(z.size());
  const auto at = [nx](int x, int y) { return static_cast<std::size_t>(y) * nx + x; };
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      float m = -std::numeric_limits<float>::infinity();
      for (int q = std::max(0, x - k); q <= std::min(nx - 1, x + k); ++q) m = std::max(m, z[at(q, y)]);
      rows[at(x, y)] = m;
    }
  }
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      float m = -std::numeric_limits<float>::infinity();
      for (int q = std::max(0, y - k); q <= std::min(ny - 1, y + k); ++q) m = std::max(m, rows[at(x, q)]);
      out[at(x, y)] = m;
    }
  }
  return out;
}

}  // namespace

HeightWithinBounds::HeightWithinBounds(const LidarHeightGrid& grid, double radius_m) : grid_(grid) {
  if (grid.nx <= 0 || grid.ny <= 0 || !(radius_m >= 0.0) || !(grid.cell_m > 0.0)) return;
  // The nearest point of a cell k cells over (both ways at most) lies within k sqrt(2) cells of
  // any point of xy's cell; kept 1e-6 short of the radius for MaxZWithin's own rounding. No point
  // of a cell more than floor(r) + 1 cells over lies within r.
  const double r_cells = radius_m / grid.cell_m;
  while ((inner_cells_ + 1) * std::sqrt(2.0) < r_cells * (1.0 - 1e-6)) ++inner_cells_;
  outer_cells_ = static_cast<int>(std::floor(r_cells)) + 1;
  inner_max_ = SquareMax(grid.max_z, grid.nx, grid.ny, inner_cells_);
  outer_max_ = SquareMax(grid.max_z, grid.nx, grid.ny, outer_cells_);
}

bool HeightWithinBounds::At(const Eigen::Vector2d& xy, double& lower, double& upper) const {
  if (inner_max_.empty()) return false;
  // The cell as MaxZAt finds it.
  const double fx = LidarHeightGrid::Floor(grid_.InCells(xy.x() - grid_.min_xy.x()));
  const double fy = LidarHeightGrid::Floor(grid_.InCells(xy.y() - grid_.min_xy.y()));
  if (!(fx >= 0 && fy >= 0 && fx < grid_.nx && fy < grid_.ny)) return false;
  const std::size_t c = static_cast<std::size_t>(fy) * grid_.nx + static_cast<std::size_t>(fx);
  lower = inner_max_[c];
  upper = outer_max_[c];
  return true;
}

}  // namespace skydome::fusion_internal
