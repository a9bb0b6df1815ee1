#pragma once
// A batched, multithreaded ray caster over a committed RayScene. Rays are split into fixed-size
// blocks run as TBB tasks; every result is written at its ray's index and depends on that ray
// alone, so the output is the same, bit for bit, whatever the thread count or the scheduling.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "skydome/lidar/geometry_class.hpp"
#include "skydome/lidar/ray_scene.hpp"

namespace skydome {

/// One ray. The direction need not be unit (it is normalised here); t_near and t_far are metres
/// along it. t_near must be >= 0; t_near > t_far is an empty interval (a miss).
struct Ray {
  Eigen::Vector3d origin_enu = Eigen::Vector3d::Zero();
  Eigen::Vector3f direction = Eigen::Vector3f::UnitZ();
  float t_near = 0.0f;
  float t_far = std::numeric_limits<float>::infinity();
};

struct Hit {
  static constexpr std::uint32_t kNoId = 0xFFFFFFFFu;
  /// Metres from the ray origin along the unit direction; +inf when nothing is hit.
  float distance_m = std::numeric_limits<float>::infinity();
  std::uint32_t geometry_id = kNoId;   ///< as returned by RayScene::Add*
  std::uint32_t primitive_id = kNoId;  ///< triangle or point index within that geometry
  GeometryClass cls = GeometryClass::kUnknown;
  /// Unit geometric normal, ENU: a triangle's (v1-v0)x(v2-v0) (right-hand rule, whichever side
  /// the ray came from); an oriented disc's normal as given; a view-facing disc's -direction.
  /// Zero when nothing is hit.
  Eigen::Vector3f normal_enu = Eigen::Vector3f::Zero();

  bool hit() const { return geometry_id != kNoId; }
};

/// How rays are handed to Embree.
enum class RayCastMode : std::uint8_t {
  kPacket16,   ///< rtcIntersect16 / rtcOccluded16
  kPacket8,    ///< rtcIntersect8 / rtcOccluded8
  kStream,     ///< rtcIntersect1M / rtcOccluded1M over the whole block
  kSingleRay,  ///< an rtcIntersect1 / rtcOccluded1 loop (the reference for comparisons)
};

struct RayCasterOptions {
  /// Default kPacket16: the fastest on coherent primary rays here (docs/ray_casting.md).
  RayCastMode mode = RayCastMode::kPacket16;
  /// Rays per TBB task. Fixed, so the split never depends on the thread count. Default 1024.
  std::size_t block_size = 1024;
  /// Threads (a tbb::task_arena); 0 (default) = TBB's default (all cores).
  int threads = 0;
  /// RTC_INTERSECT_CONTEXT_FLAG_COHERENT: set for batches of neighbouring rays (a camera's pixels
  /// in order). Default on. It changes speed only, never results.
  bool coherent = true;

  /// Throws InputError naming the field when a value is out of range.
  void Check() const;
};

class RayCaster {
 public:
  /// The scene must be committed (else ProcessingError) and stay alive while the caster is used;
  /// moving the RayScene object is fine.
  explicit RayCaster(const RayScene& scene, RayCasterOptions options = {});

  /// Closest hit per ray. `hits.size()` must equal `rays.size()` (else std::invalid_argument).
  /// Throws InputError naming the lowest bad ray index on a non-finite origin or direction, a
  /// zero direction, a NaN or negative t_near, or a NaN t_far.
  void Intersect(std::span<const Ray> rays, std::span<Hit> hits) const;

  /// 1 where something lies within [t_near, t_far] along the ray, else 0. Same rules as Intersect.
  void Occluded(std::span<const Ray> rays, std::span<std::uint8_t> occluded) const;

  const RayCasterOptions& options() const { return options_; }

 private:
  const RayScene::Impl* scene_;  // the pimpl: stable when the RayScene object is moved
  RayCasterOptions options_;
};

}  // namespace skydome
