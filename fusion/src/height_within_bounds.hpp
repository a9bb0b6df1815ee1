#pragma once
// Internal to geometry_labels.cpp: LidarHeightGrid::MaxZWithin bounded from the cell holding the
// point alone. The wall march asks the city grid for the highest roof within 1.5 m of many of
// its samples; the bounds settle most of them without visiting the cells one by one.
#include <Eigen/Core>
#include <vector>

#include "skydome/fusion/geometry_scene.hpp"

namespace skydome::fusion_internal {

class HeightWithinBounds {
 public:
  /// For MaxZWithin(xy, radius_m) on `grid` (kept by reference: it must outlive this).
  HeightWithinBounds(const LidarHeightGrid& grid, double radius_m);

  /// lower <= grid.MaxZWithin(xy, radius_m) <= upper, both the highest of a square of cells
  /// around xy's (those sure to lie within the radius of any point of it, and those that may).
  /// False when xy lies outside the grid: then there are no bounds.
  bool At(const Eigen::Vector2d& xy, double& lower, double& upper) const;

  /// The squares' half-sides in cells (tests).
  int inner_cells() const { return inner_cells_; }
  int outer_cells() const { return outer_cells_; }

 private:
  const LidarHeightGrid& grid_;
  int inner_cells_ = 0, outer_cells_ = 0;
  std::vector<float> inner_max_, outer_max_;  ///< per cell, the highest of its square
};

}  // namespace skydome::fusion_internal
