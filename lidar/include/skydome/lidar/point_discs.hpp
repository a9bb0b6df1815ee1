#pragma once
// Lidar points as ray-casting geometry: one disc per point, its radius from the local spacing, its
// orientation from the local normal where the neighbourhood is planar (facades, ground), facing
// each ray elsewhere, and a class from the LAS codes or, where the cloud has none, from the shape
// of the neighbourhood (scattered: vegetation). Vegetation discs are leaf-sized, so a crown stays
// a partial occluder (docs/geometry_masks.md). PCL does the neighbour searches and the normals,
// behind this header.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "skydome/lidar/geometry_class.hpp"
#include "skydome/lidar/point_cloud.hpp"

namespace skydome {

class RayScene;

struct PointDiscOptions {
  /// Neighbours for the local spacing: spacing = mean distance to the k nearest (k = 8: on a
  /// square grid of step s that is (4 + 4 sqrt 2) s / 8 = 1.207 s; 8 rather than 4 so that
  /// anisotropic scan-line patterns, dense along a line and sparse across, still see the
  /// next line). Default 8.
  int spacing_neighbours = 8;
  /// Disc radius = radius_factor * spacing: 0.85 gives 1.03 s on a square grid, above the
  /// s / sqrt 2 that closes it, with room for lines up to ~2.5x farther apart than their points.
  double radius_factor = 0.85;
  /// Clamp of the radius, metres: the floor keeps noise-dense clusters from vanishing, the
  /// ceiling keeps an isolated far point from becoming a wall. Defaults 0.02 and 0.6.
  double min_radius_m = 0.02;
  double max_radius_m = 0.6;
  /// Neighbours for the normal and the shape features (PCL's covariance plane fit). Default 16.
  int normal_neighbours = 16;
  /// A normal is reliable (oriented disc) when the surface variation lambda3 / (l1 + l2 + l3)
  /// is below this (a plane with 1 cm noise over 0.2 m: ~0.005) and the neighbourhood is not a
  /// line (lambda2 / lambda1 above `min_planar_spread`). Defaults 0.02 and 0.05.
  double max_planar_curvature = 0.02;
  double min_planar_spread = 0.05;
  /// Without LAS classes: a point is vegetation when its scattering lambda3 / lambda1 is at
  /// least this (leaves in a crown: 0.2-0.6; planes 0.00x; building corners below 0.1).
  /// Default 0.12.
  double vegetation_min_scattering = 0.12;
  /// Vegetation discs are leaf-sized: radius = min(spacing radius, this). Default 0.15 m (a
  /// 0.28 m leaf has the area of a 0.158 m disc), so a sparse crown lets sky through.
  double vegetation_max_radius_m = 0.15;
  /// Use LAS classes when the cloud has them (else the shape decides). Default on.
  bool use_las_classes = true;
  /// Thin structures (cables, posts, ropes): a point that is not building, ground or vegetation
  /// and whose neighbourhood is a line (lambda2 / lambda1 below `thin_max_spread`) becomes a
  /// chain of view-facing discs along the line: as long as its spacing disc (+-radius along the
  /// line's direction), as wide as the line's cross-section, radius thin_radius_factor x
  /// sqrt(lambda2) clamped to [min_radius_m, spacing radius]. A sparse scan of a 3 cm cable
  /// otherwise gets discs of up to max_radius_m, 40 times the cable (docs/geometry_masks.md).
  /// sqrt 2: the points of a cylinder of radius a, around it or on the side a scanner sees,
  /// spread with a standard deviation a / sqrt 2 across it. Defaults on, 0.05, sqrt 2.
  bool thin_structures = true;
  double thin_max_spread = 0.05;
  double thin_radius_factor = 1.4142135623730951;

  /// Throws InputError naming the field when a value is out of range.
  void Check() const;
};

/// The discs of one cloud, split by kind because a RayScene geometry is either all oriented or
/// all view-facing. Index lists map back to the cloud.
struct PointDiscs {
  std::vector<Eigen::Vector3d> oriented_centres_enu;
  std::vector<float> oriented_radii_m;
  std::vector<Eigen::Vector3f> oriented_normals;
  std::vector<GeometryClass> oriented_classes;

  std::vector<Eigen::Vector3d> facing_centres_enu;
  std::vector<float> facing_radii_m;
  std::vector<GeometryClass> facing_classes;

  /// The thin structures' chains (view-facing discs; PointDiscOptions::thin_structures).
  std::vector<Eigen::Vector3d> thin_centres_enu;
  std::vector<float> thin_radii_m;
  std::vector<GeometryClass> thin_classes;

  /// Per input point, in cloud order: spacing (m), radius (m; a thin point's: its chain's
  /// cross-section), surface variation, class, whether it is a thin structure's.
  std::vector<float> spacing_m;
  std::vector<float> radius_m;
  std::vector<float> curvature;
  std::vector<GeometryClass> classes;
  std::vector<std::uint8_t> thin;

  std::size_t vegetation_from_shape = 0;  ///< points called vegetation by their shape
  std::size_t thin_points = 0;            ///< points made chains (thin_structures)
  std::size_t thin_discs = 0;             ///< discs of those chains (the thin set)
  double median_spacing_m = 0.0;
  /// Points that got no disc because no cast ray can reach them (CastRays); their class is the
  /// LAS's, their spacing 0. Zero without CastRays.
  std::size_t unreached_points = 0;

  std::size_t size() const { return spacing_m.size(); }
};

/// What the caller knows of every ray it will cast into the discs: each starts at one of
/// `origins_enu` and rises at least `min_elevation_rad` (negative: dips at most that far) above
/// the horizontal. A mask's rays leave the cameras at or above the horizon, so the ground and
/// the lower floors below the cameras are out of their reach.
struct CastRays {
  std::vector<Eigen::Vector3d> origins_enu;
  double min_elevation_rad = 0.0;

  /// False where no such ray can meet any point within `extent_m` of `p_enu`.
  bool CanReach(const Eigen::Vector3d& p_enu, double extent_m) const;
};

/// Discs for every point of `cloud` (ENU metres). Needs at least 3 points when the cloud is not
/// empty (fewer: every point a facing disc of min_radius); an empty cloud gives empty discs.
/// Throws InputError naming `source` on a non-finite coordinate or bad options. Deterministic:
/// the same output whatever the thread count.
///
/// With `cast` and LAS classes, a point that none of the rays can reach (its disc, or its thin
/// chain, cannot extend into their reach) gets no disc and no neighbourhood search: the other
/// points' neighbourhoods are searched among all points, so their discs are those made without
/// `cast`. Without LAS classes `cast` is not used: every point's class (vegetation or not)
/// comes from its neighbourhood, and the height grids need it.
PointDiscs MakePointDiscs(const PointCloud& cloud, const PointDiscOptions& options = {},
                          std::string_view source = "point cloud", const CastRays* cast = nullptr);

/// Adds the disc sets to `scene` (oriented, facing, thin chains) and returns their geometry ids
/// in that order.
std::vector<std::uint32_t> AddPointDiscs(RayScene& scene, const PointDiscs& discs,
                                         std::string_view source = "point cloud");

}  // namespace skydome
