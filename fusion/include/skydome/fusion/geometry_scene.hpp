#pragma once
// The geometry of one segment, loaded once and shared by all its images: the manifest's point
// clouds as discs (lidar/point_discs.hpp) and meshes (city models) in one committed RayScene,
// plus what the trust rules of the geometry labels need (docs/geometry_masks.md). Read-only after
// LoadSegmentGeometry returns, so any number of images may be labelled from it at once.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "skydome/core/segment_manifest.hpp"
#include "skydome/lidar/point_discs.hpp"
#include "skydome/lidar/ray_scene.hpp"
#include "skydome/lidar/source_to_enu.hpp"
#include "skydome/fusion/wall_hulls.hpp"

namespace skydome {

/// Which of the manifest's geometry sources make the masks.
enum class GeometrySources : std::uint8_t { kLidar, kCity, kBoth };
/// "lidar", "city", "both".
std::string ToString(GeometrySources sources);
/// Parses "lidar", "city", "both"; InputError naming `where` otherwise.
GeometrySources ParseGeometrySources(const std::string& text, const std::string& where);

struct SegmentGeometryOptions {
  /// Point clouds (lidar), meshes (city), or both. Default both.
  GeometrySources sources = GeometrySources::kBoth;
  /// When true, a selected source that cannot be used (missing file, wrong CRS, no points, no
  /// triangles, non-finite numbers) is an InputError (exit 2): the user asked for geometry.
  /// When false, it is a warning and the segment goes on without it (colour only if none is
  /// left). Default false.
  bool required = false;
  PointDiscOptions discs;
  SourceEnuOptions enu;
  /// Threads for the BVH build; 0 = TBB's default.
  int build_threads = 0;
  /// Point clouds thinned to one point per voxel of this edge, metres, before the discs are
  /// made (ThinToVoxels, lidar/point_thinning.hpp); 0 keeps every point. 0..kMaxThinVoxelM.
  /// Default 0.
  double lidar_voxel_m = 0.0;
  /// Where every ray the masks will cast starts and how low it may dip (CastRays,
  /// lidar/point_discs.hpp): lidar points out of their reach get no disc. Unset (the default):
  /// every point gets one, as a caller that casts anywhere needs.
  std::optional<CastRays> cast_rays;
  /// The walls' hulls (SegmentGeometry::building_hulls): a cell's hull takes the building points
  /// within this many metres outside it as well, so that a gap along a wall shorter than this
  /// (glass that returned nothing at any height) does not open at a cell's border. 0..1 (the
  /// cell). Default 0.5.
  double wall_hull_margin_m = 0.5;
};

/// The solid lidar points' heights on a coarse horizontal grid, for the lidar trust rule.
struct LidarHeightGrid {
  double cell_m = 5.0;
  Eigen::Vector2d min_xy = Eigen::Vector2d::Zero();
  int nx = 0, ny = 0;
  std::vector<float> max_z;  ///< -inf where a cell holds no solid point

  /// Per cell, the chessboard distance in cells to the nearest cell that is not empty (0 for
  /// those, 65535 at most; all 65535 when every cell is empty); empty until IndexEmptyCells.
  /// Lets a march along a ray leap over empty space without missing a cell.
  std::vector<std::uint16_t> empty_reach_cells;

  /// Highest solid point within `radius_m` (horizontal) of `xy`, -inf if none.
  double MaxZWithin(const Eigen::Vector2d& xy, double radius_m) const;
  /// The cell holding `xy`, -inf outside the grid or in an empty cell.
  double MaxZAt(const Eigen::Vector2d& xy) const {
    const double fx = Floor(InCells(xy.x() - min_xy.x())), fy = Floor(InCells(xy.y() - min_xy.y()));
    if (fx < 0 || fy < 0 || fx >= nx || fy >= ny) return -std::numeric_limits<double>::infinity();
    return max_z[static_cast<std::size_t>(fy) * nx + static_cast<std::size_t>(fx)];
  }
  /// How far (metres, horizontal) from `xy` every point is sure to lie in an empty cell or
  /// outside the grid, as MaxZAt sees it: 0 in a cell that is not empty, and 0 when
  /// empty_reach_cells is not indexed. Conservative by a thousandth of a cell for rounding.
  double EmptyRadiusAt(const Eigen::Vector2d& xy) const;
  /// Fills empty_reach_cells (two chamfer passes, exact for the chessboard distance).
  void IndexEmptyCells();

  /// std::floor's value (but 0 for -0), inline: the march along a ray calls it per sample, and
  /// without SSE4.1 std::floor is a library call.
  /// v / cell_m, without the division on the 1 m grids (where it is v itself).
  double InCells(double v) const { return cell_m == 1.0 ? v : v / cell_m; }

  static double Floor(double v) {
    if (!(std::abs(v) < 4503599627370496.0)) return std::floor(v);  // 2^52: already whole, or NaN
    const double t = static_cast<double>(static_cast<long long>(v));
    return t > v ? t - 1.0 : t;
  }
};

struct SegmentGeometry {
  RayScene scene;                        ///< committed
  std::vector<std::uint8_t> is_lidar;    ///< per geometry id: 1 for discs, 0 for meshes
  bool has_lidar = false;                ///< at least one point cloud made it into the scene
  bool has_city = false;                 ///< at least one mesh made it into the scene
  LidarHeightGrid lidar_heights;         ///< solid (non-vegetation) lidar points, 5 m cells
  /// Building (and unclassified) lidar points on 1 m cells: the scanned walls as a height field,
  /// for the lidar's volume rule (a ray under a scanned wall's top is inside it).
  LidarHeightGrid building_heights;
  /// The same points' horizontal hull per cell of building_heights (wall_hulls.hpp): where in
  /// the cell the wall stands, for the volume rule on hulls (GeometryLabelOptions::lidar_volume_hulls).
  WallHulls building_hulls;
  /// The city meshes' footprints on 1 m cells (the cells each triangle's horizontal projection
  /// touches, a wall's a segment, at its highest vertex; not its bounding box, which for a street
  /// at an angle to the grid covers ground beside the building): where the model has a building,
  /// for the lidar's unscanned-top and unobserved rules.
  LidarHeightGrid city_heights;
  Eigen::AlignedBox3d city_bounds_enu;   ///< bounds of the meshes, empty when none
  std::vector<std::string> sources_used; ///< files in the scene
  std::vector<std::string> warnings;     ///< sources dropped, CRS notes, degenerate triangles
  std::size_t points = 0, discs_oriented = 0, discs_facing = 0, triangles = 0;
  std::size_t thin_points = 0, thin_discs = 0;  ///< PointDiscs::thin_points, thin_discs
  std::size_t points_read = 0;           ///< lidar points in the sources, before the thinning
  std::size_t points_unreached = 0;      ///< of `points`, those out of the cast rays' reach: no disc
  double median_spacing_m = 0.0;
  double load_seconds = 0.0;

  bool empty() const { return !has_lidar && !has_city; }
};

/// Loads the manifest's geometry sources selected by `options.sources` into one scene. Bad
/// sources per options.required (above); the messages name the file.
SegmentGeometry LoadSegmentGeometry(const SegmentManifest& manifest,
                                    const SegmentGeometryOptions& options = {});

/// The same from meshes (city models) and clouds already in ENU, for callers with their own
/// readers and for tests; options.sources still selects. Bad input throws InputError.
SegmentGeometry MakeSegmentGeometry(const std::vector<TriangleMesh>& meshes_enu,
                                    const std::vector<PointCloud>& clouds_enu,
                                    const SegmentGeometryOptions& options = {});

}  // namespace skydome
