#include "skydome/lidar/ray_caster.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "embree_ray_batches.hpp"
#include "embree_scene.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_scene.hpp"

namespace skydome {

namespace {

constexpr std::size_t kNoBadRay = static_cast<std::size_t>(-1);

// Shifts a ray into the scene's float frame (difference in double, one rounding) and normalises
// its direction in double. False when the ray is unusable.
bool ToLocalRay(const Ray& ray, const Eigen::Vector3d& origin_enu, LocalRay& out) {
  if (!ray.origin_enu.allFinite() || !ray.direction.allFinite()) return false;
  if (std::isnan(ray.t_near) || std::isnan(ray.t_far) || !(ray.t_near >= 0.0f)) return false;
  if (std::isinf(ray.t_near)) return false;
  const Eigen::Vector3d d = ray.direction.cast<double>();
  const double length = d.norm();
  if (!(length > 0.0)) return false;
  const Eigen::Vector3f unit = (d / length).cast<float>();
  const Eigen::Vector3f o = (ray.origin_enu - origin_enu).cast<float>();
  for (int k = 0; k < 3; ++k) {
    out.org[k] = o[k];
    out.dir[k] = unit[k];
  }
  out.t_near = ray.t_near;
  out.t_far = ray.t_far;
  out.active = ray.t_near <= ray.t_far;
  return true;
}

// Converts a block; returns the index (within the block) of the first bad ray, or kNoBadRay.
std::size_t PrepareBlock(std::span<const Ray> rays, const Eigen::Vector3d& origin_enu,
                         std::vector<LocalRay>& local) {
  local.resize(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (!ToLocalRay(rays[i], origin_enu, local[i])) return i;
  }
  return kNoBadRay;
}

// Runs `block_fn(begin, end)` over fixed blocks of `block_size`; each block returns its first bad
// ray index (absolute) or kNoBadRay. The lowest bad index over all blocks is returned, so the
// error reported never depends on which thread got there first.
template <typename BlockFn>
std::size_t RunBlocks(std::size_t n, std::size_t block_size, int threads, BlockFn&& block_fn) {
  const std::size_t n_blocks = (n + block_size - 1) / block_size;
  std::vector<std::size_t> first_bad(n_blocks, kNoBadRay);
  auto run = [&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n_blocks, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t b = range.begin(); b != range.end(); ++b) {
            const std::size_t begin = b * block_size;
            first_bad[b] = block_fn(begin, std::min(n, begin + block_size));
          }
        },
        tbb::simple_partitioner());
  };
  if (threads > 0) {
    tbb::task_arena arena(threads);
    arena.execute(run);
  } else {
    run();
  }
  for (std::size_t bad : first_bad) {
    if (bad != kNoBadRay) return bad;
  }
  return kNoBadRay;
}

std::string BadRayMessage(std::span<const Ray> rays, std::size_t index) {
  const Ray& r = rays[index];
  return "ray " + std::to_string(index) +
         ": needs a finite origin, a finite non-zero direction, 0 <= t_near (finite) and a "
         "non-NaN t_far (origin " +
         std::to_string(r.origin_enu.x()) + ", " + std::to_string(r.origin_enu.y()) + ", " +
         std::to_string(r.origin_enu.z()) + "; t_near " + std::to_string(r.t_near) + ", t_far " +
         std::to_string(r.t_far) + ")";
}

}  // namespace

void RayCasterOptions::Check() const {
  if (block_size == 0) throw InputError("RayCasterOptions.block_size must be > 0");
  if (threads < 0) {
    throw InputError("RayCasterOptions.threads must be >= 0, got " + std::to_string(threads));
  }
}

RayCaster::RayCaster(const RayScene& scene, RayCasterOptions options)
    : scene_(&scene.impl()), options_(options) {
  options_.Check();
  if (!scene.committed()) throw ProcessingError("RayCaster: the scene is not committed");
}

namespace {

template <typename Out, typename CastFn>
void Cast(const RayScene::Impl& impl, const RayCasterOptions& options, std::span<const Ray> rays,
          std::span<Out> out, const char* what, CastFn&& cast) {
  if (out.size() != rays.size()) {
    throw std::invalid_argument(std::string("RayCaster::") + what + ": " +
                                std::to_string(out.size()) + " outputs for " +
                                std::to_string(rays.size()) + " rays");
  }
  const Eigen::Vector3d origin = impl.local_origin_enu.value_or(Eigen::Vector3d::Zero());
  const std::size_t bad = RunBlocks(
      rays.size(), options.block_size, options.threads, [&](std::size_t begin, std::size_t end) {
        thread_local std::vector<LocalRay> local;
        const std::size_t bad_in_block =
            PrepareBlock(rays.subspan(begin, end - begin), origin, local);
        if (bad_in_block != kNoBadRay) return begin + bad_in_block;
        cast(impl, std::span<const LocalRay>(local), out.subspan(begin, end - begin));
        return kNoBadRay;
      });
  impl.errors.ThrowIfError(what);
  if (bad != kNoBadRay)
    throw InputError(std::string("RayCaster::") + what + ": " + BadRayMessage(rays, bad));
}

}  // namespace

void RayCaster::Intersect(std::span<const Ray> rays, std::span<Hit> hits) const {
  const RayCastMode mode = options_.mode;
  const bool coherent = options_.coherent;
  Cast(*scene_, options_, rays, hits, "Intersect",
       [&](const RayScene::Impl& impl, std::span<const LocalRay> local, std::span<Hit> out) {
         IntersectBatch(impl, mode, coherent, local, out);
       });
}

void RayCaster::Occluded(std::span<const Ray> rays, std::span<std::uint8_t> occluded) const {
  const RayCastMode mode = options_.mode;
  const bool coherent = options_.coherent;
  Cast(*scene_, options_, rays, occluded, "Occluded",
       [&](const RayScene::Impl& impl, std::span<const LocalRay> local,
           std::span<std::uint8_t> out) { OccludedBatch(impl, mode, coherent, local, out); });
}

}  // namespace skydome
