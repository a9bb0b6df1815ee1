// Distances to the edge of an image's measured sky, and the weights they give (sky_edge_weights.hpp).
#include "skydome/fusion/sky_edge_weights.hpp"

#include <algorithm>
#include <string>

#include <opencv2/imgproc.hpp>

#include "skydome/core/error.hpp"
#include "skydome/segmentation/mask_labels.hpp"

namespace skydome {

std::vector<int> SkyEdgeDistancesPx(std::span<const std::uint8_t> labels, int width_px, int height_px) {
  if (width_px < 1 || height_px < 1 ||
      labels.size() != static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px)) {
    throw InputError("SkyEdgeDistancesPx: " + std::to_string(labels.size()) + " labels for " +
                     std::to_string(width_px) + " x " + std::to_string(height_px) + " pixels");
  }
  // OpenCV's distance to the nearest zero pixel; with DIST_C and a 3x3 mask it is the exact
  // chessboard distance. With no zero pixel it returns a large value: clamped to width + height.
  cv::Mat sky(height_px, width_px, CV_8U);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    sky.data[i] = IsMeasuredSky(static_cast<MaskLabel>(labels[i])) ? 1 : 0;
  }
  cv::Mat distance;
  cv::distanceTransform(sky, distance, cv::DIST_C, 3, CV_32F);
  const float far = static_cast<float>(width_px + height_px);
  std::vector<int> d(labels.size());
  for (int y = 0; y < height_px; ++y) {
    const float* row = distance.ptr<float>(y);
    for (int x = 0; x < width_px; ++x) {
      d[static_cast<std::size_t>(y) * width_px + x] = static_cast<int>(std::min(row[x], far));
    }
  }
  return d;
}

std::vector<float> SkyEdgeWeights(std::span<const std::uint8_t> labels, int width_px, int height_px,
                                  int ramp_px) {
  if (ramp_px < 0) throw InputError("SkyEdgeWeights: ramp " + std::to_string(ramp_px) + " px must be >= 0");
  const std::vector<int> d = SkyEdgeDistancesPx(labels, width_px, height_px);
  std::vector<float> w(d.size());
  const float steps = static_cast<float>(ramp_px + 1);
  for (std::size_t i = 0; i < d.size(); ++i) {
    w[i] = d[i] == 0 ? 0.0f : d[i] > ramp_px ? 1.0f : static_cast<float>(d[i]) / steps;
  }
  return w;
}

}  // namespace skydome
