#pragma once
// Internal to geometry_labels.cpp: coarse-to-fine casting of an image's sub-pixel rays. Every
// step-th pixel in x and y is cast first; a block of step x step pixels between four such
// corners is cast at full resolution only where its corners disagree (a label boundary runs
// through it), otherwise its pixels take the hits of their nearest corner. docs/performance.md
// says what it saves and what it costs: an object narrower than the step that falls between
// four agreeing corners (a post, a cable) is not seen.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <functional>
#include <span>

#include "skydome/lidar/ray_caster.hpp"

namespace skydome::fusion_internal {

/// What the labels read of a sub-ray's Hit: less than half its size, since an image holds one
/// per sub-ray of every cast pixel.
struct SubRayHit {
  float distance_m = std::numeric_limits<float>::infinity();
  std::uint32_t geometry_id = Hit::kNoId;
  GeometryClass cls = GeometryClass::kUnknown;

  SubRayHit() = default;
  explicit SubRayHit(const Hit& h) : distance_m(h.distance_m), geometry_id(h.geometry_id), cls(h.cls) {}
  bool hit() const { return geometry_id != Hit::kNoId; }
};

struct CoarseToFineCount {
  std::size_t cast = 0;    ///< rays given to the caster
  std::size_t copied = 0;  ///< rays whose hit was copied from a coarse corner instead
};

/// Writes the rays_per_pixel sub-rays of each cast pixel k of `ks` (indices into `pixels`),
/// consecutively, into `rays` (ks.size() x rays_per_pixel). Rays are made only when cast: making
/// them (the lens model's undistortion) costs about what casting them does.
using SubRayMaker = std::function<void(std::span<const std::size_t> ks, std::span<Ray> rays)>;

/// Receives the rays_per_pixel sub-ray hits of cast pixel k, once for every k: cast, or copied
/// from a coarse corner. In no set order, so that only the coarse corners' hits are ever held.
using SubHitSink = std::function<void(std::size_t k, std::span<const SubRayHit> hits)>;

/// Gives `sink` the hits of each cast pixel: pixel k lies at row-major index `pixels[k]` of a
/// width_px x height_px image (ascending). step_px 1 casts all. The rays are made and cast in
/// chunks (bounded memory); the hits depend on the rays and the scene alone (not on the thread
/// count).
CoarseToFineCount CastCoarseToFine(const RayCaster& caster, const SubRayMaker& make_rays,
                                   std::span<const std::size_t> pixels, int width_px, int height_px,
                                   std::size_t rays_per_pixel, int step_px, const SubHitSink& sink);

/// Gives `sink` the hits of the cast pixels `ks` alone (indices k, ascending), rays_per_pixel
/// sub-rays each, made and cast in the same chunks; returns the rays cast. The edge rays'
/// second pass (geometry_edge_rays.hpp).
std::size_t CastPixels(const RayCaster& caster, const SubRayMaker& make_rays, std::span<const std::size_t> ks,
                       std::size_t rays_per_pixel, const SubHitSink& sink);

}  // namespace skydome::fusion_internal
