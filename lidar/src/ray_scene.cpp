#include "skydome/lidar/ray_scene.hpp"

#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "embree_geometry.hpp"
#include "embree_scene.hpp"
#include "skydome/core/error.hpp"

namespace skydome {

namespace {

std::string Where(std::string_view source, const char* what, std::size_t index) {
  return std::string(source) + ": " + what + " " + std::to_string(index);
}

bool AllFinite(const Eigen::Vector3d& p) { return p.allFinite(); }

RTCBuildQuality ToEmbree(SceneBuildQuality q) {
  switch (q) {
    case SceneBuildQuality::kLow:
      return RTC_BUILD_QUALITY_LOW;
    case SceneBuildQuality::kHigh:
      return RTC_BUILD_QUALITY_HIGH;
    case SceneBuildQuality::kMedium:
      break;
  }
  return RTC_BUILD_QUALITY_MEDIUM;
}

}  // namespace

RayScene::Impl::~Impl() {
  if (scene != nullptr) rtcReleaseScene(scene);
  if (device != nullptr) rtcReleaseDevice(device);
}

RayScene::RayScene(RaySceneOptions options) : impl_(std::make_unique<Impl>()) {
  if (options.build_threads < 0) {
    throw InputError("RaySceneOptions.build_threads must be >= 0, got " +
                     std::to_string(options.build_threads));
  }
  if (options.local_origin_enu && !options.local_origin_enu->allFinite()) {
    throw InputError("RaySceneOptions.local_origin_enu is not finite");
  }
  impl_->options = options;
  impl_->local_origin_enu = options.local_origin_enu;
  impl_->device = NewEmbreeDevice(impl_->errors);
  impl_->scene = rtcNewScene(impl_->device);
  impl_->errors.ThrowIfError("scene creation");
  rtcSetSceneFlags(impl_->scene, options.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
  rtcSetSceneBuildQuality(impl_->scene, ToEmbree(options.build_quality));
  impl_->errors.ThrowIfError("scene setup");
}

RayScene::~RayScene() = default;
RayScene::RayScene(RayScene&&) noexcept = default;
RayScene& RayScene::operator=(RayScene&&) noexcept = default;

namespace {

void RequireNotCommitted(const RayScene::Impl& impl, std::string_view source) {
  if (impl.committed) {
    throw std::logic_error("RayScene: cannot add '" + std::string(source) + "' after Commit()");
  }
}

// Fixes the local origin on the first non-empty geometry; records the stats' precision figure.
const Eigen::Vector3d& EnsureOrigin(RayScene::Impl& impl, const Eigen::AlignedBox3d& box) {
  if (!impl.local_origin_enu) impl.local_origin_enu = box.center();
  return *impl.local_origin_enu;
}

void NoteLocalExtent(RayScene::Impl& impl, const Eigen::AlignedBox3d& box) {
  const Eigen::Vector3d& o = *impl.local_origin_enu;
  const double extent =
      std::max((box.min() - o).cwiseAbs().maxCoeff(), (box.max() - o).cwiseAbs().maxCoeff());
  impl.stats.max_local_coordinate_m = std::max(impl.stats.max_local_coordinate_m, extent);
}

void AttachGeometry(RayScene::Impl& impl, RTCGeometry geometry, std::uint32_t id,
                    const char* what) {
  rtcCommitGeometry(geometry);
  rtcAttachGeometryByID(impl.scene, geometry, id);
  rtcReleaseGeometry(geometry);  // the scene holds its own reference
  impl.errors.ThrowIfError(what);
}

void ValidateMesh(const TriangleMesh& mesh, std::string_view source) {
  if (!mesh.geometry_class.empty() && mesh.geometry_class.size() != mesh.triangles.size()) {
    throw InputError(std::string(source) + ": geometry_class has " +
                     std::to_string(mesh.geometry_class.size()) + " entries for " +
                     std::to_string(mesh.triangles.size()) + " triangles");
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!AllFinite(mesh.vertices[i])) throw InputError(Where(source, "non-finite vertex", i));
  }
  const std::size_t n_vertices = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::uint32_t v : mesh.triangles[t]) {
      if (v >= n_vertices) {
        throw InputError(Where(source, "vertex index out of range in triangle", t) + " (index " +
                         std::to_string(v) + ", " + std::to_string(n_vertices) + " vertices)");
      }
    }
  }
}

}  // namespace

std::uint32_t RayScene::AddMesh(const TriangleMesh& mesh, GeometryClass default_class,
                                std::string_view source_name) {
  Impl& impl = *impl_;
  RequireNotCommitted(impl, source_name);
  ValidateMesh(mesh, source_name);
  const auto id = static_cast<std::uint32_t>(impl.geometries.size());
  SceneGeometryRecord record;
  record.kind = SceneGeometryKind::kTriangles;
  record.classes = mesh.geometry_class.empty()
                       ? std::vector<GeometryClass>(mesh.triangles.size(), default_class)
                       : mesh.geometry_class;
  impl.geometries.push_back(std::move(record));
  ++impl.stats.geometries;
  if (mesh.triangles.empty()) return id;  // nothing Embree could hit: no Embree geometry

  Eigen::AlignedBox3d box;
  for (const auto& p : mesh.vertices) box.extend(p);
  impl.bounds_enu.extend(box);
  const Eigen::Vector3d& origin = EnsureOrigin(impl, box);
  NoteLocalExtent(impl, box);

  std::size_t degenerate = 0;
  RTCGeometry geometry = NewTriangleGeometry(impl, mesh, origin, source_name, degenerate);
  impl.stats.triangles += mesh.triangles.size();
  impl.stats.degenerate_triangles += degenerate;
  AttachGeometry(impl, geometry, id, "mesh attach");
  return id;
}

