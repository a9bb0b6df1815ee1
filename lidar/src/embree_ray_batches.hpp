#pragma once
// One block of rays through Embree, in each of the caster's modes (packets of 16 or 8, a 1M
// stream, single rays). Rays arrive already validated and shifted to the scene's local origin.
#include <cstdint>
#include <span>

#include "embree_scene.hpp"
#include "skydome/lidar/ray_caster.hpp"

namespace skydome {

/// A ray in the scene's float frame. `active` false: empty interval, reported as a miss.
struct LocalRay {
  float org[3];
  float dir[3];  // unit
  float t_near;
  float t_far;
  bool active;
};

/// Reads one Embree hit back into a Hit (class lookup, unit normal in the documented convention).
Hit MakeHit(const RayScene::Impl& scene, const LocalRay& ray, float t, std::uint32_t geom_id,
            std::uint32_t prim_id, float ng_x, float ng_y, float ng_z);

void IntersectBatch(const RayScene::Impl& scene, RayCastMode mode, bool coherent,
                    std::span<const LocalRay> rays, std::span<Hit> hits);

void OccludedBatch(const RayScene::Impl& scene, RayCastMode mode, bool coherent,
                   std::span<const LocalRay> rays, std::span<std::uint8_t> occluded);

}  // namespace skydome
