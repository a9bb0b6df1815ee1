#pragma once
// The ray-casting scene: triangle meshes and lidar points (as discs) in one Embree 3 scene.
// Coordinates enter as ENU metres in double. Embree works in float, so everything is stored
// relative to a local origin (float(p - local_origin), the difference taken in double): a float
// has ~1e-7 relative precision, which is 1 m at 1e7 m but 0.1 mm at 1 km from the local origin.
// Embree stays behind a pimpl: this header needs only std and Eigen.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "skydome/lidar/geometry_class.hpp"
#include "skydome/lidar/point_cloud.hpp"
#include "skydome/lidar/triangle_mesh.hpp"

namespace skydome {

enum class SceneBuildQuality : std::uint8_t { kLow, kMedium, kHigh };

struct RaySceneOptions {
  /// Local origin of the float coordinates, ENU metres. Default (empty): the centre of the bounds
  /// of the first non-empty geometry added.
  std::optional<Eigen::Vector3d> local_origin_enu;
  /// Embree's RTC_SCENE_FLAG_ROBUST: watertight triangle tests, so a ray through a shared edge or
  /// vertex never slips between two triangles (grazing rays, box corners). Default on.
  bool robust = true;
  /// Embree's BVH build quality. Default medium (Embree's own default).
  SceneBuildQuality build_quality = SceneBuildQuality::kMedium;
  /// Threads for the BVH build (a tbb::task_arena); 0 (default) = TBB's default.
  int build_threads = 0;
};

/// What the scene holds, for reports. Counts are filled as geometry is added.
struct RaySceneStats {
  std::size_t geometries = 0;
  std::size_t triangles = 0;
  /// Triangles of zero area in the stored float coordinates (repeated or collinear vertices).
  /// Embree accepts them and never hits them; they are counted, not rejected.
  std::size_t degenerate_triangles = 0;
  std::size_t discs = 0;
  /// Largest |coordinate| after the local-origin shift: precision ~ 6e-8 * this, in metres.
  double max_local_coordinate_m = 0.0;
};

/// The kind of one geometry of the scene.
enum class SceneGeometryKind : std::uint8_t { kTriangles, kViewFacingDiscs, kOrientedDiscs };

class RayScene {
 public:
  explicit RayScene(RaySceneOptions options = {});
  ~RayScene();
  RayScene(RayScene&&) noexcept;
  RayScene& operator=(RayScene&&) noexcept;
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  /// Adds a triangle mesh (ENU metres) and returns its geometry id (0, 1, 2... in the order of
  /// the Add calls; primitive ids are triangle indices). Each triangle's class comes from
  /// mesh.geometry_class when that is filled (it must then have one entry per triangle), else
  /// `default_class`. Throws InputError, naming `source_name` and the index, on a non-finite
  /// vertex or a vertex index out of range. Must come before Commit().
  std::uint32_t AddMesh(const TriangleMesh& mesh, GeometryClass default_class,
                        std::string_view source_name = "mesh");

  /// Adds lidar points as discs of radius `radii_m[i]` centred at `centres_enu[i]` and returns the
  /// geometry id (primitive ids are point indices). `normals` empty: discs facing each ray
  /// (RTC_GEOMETRY_TYPE_DISC_POINT); else one normal per point (ORIENTED_DISC_POINT, normalised
  /// here). `classes` empty (all kUnknown) or one per point. Throws InputError naming
  /// `source_name` and the index on a non-finite centre, a radius that is not finite and > 0, a
  /// zero or non-finite normal, or sizes that differ.
  std::uint32_t AddDiscs(std::span<const Eigen::Vector3d> centres_enu,
                         std::span<const float> radii_m, std::span<const Eigen::Vector3f> normals,
                         std::span<const GeometryClass> classes,
                         std::string_view source_name = "discs");

  /// A point cloud (ENU metres) as discs: classes from its LAS codes when it has them
  /// (GeometryClassFromLasCode), else `default_class`; oriented discs when it has normals.
  /// `radii_m`: one per point. Same checks as AddDiscs (also: cloud.normals and cloud.las_class
  /// must be empty or one per point).
  std::uint32_t AddPointCloud(const PointCloud& cloud, std::span<const float> radii_m,
                              GeometryClass default_class,
                              std::string_view source_name = "point cloud");

  /// Builds the BVH. After it the scene is read-only and can be given to RayCasters. An empty
  /// scene commits fine (every ray misses). Embree errors throw ProcessingError.
  void Commit();
  bool committed() const;

  /// Bounds of everything added, ENU metres (discs padded by their radius); empty when nothing.
  const Eigen::AlignedBox3d& bounds_enu() const;
  /// The local origin, once fixed (by the options or by the first non-empty geometry).
  std::optional<Eigen::Vector3d> local_origin_enu() const;
  const RaySceneStats& stats() const;

  std::size_t geometry_count() const;
  SceneGeometryKind geometry_kind(std::uint32_t geometry_id) const;
  /// Class of one primitive; throws std::out_of_range on a bad id.
  GeometryClass primitive_class(std::uint32_t geometry_id, std::uint32_t primitive_id) const;

  /// The Embree side, for the ray caster (defined in lidar/src/embree_scene.hpp).
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace skydome
