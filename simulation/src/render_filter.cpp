// The street renderer's filter of the indirect light: the sky and bounce light a surface gets
// varies slowly across it but carries most of the Monte Carlo noise, while the sun's light (with
// its sharp shadows), the sky seen directly and the windows' mirror images carry almost none. So
// only the indirect part is averaged, and only over pixels of the same surface.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

#include "render_tracer.hpp"

namespace skydome::render {
namespace {

constexpr float kMinNormalDot = 0.95f;   // ~18 deg
constexpr float kDepthShare = 0.05f;     // of the centre's distance
constexpr float kDepthSlackM = 0.1f;

bool SameSurface(const AuxImage& aux, std::size_t p, std::size_t q) {
  if (aux.material[q] != aux.material[p]) return false;
  if (std::abs(aux.normal[p].dot(aux.normal[q])) < kMinNormalDot) return false;
  return std::abs(aux.depth_m[q] - aux.depth_m[p]) <= kDepthShare * aux.depth_m[p] + kDepthSlackM;
}

}  // namespace

void FilterIndirect(const AuxImage& aux, int radius_px, int threads, RenderedImage& image) {
  const int w = image.width_px, h = image.height_px;
  std::vector<float> out = image.radiance_rgb;
  const auto rows = [&](const tbb::blocked_range<int>& range) {
    for (int y = range.begin(); y < range.end(); ++y) {
      for (int x = 0; x < w; ++x) {
        const std::size_t p = std::size_t(y) * w + x;
        if (aux.material[p] < 0) continue;
        double mean[3] = {0, 0, 0};
        int n = 0;
        for (int qy = std::max(0, y - radius_px); qy <= std::min(h - 1, y + radius_px); ++qy) {
          for (int qx = std::max(0, x - radius_px); qx <= std::min(w - 1, x + radius_px); ++qx) {
            const std::size_t q = std::size_t(qy) * w + qx;
            if (!SameSurface(aux, p, q)) continue;
            for (int c = 0; c < 3; ++c) mean[c] += aux.indirect_rgb[3 * q + c];
            ++n;
          }
        }
        for (int c = 0; c < 3; ++c) {
          const double direct = double(image.radiance_rgb[3 * p + c]) - aux.indirect_rgb[3 * p + c];
          out[3 * p + c] = float(std::max(0.0, direct + mean[c] / n));
        }
      }
    }
  };
  if (threads > 0) {
    tbb::task_arena arena(threads);
    arena.execute([&] { tbb::parallel_for(tbb::blocked_range<int>(0, h), rows); });
  } else {
    tbb::parallel_for(tbb::blocked_range<int>(0, h), rows);
  }
  image.radiance_rgb.swap(out);
}

}  // namespace skydome::render
