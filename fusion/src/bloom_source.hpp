#pragma once
// Internal to geometry_fusion.cpp: the city-alone bloom rule's second source, clipped sky told
// apart from a glint per overexposed blob by what surrounds it (docs/geometry_masks.md, "City
// model alone: the ring's source per blob").
#include <cstddef>
#include <cstdint>
#include <vector>

#include "city_only_checks.hpp"

namespace skydome::fusion_internal {

/// One 8-connected component of the colour mask's overexposed pixels (MaskReason::kOverexposed)
/// and its surround: the pixels beyond the bloom (not overexposed, not bloom) within bloom radius
/// + surround width of it, nearer to it than to any other blob (L2 distance transform, 5 x 5
/// mask: within a few hundredths of a pixel), that the votes count (open sky).
struct OverexposedBlob {
  std::size_t pixels = 0;    ///< overexposed pixels in the blob
  std::size_t ring = 0;      ///< bloom pixels nearer to it than to any other blob
  std::size_t counted = 0;   ///< surround pixels
  std::size_t sky = 0;       ///< of them, voted sky: the colour's sky, or a failure plausibly sky
  std::size_t colour_sky = 0;  ///< of them, the colour's own sky (eq. 1 and 2 passed)
};

struct OverexposedBlobs {
  /// Per pixel, the blob of an overexposed pixel; -1 for the others.
  std::vector<std::int32_t> member;
  /// Per pixel, the blob it belongs to or, within bloom radius + surround width of one, the
  /// nearest blob; -1 elsewhere.
  std::vector<std::int32_t> nearest;
  std::vector<OverexposedBlob> blobs;
};

/// The blobs of `colour` and their surrounds, the votes of SkyVotes (-1 not counted). Throws
/// InputError on sizes that disagree or a negative radius or width.
OverexposedBlobs SurroundOverexposedBlobs(const SkyMask& colour, const SkyVotes& votes, int bloom_radius_px,
                                          int surround_px);

/// Per blob, 1 where its surround is sky: at least `min_counted` surround pixels and
/// `min_coverage` times its ring's pixels, at least `min_sky_share` of them voted sky.
std::vector<std::uint8_t> SkySurroundedBlobs(const OverexposedBlobs& blobs, std::size_t min_counted,
                                             double min_coverage, double min_sky_share);

/// Per blob, the 8-connected component of the overexposed and bloom pixels together that holds
/// it: blobs whose rings touch are one cluster (a wall's glints, the sun and the clip beside it).
std::vector<std::int32_t> BlobClusters(const SkyMask& colour, const OverexposedBlobs& blobs);

/// Per blob, 0 where at least `min_counted` surround pixels are counted and the colour's own sky
/// is under `min_share` of them, 1 otherwise (fewer counted: no evidence against the blob): the sun's glare (its disc, aureole, the clipped cloud around
/// it) lies in sky the colour takes somewhere beside it; the glints of a sunlit wall the model
/// lacks lie in that wall, which eq. 1 refuses all around them.
/// A blob with fewer counted pixels of its own is judged by its cluster's (`clusters`, from
/// BlobClusters; empty: by its own alone).
std::vector<std::uint8_t> ColourSkySurroundedBlobs(const OverexposedBlobs& blobs, std::size_t min_counted,
                                                   double min_share, const std::vector<std::int32_t>& clusters = {});

/// 1 on the overexposed pixels of the blobs whose surround is sky: at least `min_counted`
/// surround pixels and `min_coverage` times its ring's pixels, at least `min_sky_share` of them
/// voted sky. Clipped sky (a bright cloud, the deck) sits in sky; a glint on a wall the model
/// lacks sits in that wall.
std::vector<std::uint8_t> SkySurroundedOverexposure(const OverexposedBlobs& blobs, std::size_t min_counted,
                                                    double min_coverage, double min_sky_share);

}  // namespace skydome::fusion_internal