namespace {

void ValidateDiscs(std::span<const Eigen::Vector3d> centres, std::span<const float> radii,
                   std::span<const Eigen::Vector3f> normals, std::span<const GeometryClass> classes,
                   std::string_view source) {
  const std::size_t n = centres.size();
  auto size_error = [&](const char* what, std::size_t got) {
    return InputError(std::string(source) + ": " + std::to_string(got) + " " + what + " for " +
                      std::to_string(n) + " points");
  };
  if (radii.size() != n) throw size_error("radii", radii.size());
  if (!normals.empty() && normals.size() != n) throw size_error("normals", normals.size());
  if (!classes.empty() && classes.size() != n) throw size_error("classes", classes.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!AllFinite(centres[i])) throw InputError(Where(source, "non-finite centre of point", i));
    if (!std::isfinite(radii[i]) || !(radii[i] > 0.0f)) {
      throw InputError(Where(source, "radius not finite and > 0 at point", i) + " (" +
                       std::to_string(radii[i]) + ")");
    }
    if (!normals.empty()) {
      const Eigen::Vector3f& m = normals[i];
      if (!m.allFinite() || m.squaredNorm() == 0.0f) {
        throw InputError(Where(source, "zero or non-finite normal at point", i));
      }
    }
  }
}

}  // namespace

std::uint32_t RayScene::AddDiscs(std::span<const Eigen::Vector3d> centres_enu,
                                 std::span<const float> radii_m,
                                 std::span<const Eigen::Vector3f> normals,
                                 std::span<const GeometryClass> classes,
                                 std::string_view source_name) {
  Impl& impl = *impl_;
  RequireNotCommitted(impl, source_name);
  ValidateDiscs(centres_enu, radii_m, normals, classes, source_name);
  const auto id = static_cast<std::uint32_t>(impl.geometries.size());
  const bool oriented = !normals.empty();
  SceneGeometryRecord record;
  record.kind = oriented ? SceneGeometryKind::kOrientedDiscs : SceneGeometryKind::kViewFacingDiscs;
  record.classes = classes.empty()
                       ? std::vector<GeometryClass>(centres_enu.size(), GeometryClass::kUnknown)
                       : std::vector<GeometryClass>(classes.begin(), classes.end());
  impl.geometries.push_back(std::move(record));
  ++impl.stats.geometries;
  const std::size_t n = centres_enu.size();
  if (n == 0) return id;

  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(radii_m[i]);
    box.extend(centres_enu[i] - r);
    box.extend(centres_enu[i] + r);
  }
  impl.bounds_enu.extend(box);
  const Eigen::Vector3d& origin = EnsureOrigin(impl, box);
  NoteLocalExtent(impl, box);

  RTCGeometry geometry = NewDiscGeometry(impl, centres_enu, radii_m, normals, origin, source_name);
  impl.stats.discs += n;
  AttachGeometry(impl, geometry, id, "disc attach");
  return id;
}

std::uint32_t RayScene::AddPointCloud(const PointCloud& cloud, std::span<const float> radii_m,
                                      GeometryClass default_class, std::string_view source_name) {
  if (cloud.has_classes() && cloud.las_class.size() != cloud.size()) {
    throw InputError(std::string(source_name) + ": " + std::to_string(cloud.las_class.size()) +
                     " classification codes for " + std::to_string(cloud.size()) + " points");
  }
  std::vector<GeometryClass> classes(cloud.size(), default_class);
  if (cloud.has_classes()) {
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      classes[i] = GeometryClassFromLasCode(cloud.las_class[i]);
    }
  }
  return AddDiscs(cloud.xyz, radii_m, cloud.normals, classes, source_name);
}

void RayScene::Commit() {
  Impl& impl = *impl_;
  if (impl.committed) return;
  if (impl.options.build_threads > 0) {
    tbb::task_arena arena(impl.options.build_threads);
    arena.execute([&] { rtcCommitScene(impl.scene); });
  } else {
    rtcCommitScene(impl.scene);
  }
  impl.errors.ThrowIfError("scene commit");
  impl.committed = true;
}

bool RayScene::committed() const { return impl_->committed; }
const Eigen::AlignedBox3d& RayScene::bounds_enu() const { return impl_->bounds_enu; }
std::optional<Eigen::Vector3d> RayScene::local_origin_enu() const {
  return impl_->local_origin_enu;
}
const RaySceneStats& RayScene::stats() const { return impl_->stats; }
std::size_t RayScene::geometry_count() const { return impl_->geometries.size(); }

SceneGeometryKind RayScene::geometry_kind(std::uint32_t geometry_id) const {
  return impl_->geometries.at(geometry_id).kind;
}

GeometryClass RayScene::primitive_class(std::uint32_t geometry_id,
                                        std::uint32_t primitive_id) const {
  return impl_->geometries.at(geometry_id).classes.at(primitive_id);
}

}  // namespace skydome
