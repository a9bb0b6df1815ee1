// The all-miss pixels' label rules over an image (geometry_miss_rules.hpp).
#include "geometry_miss_rules.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace skydome::fusion_internal {
namespace {

// As for the casting's corners (geometry_coarse_to_fine.cpp): one wall seen across a block
// changes its distance smoothly, a step in depth does not.
constexpr float kDistanceRatio = 1.25f;

bool Agree(const MissVerdict& a, const MissVerdict& b) {
  if (a.kind != b.kind) return false;
  if (a.kind != MissVerdict::kBlocked) return true;
  const float lo = std::min(a.blocked_m, b.blocked_m), hi = std::max(a.blocked_m, b.blocked_m);
  return hi <= lo * kDistanceRatio;
}

// Each verdict is written to its own slot: any thread count gives the same out.
void DecideEach(std::span<const std::size_t> ms, const MissDecider& decide, std::span<MissVerdict> out) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ms.size(), 256), [&](const auto& range) {
    for (std::size_t q = range.begin(); q != range.end(); ++q) out[ms[q]] = decide(ms[q]);
  });
}

}  // namespace

std::size_t DecideMisses(std::span<const std::size_t> pixels, int width_px, int height_px, int step_px,
                         const MissDecider& decide, std::span<MissVerdict> out) {
  if (out.size() != pixels.size()) throw std::invalid_argument("DecideMisses: one verdict per pixel");
  const auto w = static_cast<std::size_t>(width_px);
  const auto step = static_cast<std::size_t>(std::max(1, step_px));
  if (step == 1 || pixels.empty() || width_px <= 0 || height_px <= 0) {
    std::vector<std::size_t> all(pixels.size());
    for (std::size_t m = 0; m < all.size(); ++m) all[m] = m;
    DecideEach(all, decide, out);
    return all.size();
  }
  const std::size_t corners_w = (w - 1) / step + 1;
  const std::size_t corners_h = (static_cast<std::size_t>(height_px) - 1) / step + 1;
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> corner(corners_w * corners_h, kNone);  // the all-miss pixel at each corner
  std::vector<std::size_t> coarse;
  for (std::size_t m = 0; m < pixels.size(); ++m) {
    const std::size_t x = pixels[m] % w, y = pixels[m] / w;
    if (x % step == 0 && y % step == 0) {
      corner[(y / step) * corners_w + x / step] = m;
      coarse.push_back(m);
    }
  }
  DecideEach(coarse, decide, out);

  // A block copies only when all four corners are all-miss pixels and agree.
  const std::size_t bw = corners_w - 1, bh = corners_h - 1;
  std::vector<std::uint8_t> uniform(bw * bh, 0);
  for (std::size_t by = 0; by < bh; ++by) {
    for (std::size_t bx = 0; bx < bw; ++bx) {
      const std::size_t c[4] = {corner[by * corners_w + bx], corner[by * corners_w + bx + 1],
                                corner[(by + 1) * corners_w + bx], corner[(by + 1) * corners_w + bx + 1]};
      bool agree = true;
      for (std::size_t m : c) agree = agree && m != kNone && Agree(out[c[0]], out[m]);
      uniform[by * bw + bx] = agree;
    }
  }
  // A pixel on a block's edge belongs to the block right of and below it: where that block is
  // not uniform the pixel is decided, even if the block on its other side is.
  std::vector<std::size_t> fine;
  for (std::size_t m = 0; m < pixels.size(); ++m) {
    const std::size_t x = pixels[m] % w, y = pixels[m] / w;
    if (x % step == 0 && y % step == 0) continue;
    const std::size_t bx = x / step, by = y / step;
    if (bx >= bw || by >= bh || !uniform[by * bw + bx]) {
      fine.push_back(m);
      continue;
    }
    const std::size_t cx = 2 * (x - bx * step) <= step ? bx : bx + 1;
    const std::size_t cy = 2 * (y - by * step) <= step ? by : by + 1;
    out[m] = out[corner[cy * corners_w + cx]];
  }
  DecideEach(fine, decide, out);
  return coarse.size() + fine.size();
}

}  // namespace skydome::fusion_internal
