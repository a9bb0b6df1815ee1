#include "city_only_checks.hpp"

#include <algorithm>
#include <cmath>

#include "pixel_colour.hpp"
#include "skydome/core/error.hpp"

namespace skydome::fusion_internal {

double MedianBrightness(const SkyMask& colour, const GeometryLabels& geometry, GeometryLabel label,
                        const LinearImage& radiance, const std::array<double, 3>& white_balance,
                        std::size_t min_pixels, bool censored) {
  std::vector<double> v;
  for (std::size_t i = 0; i < geometry.labels.size(); ++i) {
    if (static_cast<GeometryLabel>(geometry.labels[i]) != label) continue;
    const auto reason = static_cast<MaskReason>(colour.reasons[i]);
    if (reason == MaskReason::kBloom || (!censored && reason == MaskReason::kOverexposed)) continue;
    v.push_back(Brightest(Balanced(radiance, i, white_balance)));
  }
  if (v.empty() || v.size() < min_pixels) return std::nan("");
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

std::vector<std::uint8_t> NeighbourhoodHolds(const SkyVotes& votes, int width_px, int height_px, int radius_px,
                                             double min_share) {
  const auto w = static_cast<std::size_t>(width_px), h = static_cast<std::size_t>(height_px);
  if (width_px < 0 || height_px < 0 || votes.size() != w * h) {
    throw InputError("NeighbourhoodHolds: " + std::to_string(votes.size()) + " votes for " +
                     std::to_string(width_px) + " x " + std::to_string(height_px) + " pixels");
  }
  if (radius_px < 0) throw InputError("NeighbourhoodHolds: radius " + std::to_string(radius_px) + " < 0");
  // Summed-area tables of the counted and the sky votes, one row and column of zeros in front.
  const std::size_t sw = w + 1;
  std::vector<std::uint32_t> counted(sw * (h + 1), 0), sky(sw * (h + 1), 0);
  for (std::size_t y = 0; y < h; ++y) {
    for (std::size_t x = 0; x < w; ++x) {
      const std::int8_t v = votes[y * w + x];
      const std::size_t at = (y + 1) * sw + x + 1;
      counted[at] = counted[at - 1] + counted[at - sw] - counted[at - sw - 1] + (v >= 0 ? 1u : 0u);
      sky[at] = sky[at - 1] + sky[at - sw] - sky[at - sw - 1] + (v == 1 ? 1u : 0u);
    }
  }
  auto box = [&](const std::vector<std::uint32_t>& t, std::size_t x0, std::size_t y0, std::size_t x1,
                 std::size_t y1) { return t[y1 * sw + x1] - t[y0 * sw + x1] - t[y1 * sw + x0] + t[y0 * sw + x0]; };
  std::vector<std::uint8_t> holds(w * h, 0);
  const auto r = static_cast<std::size_t>(radius_px);
  for (std::size_t y = 0; y < h; ++y) {
    const std::size_t y0 = y > r ? y - r : 0, y1 = std::min(h, y + r + 1);
    for (std::size_t x = 0; x < w; ++x) {
      const std::size_t x0 = x > r ? x - r : 0, x1 = std::min(w, x + r + 1);
      const std::uint32_t n = box(counted, x0, y0, x1, y1);
      if (n == 0) continue;
      holds[y * w + x] = static_cast<double>(box(sky, x0, y0, x1, y1)) >= min_share * static_cast<double>(n) ? 1 : 0;
    }
  }
  return holds;
}

}  // namespace skydome::fusion_internal
