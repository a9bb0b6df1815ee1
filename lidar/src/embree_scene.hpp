#pragma once
// The Embree side of RayScene (private to lidar/src): the device with its error sink, the scene,
// and the host-side tables the ray caster reads back (per-primitive classes, geometry kinds).
#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "skydome/lidar/ray_scene.hpp"

namespace skydome {

/// Collects Embree's error callback messages. Embree may call back from any thread and must not
/// be unwound through, so the callback only records; ThrowIfError() throws on the caller's side.
class EmbreeErrorSink {
 public:
  static void Callback(void* user, RTCError code, const char* message);
  /// Throws ProcessingError("Embree error during <what>: <message>") if anything was recorded.
  void ThrowIfError(const char* what);

 private:
  std::mutex mutex_;
  std::string first_message_;
  bool failed_ = false;
};

/// An Embree device whose errors go to `sink`. Throws ProcessingError if Embree cannot start.
RTCDevice NewEmbreeDevice(EmbreeErrorSink& sink);

struct SceneGeometryRecord {
  SceneGeometryKind kind = SceneGeometryKind::kTriangles;
  std::vector<GeometryClass> classes;  ///< one per primitive
};

struct RayScene::Impl {
  RaySceneOptions options;
  mutable EmbreeErrorSink errors;  // casting is const but may record Embree errors
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  bool committed = false;
  std::optional<Eigen::Vector3d> local_origin_enu;
  Eigen::AlignedBox3d bounds_enu;  // default-constructed AlignedBox is empty
  RaySceneStats stats;
  std::vector<SceneGeometryRecord> geometries;

  ~Impl();
};

}  // namespace skydome
