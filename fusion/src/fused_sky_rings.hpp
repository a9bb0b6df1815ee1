#pragma once
// Internal to geometry_fusion.cpp: where there is lidar, the bloom ring of a clipped blob that the
// fused sky surrounds (docs/geometry_masks.md, "The ring of clipped sky in the unknown, session
// 16"). The city-alone rule's per-blob test ("The ring's source per blob") asked of the fused
// mask: clipped cloud or the sun's glare sits in sky, a glint sits in its wall. The growth cannot
// take such a ring where the geometry says unknown: its values climb toward the clip faster than
// the growth's steps allow.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "skydome/core/linear_image.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome::fusion_internal {

struct SkyRingOptions {
  int bloom_radius_px = 16;       ///< the colour mask's bloom radius
  int surround_px = 16;           ///< the surround's width beyond the bloom radius
  std::size_t min_counted = 16;   ///< surround pixels needed for a verdict
  double min_coverage = 0.1;      ///< ... and at least this share of the blob's ring pixels
  double min_sky_share = 0.85;    ///< share of the surround the fused mask calls sky
  const LinearImage* radiance = nullptr;  ///< with max_step > 0: the steps through the ring
  double max_step = 0.0;          ///< brightest-channel step bar through the ring (0: none)
};

/// 1 on the candidates (1 in `candidates`: bloom pixels the fusion left that may be taken) that
/// lie in the ring of an overexposed blob (SurroundOverexposedBlobs) whose surround `fused` calls
/// sky for at least `min_sky_share` of its counted pixels (those the geometry leaves to the
/// colour: open sky, unknown, foliage), and that are 4-connected through such candidates to the
/// fused sky or to the blob itself (each step at most `max_step` of the larger brightest channel
/// where `radiance` is given and `max_step` > 0); 0 elsewhere. Throws InputError if the sizes differ.
std::vector<std::uint8_t> FusedSkyRings(const SkyMask& colour, const SkyMask& fused, const GeometryLabels& geometry,
                                        const std::vector<std::uint8_t>& candidates, const SkyRingOptions& options);

}  // namespace skydome::fusion_internal
