#pragma once
// Internal to geometry_labels.cpp: the volume rule on the walls' hulls (wall_hulls.hpp). The
// ray's horizontal path is walked cell by cell (every cell it crosses, not samples), and a cell
// blocks it only where the ray, below the hull's top, comes within a tolerance of the hull of
// the cell's points: inside the wall, not beside it. Where it passes over a hull (above its top),
// the unscanned-top rule asks whether the wall may go on up there; beside a hull it may not.
#include <Eigen/Core>

#include <functional>
#include <limits>

#include "skydome/fusion/geometry_scene.hpp"
#include "skydome/fusion/wall_hulls.hpp"

namespace skydome::fusion_internal {

struct HullMarch {
  const LidarHeightGrid& walls;  ///< the tops (1 m cells), IndexEmptyCells done for the leaps
  const WallHulls& hulls;        ///< made on `walls`
  double full_reach_m = 0;       ///< beyond it a cell counts as tall as `tallest_z`
  double max_range_m = 0;        ///< the walk stops this far out (horizontal)
  double tallest_z = 0;          ///< no top within the range is higher
  double tolerance_m = 0;        ///< how near the hull a ray still counts as inside it
  /// The unscanned-top rule: whether a ray at height z over a hull (its cell's scanned top `top`), t out
  /// (horizontal) at xy, may pass through what stands there unseen. Empty: no such rule.
  std::function<bool(double top, double t, const Eigen::Vector2d& xy, double z)> unseen;
  /// Where the unscanned-top rule stops looking (a rising ray above this height).
  double unseen_z_stop = -std::numeric_limits<double>::infinity();
};

struct HullVerdict {
  double blocked_m = std::numeric_limits<double>::quiet_NaN();  ///< slant distance; NaN: not blocked
  bool over_unscanned_top = false;  ///< passed over a hull whose top the scanner may not have seen
};

/// Walks the ray from `c` along the unit direction `d`: the slant distance to where it first
/// enters a wall below the wall's top (NaN when it never does, or is vertical), and whether,
/// before that, it passed over a hull that `unseen` says may go on up.
HullVerdict WalkHulls(const HullMarch& march, const Eigen::Vector3d& c, const Eigen::Vector3d& d);

/// WalkHulls' block alone.
inline double FirstHullBlock(const HullMarch& march, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  return WalkHulls(march, c, d).blocked_m;
}


}  // namespace skydome::fusion_internal
