#pragma once
// Internal to geometry_labels.cpp: coarse-to-fine casting of an image's sub-pixel rays. Every
// step-th pixel in x and y is cast first; a block of step x step pixels between four such
// corners is cast at full resolution only where its corners disagree (a label boundary runs
// through it), otherwise its pixels take the hits of their nearest corner. docs/performance.md
// says what it saves and what it costs: an object narrower than the step that falls between
// four agreeing corners (a post, a cable) is not seen.
#include <cstddef>
#include <span>

#include "skydome/lidar/ray_caster.hpp"

namespace skydome::fusion_internal {

struct CoarseToFineCount {
  std::size_t cast = 0;    ///< rays given to the caster
  std::size_t copied = 0;  ///< rays whose hit was copied from a coarse corner instead
};

/// Fills `hits` for `rays`: `rays_per_pixel` consecutive sub-rays per cast pixel, pixel k at
/// row-major index `pixels[k]` of a width_px x height_px image (ascending). step_px 1 casts all.
/// The result depends on the rays and the scene alone (not on the thread count).
CoarseToFineCount CastCoarseToFine(const RayCaster& caster, std::span<const Ray> rays,
                                   std::span<const std::size_t> pixels, int width_px, int height_px,
                                   std::size_t rays_per_pixel, int step_px, std::span<Hit> hits);

}  // namespace skydome::fusion_internal
