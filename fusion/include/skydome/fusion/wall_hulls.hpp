#pragma once
// Where in each 1 m cell of the lidar's wall height field the scanned wall actually stands: the
// convex hull (horizontal) of the building points in the cell and within a margin of it. The
// volume rule's cells fill a whole metre around a wall that is a few centimetres thick, so a ray
// that passes beside a facade (a narrow sky slit between two buildings, seen along its length)
// was taken as inside it; the hull keeps the wall where its points are (docs/geometry_masks.md,
// "Lidar volume rule"). The margin bridges gaps along a wall (glass that returned nothing at
// any height) across a cell's border.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace skydome {

struct LidarHeightGrid;

struct WallHulls {
  /// Per cell of the grid it was made for (row-major, nx * ny + 1 entries): the hull of cell i
  /// is vertices[offsets[i] .. offsets[i + 1]), counter-clockwise; 1 or 2 vertices for a point
  /// or a segment; none for an empty cell. Empty when not made.
  std::vector<std::uint32_t> offsets;
  std::vector<Eigen::Vector2d> vertices;  ///< ENU metres
  /// Per cell, the highest of the points its hull took (its own and those within the margin):
  /// the wall's top over the hull. A window under a roof whose points fell in the next cell
  /// stays under it. -inf for a cell without a hull.
  std::vector<float> top_z;
  double margin_m = 0.0;                  ///< how far outside its cell a point still counts

  bool empty() const { return offsets.empty(); }

  /// Whether the horizontal segment a..b comes within `tolerance_m` of cell `cell`'s hull (or
  /// lies inside it). False for a cell without points.
  bool SegmentMeets(std::size_t cell, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double tolerance_m) const;
};

/// The hulls of `points` (ENU metres; only x and y matter) on the cells of `grid` (its origin,
/// cell size and extent), each cell taking the points within `margin_m` outside it as well. A
/// cell the grid has empty (no point of its own) gets no hull.
/// Throws InputError for a margin outside 0..cell size.
WallHulls MakeWallHulls(const LidarHeightGrid& grid, const std::vector<Eigen::Vector3d>& points, double margin_m);

}  // namespace skydome
