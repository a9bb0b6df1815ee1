#include "fused_sky_rings.hpp"

#include <string>

#include "bloom_source.hpp"
#include "sky_growth.hpp"
#include "skydome/core/error.hpp"

namespace skydome::fusion_internal {

std::vector<std::uint8_t> FusedSkyRings(const SkyMask& colour, const SkyMask& fused, const GeometryLabels& geometry,
                                        const std::vector<std::uint8_t>& candidates, const SkyRingOptions& options) {
  const std::size_t n = colour.labels.size();
  if (fused.labels.size() != n || geometry.labels.size() != n || candidates.size() != n ||
      colour.reasons.size() != n) {
    throw InputError("FusedSkyRings: " + std::to_string(n) + " colour pixels, " +
                     std::to_string(fused.labels.size()) + " fused, " + std::to_string(geometry.labels.size()) +
                     " geometry, " + std::to_string(candidates.size()) + " candidates");
  }
  // The votes: what the fusion made of each pixel beyond the blobs' rings, where the geometry lets
  // the colour decide (open sky, unknown, foliage). A solid the geometry knows says nothing: a
  // clipped cloud low over a roofline has the roof in its surround, and a glint on a wall the
  // geometry knows has its ring under that wall, which the rule does not take. Refused sky in the
  // unknown, or a lit wall above a scanned top, says "not sky".
  SkyVotes votes(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto g = static_cast<GeometryLabel>(geometry.labels[i]);
    if (static_cast<MaskReason>(colour.reasons[i]) == MaskReason::kNoRay || g == GeometryLabel::kNotCast ||
        IsSolid(g)) {
      continue;
    }
    votes[i] = IsSky(static_cast<MaskLabel>(fused.labels[i])) ? 1 : 0;
  }
  const OverexposedBlobs blobs = SurroundOverexposedBlobs(colour, votes, options.bloom_radius_px, options.surround_px);
  const std::vector<std::uint8_t> sky_blob =
      SkySurroundedBlobs(blobs, options.min_counted, options.min_coverage, options.min_sky_share);
  // Taken through the ring from the sky beyond it or from the clip itself (sky, but never
  // measured): a candidate cut off from both by pixels the rule may not take is not.
  std::vector<GrowthRole> roles(n, GrowthRole::kNone);
  for (std::size_t i = 0; i < n; ++i) {
    const bool sky_clip = blobs.member[i] >= 0 && sky_blob[static_cast<std::size_t>(blobs.member[i])] != 0;
    if (IsSky(static_cast<MaskLabel>(fused.labels[i])) || sky_clip) {
      roles[i] = GrowthRole::kSeed;
      continue;
    }
    const std::int32_t b = blobs.nearest[i];
    const bool ring = static_cast<MaskReason>(colour.reasons[i]) == MaskReason::kBloom && b >= 0 &&
                      sky_blob[static_cast<std::size_t>(b)] != 0;
    if (ring && candidates[i] != 0) roles[i] = GrowthRole::kCandidate;
  }
  return GrowFromSeeds(roles, colour.width_px, colour.height_px, options.radiance, options.max_step);
}

}  // namespace skydome::fusion_internal
