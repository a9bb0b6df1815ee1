#include "sky_speckles.hpp"

#include <opencv2/imgproc.hpp>

#include "skydome/core/error.hpp"

namespace skydome::fusion_internal {

std::vector<std::uint8_t> SkySpeckles(const SkyMask& fused, const std::vector<std::uint8_t>& candidates,
                                      std::size_t max_pixels) {
  const std::size_t n = fused.labels.size();
  if (candidates.size() != n) throw InputError("SkySpeckles: the candidates have another size than the mask");
  std::vector<std::uint8_t> out(n, 0);
  if (n == 0) return out;
  const int w = fused.width_px, h = fused.height_px;
  cv::Mat candidate(h, w, CV_8U);
  for (std::size_t i = 0; i < n; ++i) candidate.data[i] = candidates[i] != 0 ? 1 : 0;
  cv::Mat component, stats, centroids;
  const int count = cv::connectedComponentsWithStats(candidate, component, stats, centroids, 8, CV_32S);
  const auto* label = component.ptr<std::int32_t>();
  // A component is a speckle when it is small and everything around it is sky inside the image.
  std::vector<std::uint8_t> speckle(static_cast<std::size_t>(count), 0);
  for (int c = 1; c < count; ++c) speckle[c] = static_cast<std::size_t>(stats.at<int>(c, cv::CC_STAT_AREA)) <= max_pixels;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::int32_t c = label[static_cast<std::size_t>(y) * w + x];
      if (c == 0 || speckle[c] == 0) continue;
      for (int dy = -1; dy <= 1 && speckle[c] != 0; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int qx = x + dx, qy = y + dy;
          if (qx < 0 || qy < 0 || qx >= w || qy >= h) {
            speckle[c] = 0;
            break;
          }
          const std::size_t q = static_cast<std::size_t>(qy) * w + qx;
          if (label[q] == 0 && !IsSky(static_cast<MaskLabel>(fused.labels[q]))) {
            speckle[c] = 0;
            break;
          }
        }
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) out[i] = label[i] != 0 && speckle[label[i]] != 0 ? 1 : 0;
  return out;
}

}  // namespace skydome::fusion_internal
