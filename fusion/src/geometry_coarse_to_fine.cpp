// Coarse-to-fine casting of an image's sub-pixel rays (geometry_coarse_to_fine.hpp).
#include "geometry_coarse_to_fine.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace skydome::fusion_internal {
namespace {

// Two hits on the same surface kind at distances within this ratio are taken as one surface
// across the block: a wall or a roof seen over a few pixels changes its distance smoothly, a
// step in depth (one building behind another, with perhaps a slit of sky between) does not.
constexpr float kDistanceRatio = 1.25f;

bool Agree(const SubRayHit& a, const SubRayHit& b) {
  if (a.hit() != b.hit()) return false;
  if (!a.hit()) return true;
  // Foliage is never smooth: leaves and gaps alternate below any step, so it is always refined.
  if (a.geometry_id != b.geometry_id || a.cls != b.cls || a.cls == GeometryClass::kVegetation) return false;
  const float lo = std::min(a.distance_m, b.distance_m), hi = std::max(a.distance_m, b.distance_m);
  return hi <= lo * kDistanceRatio;
}

enum State : std::uint8_t { kPending, kCoarse, kRefine, kFilled };

// Pixels per chunk of rays made and cast at once: a multiple of the caster's blocks (1024 rays),
// so that chunking cuts the packets where one call over all rays would.
constexpr std::size_t kChunkPixels = std::size_t{1} << 16;

// Makes and casts the rays of the pixels `ks` (ascending), chunk by chunk, and gives each
// pixel's hits to `sink`; `keep` (may be empty) then sees them too.
std::size_t MakeAndCast(const RayCaster& caster, const SubRayMaker& make_rays, std::span<const std::size_t> ks,
                        std::size_t s, const SubHitSink& sink,
                        const std::function<void(std::size_t k, std::span<const SubRayHit>)>& keep = {}) {
  std::vector<Ray> rays;
  std::vector<Hit> chunk_hits;
  std::vector<SubRayHit> pixel(s);
  for (std::size_t begin = 0; begin < ks.size(); begin += kChunkPixels) {
    const std::span<const std::size_t> chunk = ks.subspan(begin, std::min(kChunkPixels, ks.size() - begin));
    rays.assign(chunk.size() * s, Ray{});
    make_rays(chunk, rays);
    chunk_hits.assign(rays.size(), Hit{});
    caster.Intersect(rays, chunk_hits);
    for (std::size_t i = 0; i < chunk.size(); ++i) {
      for (std::size_t j = 0; j < s; ++j) pixel[j] = SubRayHit(chunk_hits[i * s + j]);
      sink(chunk[i], pixel);
      if (keep) keep(chunk[i], pixel);
    }
  }
  return ks.size() * s;
}

class CoarseToFine {
 public:
  CoarseToFine(const RayCaster& caster, const SubRayMaker& make_rays, std::span<const std::size_t> pixels, int w,
               int h, std::size_t s, int step, const SubHitSink& sink)
      : caster_(caster), make_rays_(make_rays), pixels_(pixels), w_(w), h_(h), s_(s), step_(step), sink_(sink),
        corners_w_((w - 1) / step + 1), corner_hits_(static_cast<std::size_t>(corners_w_) * ((h - 1) / step + 1) * s),
        slot_(static_cast<std::size_t>(w) * h, -1), state_(pixels.size(), kPending) {
    if (pixels.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
      throw std::length_error("CastCoarseToFine: more than 2^31 pixels in one image");
    }
    for (std::size_t k = 0; k < pixels.size(); ++k) slot_[pixels[k]] = static_cast<std::int32_t>(k);
  }

  CoarseToFineCount Run() {
    std::vector<std::size_t> coarse;
    for (std::size_t k = 0; k < pixels_.size(); ++k) {
      const std::size_t x = pixels_[k] % static_cast<std::size_t>(w_), y = pixels_[k] / static_cast<std::size_t>(w_);
      if (x % static_cast<std::size_t>(step_) == 0 && y % static_cast<std::size_t>(step_) == 0) {
        state_[k] = kCoarse;
        coarse.push_back(k);
      }
    }
    count_.cast += MakeAndCast(caster_, make_rays_, coarse, s_, sink_, [&](std::size_t k, std::span<const SubRayHit> hits) {
      const std::size_t x = pixels_[k] % static_cast<std::size_t>(w_), y = pixels_[k] / static_cast<std::size_t>(w_);
      std::copy(hits.begin(), hits.end(), CornerHits(static_cast<int>(x), static_cast<int>(y)).begin());
    });
    const int bw = (w_ - 1) / step_, bh = (h_ - 1) / step_;  // blocks with all four corners inside
    std::vector<std::uint8_t> uniform(static_cast<std::size_t>(bw) * bh, 0);
    for (int by = 0; by < bh; ++by) {
      for (int bx = 0; bx < bw; ++bx) uniform[static_cast<std::size_t>(by) * bw + bx] = CornersAgree(bx, by);
    }
    // Blocks with a boundary first, so that the pixels they share with a uniform block are cast.
    for (int by = 0; by < bh; ++by) {
      for (int bx = 0; bx < bw; ++bx) {
        if (!uniform[static_cast<std::size_t>(by) * bw + bx]) MarkBlock(bx, by);
      }
    }
    for (int by = 0; by < bh; ++by) {
      for (int bx = 0; bx < bw; ++bx) {
        if (uniform[static_cast<std::size_t>(by) * bw + bx]) FillBlock(bx, by);
      }
    }
    std::vector<std::size_t> fine;  // refined blocks, and the border strips no block covers
    for (std::size_t k = 0; k < pixels_.size(); ++k) {
      if (state_[k] == kPending || state_[k] == kRefine) fine.push_back(k);
    }
    count_.cast += MakeAndCast(caster_, make_rays_, fine, s_, sink_);
    return count_;
  }

