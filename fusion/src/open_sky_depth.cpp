// How deep inside the geometry's open sky each pixel lies (open_sky_depth.hpp).
#include "open_sky_depth.hpp"

#include <limits>
#include <string>

#include <opencv2/imgproc.hpp>

#include "skydome/core/error.hpp"

namespace skydome::fusion_internal {

std::vector<int> OpenSkyDepthPx(const GeometryLabels& geometry) {
  const int w = geometry.width_px;
  const int h = geometry.height_px;
  if (w < 1 || h < 1 || geometry.labels.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {
    throw InputError("OpenSkyDepthPx: " + std::to_string(geometry.labels.size()) + " labels for " +
                     std::to_string(w) + " x " + std::to_string(h) + " pixels");
  }
  // OpenCV's distance to the nearest zero pixel (DIST_C with a 3x3 mask: the exact chessboard
  // distance); it never counts the image's border as zero.
  cv::Mat open(h, w, CV_8U);
  bool edge = false;
  for (std::size_t i = 0; i < geometry.labels.size(); ++i) {
    open.data[i] = static_cast<GeometryLabel>(geometry.labels[i]) == GeometryLabel::kOpenSky ? 1 : 0;
    edge = edge || open.data[i] == 0;
  }
  if (!edge) return std::vector<int>(geometry.labels.size(), std::numeric_limits<int>::max());
  cv::Mat distance;
  cv::distanceTransform(open, distance, cv::DIST_C, 3, CV_32F);
  std::vector<int> depth(geometry.labels.size());
  for (int y = 0; y < h; ++y) {
    const float* row = distance.ptr<float>(y);
    for (int x = 0; x < w; ++x) depth[static_cast<std::size_t>(y) * w + x] = static_cast<int>(row[x]);
  }
  return depth;
}

}  // namespace skydome::fusion_internal
