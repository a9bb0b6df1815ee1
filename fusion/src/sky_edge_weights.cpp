// Distances to the edge of an image's measured sky, and the weights they give (sky_edge_weights.hpp).
#include "skydome/fusion/sky_edge_weights.hpp"

#include <algorithm>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/segmentation/mask_labels.hpp"

namespace skydome {

std::vector<int> SkyEdgeDistancesPx(std::span<const std::uint8_t> labels, int width_px, int height_px) {
  if (width_px < 1 || height_px < 1 ||
      labels.size() != static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px)) {
    throw InputError("SkyEdgeDistancesPx: " + std::to_string(labels.size()) + " labels for " +
                     std::to_string(width_px) + " x " + std::to_string(height_px) + " pixels");
  }
  const int far = width_px + height_px;
  std::vector<int> d(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    d[i] = IsMeasuredSky(static_cast<MaskLabel>(labels[i])) ? far : 0;
  }
  // Two raster passes of the exact chessboard transform: each pixel takes 1 + the least of the
  // four neighbours already visited (forward: left, up-left, up, up-right; backward mirrored).
  const auto at = [&](int x, int y) -> int& { return d[static_cast<std::size_t>(y) * width_px + x]; };
  for (int y = 0; y < height_px; ++y) {
    for (int x = 0; x < width_px; ++x) {
      int& v = at(x, y);
      if (x > 0) v = std::min(v, at(x - 1, y) + 1);
      if (y > 0) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (x + dx >= 0 && x + dx < width_px) v = std::min(v, at(x + dx, y - 1) + 1);
        }
      }
    }
  }
  for (int y = height_px - 1; y >= 0; --y) {
    for (int x = width_px - 1; x >= 0; --x) {
      int& v = at(x, y);
      if (x + 1 < width_px) v = std::min(v, at(x + 1, y) + 1);
      if (y + 1 < height_px) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (x + dx >= 0 && x + dx < width_px) v = std::min(v, at(x + dx, y + 1) + 1);
        }
      }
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