 private:
  std::int32_t Slot(int x, int y) const { return slot_[static_cast<std::size_t>(y) * w_ + x]; }

  // The hits of the coarse corner at pixel (x, y), both multiples of the step.
  std::span<SubRayHit> CornerHits(int x, int y) {
    const std::size_t c = static_cast<std::size_t>(y / step_) * corners_w_ + static_cast<std::size_t>(x / step_);
    return std::span<SubRayHit>(corner_hits_).subspan(c * s_, s_);
  }
  std::span<const SubRayHit> CornerHits(int x, int y) const { return const_cast<CoarseToFine*>(this)->CornerHits(x, y); }

  bool CornersAgree(int bx, int by) const {
    const int x0 = bx * step_, y0 = by * step_;
    const int xs[4] = {x0, x0 + step_, x0, x0 + step_}, ys[4] = {y0, y0, y0 + step_, y0 + step_};
    for (int c = 0; c < 4; ++c) {
      if (Slot(xs[c], ys[c]) < 0) return false;  // a corner outside the lens or below the horizon
    }
    const SubRayHit first = CornerHits(x0, y0)[0];
    for (int c = 0; c < 4; ++c) {
      for (const SubRayHit& hit : CornerHits(xs[c], ys[c])) {
        if (!Agree(first, hit)) return false;
      }
    }
    return true;
  }

  template <typename F>
  void ForBlockPixels(int bx, int by, F&& f) {
    const int x0 = bx * step_, y0 = by * step_;
    for (int y = y0; y <= y0 + step_; ++y) {
      for (int x = x0; x <= x0 + step_; ++x) {
        const std::int32_t k = Slot(x, y);
        if (k >= 0 && state_[static_cast<std::size_t>(k)] == kPending) f(x, y, static_cast<std::size_t>(k));
      }
    }
  }

  void MarkBlock(int bx, int by) {
    ForBlockPixels(bx, by, [&](int, int, std::size_t k) { state_[k] = kRefine; });
  }

  void FillBlock(int bx, int by) {
    const int x0 = bx * step_, y0 = by * step_;
    ForBlockPixels(bx, by, [&](int x, int y, std::size_t k) {
      const int cx = 2 * (x - x0) <= step_ ? x0 : x0 + step_;
      const int cy = 2 * (y - y0) <= step_ ? y0 : y0 + step_;
      sink_(k, CornerHits(cx, cy));
      state_[k] = kFilled;
      count_.copied += s_;
    });
  }

  const RayCaster& caster_;
  const SubRayMaker& make_rays_;
  std::span<const std::size_t> pixels_;
  const int w_, h_;
  const std::size_t s_;
  const int step_;
  const SubHitSink& sink_;
  const int corners_w_;
  std::vector<SubRayHit> corner_hits_;  ///< per coarse corner (x, y multiples of the step): its hits
  std::vector<std::int32_t> slot_;  ///< per image pixel: its index in pixels_, -1 if not cast
  std::vector<std::uint8_t> state_;
  CoarseToFineCount count_;
};

}  // namespace

CoarseToFineCount CastCoarseToFine(const RayCaster& caster, const SubRayMaker& make_rays,
                                   std::span<const std::size_t> pixels, int width_px, int height_px,
                                   std::size_t rays_per_pixel, int step_px, const SubHitSink& sink) {
  if (step_px <= 1 || pixels.empty()) {
    std::vector<std::size_t> all(pixels.size());
    for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
    return {MakeAndCast(caster, make_rays, all, rays_per_pixel, sink), 0};
  }
  return CoarseToFine(caster, make_rays, pixels, width_px, height_px, rays_per_pixel, step_px, sink).Run();
}

std::size_t CastPixels(const RayCaster& caster, const SubRayMaker& make_rays, std::span<const std::size_t> ks,
                       std::size_t rays_per_pixel, const SubHitSink& sink) {
  return MakeAndCast(caster, make_rays, ks, rays_per_pixel, sink);
}

}  // namespace skydome::fusion_internal
