#include "fused_sky_rings.hpp"

#include <string>

#include "bloom_source.hpp"
#include "sky_growth.hpp"
#include "skydome/core/error.hpp"

namespace skydome::fusion_internal {

std::vector<std::uint8_t> FusedSkyRings(const SkyMask& colour, const SkyMask& fused,
                                        const std::vector<std::uint8_t>& candidates, const SkyRingOptions& options) {
  const std::size_t n = colour.labels.size();
  if (fused.labels.size() != n || candidates.size() != n || colour.reasons.size() != n) {
    throw InputError("FusedSkyRings: " + std::to_string(n) + " colour pixels, " +
                     std::to_string(fused.labels.size()) + " fused, " + std::to_string(candidates.size()) +
                     " candidates");
  }
  // The votes: what the fusion made of each pixel beyond the blobs' rings. A pixel outside the
  // image circle says nothing; a wall, the ground or refused sky all say "not sky".
  SkyVotes votes(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (static_cast<MaskReason>(colour.reasons[i]) == MaskReason::kNoRay) continue;
    votes[i] = IsSky(static_cast<MaskLabel>(fused.labels[i])) ? 1 : 0;
  }
  const OverexposedBlobs blobs = SurroundOverexposedBlobs(colour, votes, options.bloom_radius_px, options.surround_px);
  const std::vector<std::uint8_t> sky_blob =
      SkySurroundedBlobs(blobs, options.min_counted, options.min_coverage, options.min_sky_share);
  // Taken only through the ring from the sky beyond it: a candidate cut off from the sky by a
  // wall's edge inside the ring is that wall's.
  std::vector<GrowthRole> roles(n, GrowthRole::kNone);
  for (std::size_t i = 0; i < n; ++i) {
    if (IsSky(static_cast<MaskLabel>(fused.labels[i]))) {
      roles[i] = GrowthRole::kSeed;
      continue;
    }
    const std::int32_t b = blobs.nearest[i];
    const bool ring = static_cast<MaskReason>(colour.reasons[i]) == MaskReason::kBloom && b >= 0 &&
                      sky_blob[static_cast<std::size_t>(b)] != 0;
    if (ring && candidates[i] != 0) roles[i] = GrowthRole::kCandidate;
  }
  return GrowFromSeeds(roles, colour.width_px, colour.height_px, /*radiance=*/nullptr, /*max_step=*/0.0);
}

}  // namespace skydome::fusion_internal
