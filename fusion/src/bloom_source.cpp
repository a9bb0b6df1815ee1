#include "bloom_source.hpp"

#include <algorithm>
#include <string>

#include <opencv2/imgproc.hpp>

#include "skydome/core/error.hpp"

namespace skydome::fusion_internal {

OverexposedBlobs SurroundOverexposedBlobs(const SkyMask& colour, const SkyVotes& votes, int bloom_radius_px,
                                          int surround_px) {
  const std::size_t n = colour.reasons.size();
  if (colour.width_px < 0 || colour.height_px < 0 ||
      n != static_cast<std::size_t>(colour.width_px) * static_cast<std::size_t>(colour.height_px) ||
      votes.size() != n) {
    throw InputError("SurroundOverexposedBlobs: " + std::to_string(n) + " mask pixels, " +
                     std::to_string(votes.size()) + " votes for " +
                     std::to_string(colour.width_px) + " x " + std::to_string(colour.height_px));
  }
  if (bloom_radius_px < 0 || surround_px < 0) {
    throw InputError("SurroundOverexposedBlobs: bloom radius " + std::to_string(bloom_radius_px) +
                     ", surround width " + std::to_string(surround_px) + " (must be >= 0)");
  }
  OverexposedBlobs out;
  out.member.assign(n, -1);
  out.nearest.assign(n, -1);
  if (n == 0) return out;
  const int w = colour.width_px, h = colour.height_px;
  cv::Mat over(h, w, CV_8U), free_of_over(h, w, CV_8U);
  for (std::size_t i = 0; i < n; ++i) {
    const bool o = static_cast<MaskReason>(colour.reasons[i]) == MaskReason::kOverexposed;
    over.data[i] = o ? 1 : 0;
    free_of_over.data[i] = o ? 0 : 255;  // the distance transform's features are its zeros
  }
  cv::Mat component;
  const int count = cv::connectedComponents(over, component, 8, CV_32S) - 1;  // 0: background
  out.blobs.resize(static_cast<std::size_t>(std::max(count, 0)));
  if (count <= 0) return out;
  cv::Mat distance, voronoi;
  cv::distanceTransform(free_of_over, distance, voronoi, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  // Each overexposed pixel's own Voronoi label names its blob.
  std::vector<std::int32_t> blob_of_label(n + 1, -1);
  const auto* comp = component.ptr<std::int32_t>();
  const auto* vor = voronoi.ptr<std::int32_t>();
  const auto* dist = distance.ptr<float>();
  for (std::size_t i = 0; i < n; ++i) {
    if (comp[i] > 0) blob_of_label[static_cast<std::size_t>(vor[i])] = comp[i] - 1;
  }
  const float reach = static_cast<float>(bloom_radius_px + surround_px) + 1e-3f;
  for (std::size_t i = 0; i < n; ++i) {
    if (comp[i] > 0) {
      out.member[i] = out.nearest[i] = comp[i] - 1;
      ++out.blobs[static_cast<std::size_t>(comp[i] - 1)].pixels;
      continue;
    }
    if (!(dist[i] <= reach)) continue;
    const std::int32_t b = blob_of_label[static_cast<std::size_t>(vor[i])];
    if (b < 0) continue;
    out.nearest[i] = b;
    OverexposedBlob& blob = out.blobs[static_cast<std::size_t>(b)];
    if (static_cast<MaskReason>(colour.reasons[i]) == MaskReason::kBloom) {
      ++blob.ring;
      continue;
    }
    if (votes[i] < 0) continue;
    ++blob.counted;
    blob.sky += votes[i] == 1 ? 1 : 0;
    blob.colour_sky += IsSky(static_cast<MaskLabel>(colour.labels[i])) ? 1 : 0;
  }
  return out;
}

std::vector<std::uint8_t> SkySurroundedBlobs(const OverexposedBlobs& blobs, std::size_t min_counted,
                                             double min_coverage, double min_sky_share) {
  std::vector<std::uint8_t> sky_blob(blobs.blobs.size(), 0);
  for (std::size_t b = 0; b < blobs.blobs.size(); ++b) {
    const OverexposedBlob& blob = blobs.blobs[b];
    const auto counted = static_cast<double>(blob.counted);
    // Enough surround for a verdict: a blob inside a cluster of glints has its surround taken
    // by its neighbours' rings, and a ring on a facade the glare covers has little beyond it.
    const bool enough = blob.counted >= std::max<std::size_t>(min_counted, 1) &&
                        counted >= min_coverage * static_cast<double>(blob.ring);
    sky_blob[b] = enough && static_cast<double>(blob.sky) >= min_sky_share * counted ? 1 : 0;
  }
  return sky_blob;
}

std::vector<std::int32_t> BlobClusters(const SkyMask& colour, const OverexposedBlobs& blobs) {
  const std::size_t n = colour.reasons.size();
  std::vector<std::int32_t> cluster(blobs.blobs.size(), -1);
  if (n == 0 || blobs.member.size() != n) return cluster;
  cv::Mat glare(colour.height_px, colour.width_px, CV_8U);
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = static_cast<MaskReason>(colour.reasons[i]);
    glare.data[i] = r == MaskReason::kOverexposed || r == MaskReason::kBloom ? 1 : 0;
  }
  cv::Mat component;
  cv::connectedComponents(glare, component, 8, CV_32S);
  const auto* comp = component.ptr<std::int32_t>();
  for (std::size_t i = 0; i < n; ++i) {
    if (blobs.member[i] >= 0) cluster[static_cast<std::size_t>(blobs.member[i])] = comp[i];
  }
  return cluster;
}

std::vector<std::uint8_t> ColourSkySurroundedBlobs(const OverexposedBlobs& blobs, std::size_t min_counted,
                                                   double min_share, const std::vector<std::int32_t>& clusters) {
  const std::size_t need = std::max<std::size_t>(min_counted, 1);
  // A cluster's surround: its blobs' surrounds together.
  std::vector<OverexposedBlob> of_cluster;
  const bool by_cluster = clusters.size() == blobs.blobs.size();
  if (by_cluster) {
    std::int32_t most = -1;
    for (std::int32_t c : clusters) most = std::max(most, c);
    of_cluster.resize(static_cast<std::size_t>(most + 1));
    for (std::size_t b = 0; b < blobs.blobs.size(); ++b) {
      if (clusters[b] < 0) continue;
      OverexposedBlob& c = of_cluster[static_cast<std::size_t>(clusters[b])];
      c.counted += blobs.blobs[b].counted;
      c.colour_sky += blobs.blobs[b].colour_sky;
    }
  }
  std::vector<std::uint8_t> sky_blob(blobs.blobs.size(), 1);
  for (std::size_t b = 0; b < blobs.blobs.size(); ++b) {
    // A glint among glints has its surround taken by its neighbours' rings: its cluster judges it.
    const OverexposedBlob* judged = &blobs.blobs[b];
    if (judged->counted < need && by_cluster && clusters[b] >= 0) judged = &of_cluster[static_cast<std::size_t>(clusters[b])];
    // Refused only on evidence: without a surround under the open sky (a clip between modelled
    // roofs) the sun's explanation stands.
    if (judged->counted < need) continue;
    const auto counted = static_cast<double>(judged->counted);
    sky_blob[b] = static_cast<double>(judged->colour_sky) >= min_share * counted ? 1 : 0;
  }
  return sky_blob;
}

std::vector<std::uint8_t> SkySurroundedOverexposure(const OverexposedBlobs& blobs, std::size_t min_counted,
                                                    double min_coverage, double min_sky_share) {
  const std::vector<std::uint8_t> sky_blob = SkySurroundedBlobs(blobs, min_counted, min_coverage, min_sky_share);
  std::vector<std::uint8_t> out(blobs.member.size(), 0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = blobs.member[i] >= 0 && sky_blob[static_cast<std::size_t>(blobs.member[i])] != 0 ? 1 : 0;
  }
  return out;
}

}  // namespace skydome::fusion_internal
