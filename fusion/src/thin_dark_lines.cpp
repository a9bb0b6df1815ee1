#include "thin_dark_lines.hpp"

#include <algorithm>
#include <string>

#include "pixel_colour.hpp"
#include "skydome/core/error.hpp"

namespace skydome::fusion_internal {

std::vector<std::uint8_t> ThinDarkLines(const LinearImage& radiance, int width_px, int height_px,
                                        const std::array<double, 3>& white_balance,
                                        const ThinDarkLineOptions& options) {
  const std::size_t n = static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px);
  if (width_px < 0 || height_px < 0 || radiance.rgb.size() != 3 * n) {
    throw InputError("ThinDarkLines: radiance of " + std::to_string(radiance.rgb.size() / 3) + " pixels for " +
                     std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  std::vector<float> bright(n);
  for (std::size_t i = 0; i < n; ++i) bright[i] = static_cast<float>(Brightest(Balanced(radiance, i, white_balance)));
  const int w = std::max(1, options.max_half_width_px);
  const float keep = static_cast<float>(1.0 - options.min_contrast);
  // Across the line: a horizontal line is found along the vertical, and so on.
  constexpr int kDirections[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  std::vector<std::uint8_t> line(n, 0);
  for (int y = 0; y < height_px; ++y) {
    for (int x = 0; x < width_px; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width_px + x;
      for (const auto& d : kDirections) {
        const int x0 = x - w * d[0], x1 = x + w * d[0], y0 = y - w * d[1], y1 = y + w * d[1];
        if (std::min(x0, x1) < 0 || std::max(x0, x1) >= width_px || std::min(y0, y1) < 0 ||
            std::max(y0, y1) >= height_px) {
          continue;
        }
        float before = 0.0f, after = 0.0f;
        for (int k = 1; k <= w; ++k) {
          before = std::max(before, bright[static_cast<std::size_t>(y - k * d[1]) * width_px + (x - k * d[0])]);
          after = std::max(after, bright[static_cast<std::size_t>(y + k * d[1]) * width_px + (x + k * d[0])]);
        }
        if (bright[i] < keep * std::min(before, after)) {
          line[i] = 1;
          break;
        }
      }
    }
  }
  return line;
}

}  // namespace skydome::fusion_internal
