#include "sky_speckles.hpp"

#include "skydome/core/error.hpp"

namespace skydome::fusion_internal {

std::vector<std::uint8_t> SkySpeckles(const SkyMask& fused, const std::vector<std::uint8_t>& candidates,
                                      std::size_t max_pixels) {
  const std::size_t n = fused.labels.size();
  if (candidates.size() != n) throw InputError("SkySpeckles: the candidates have another size than the mask");
  const int w = fused.width_px, h = fused.height_px;
  std::vector<std::uint8_t> out(n, 0), seen(n, 0);
  std::vector<std::size_t> component, stack;
  for (std::size_t start = 0; start < n; ++start) {
    if (candidates[start] == 0 || seen[start] != 0) continue;
    // The whole component, and whether anything but sky touches it.
    component.clear();
    stack.assign(1, start);
    seen[start] = 1;
    bool enclosed = true;
    while (!stack.empty()) {
      const std::size_t p = stack.back();
      stack.pop_back();
      component.push_back(p);
      const int x = static_cast<int>(p % static_cast<std::size_t>(w)), y = static_cast<int>(p / static_cast<std::size_t>(w));
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const int qx = x + dx, qy = y + dy;
          if (qx < 0 || qy < 0 || qx >= w || qy >= h) {
            enclosed = false;
            continue;
          }
          const std::size_t q = static_cast<std::size_t>(qy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(qx);
          if (candidates[q] != 0) {
            if (seen[q] == 0) {
              seen[q] = 1;
              stack.push_back(q);
            }
          } else if (!IsSky(static_cast<MaskLabel>(fused.labels[q]))) {
            enclosed = false;
          }
        }
      }
    }
    if (!enclosed || component.size() > max_pixels) continue;
    for (const std::size_t p : component) out[p] = 1;
  }
  return out;
}

}  // namespace skydome::fusion_internal
