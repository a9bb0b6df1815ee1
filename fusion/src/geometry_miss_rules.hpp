#pragma once
// Internal to geometry_labels.cpp: the label rules of the pixels whose rays all missed (the
// lidar wall march and the trust rules, docs/geometry_masks.md) run over an image's all-miss
// pixels, on all threads, and optionally coarse-to-fine: every step-th pixel in x and y is
// decided first, and a step x step block between four such corners is decided pixel by pixel
// only where its corners disagree; the others take their nearest corner's verdict. The march
// costs more than casting the pixel's rays did, so coarse-to-fine casting alone left most of
// the all-miss pixels' cost in place (docs/performance.md).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>

namespace skydome::fusion_internal {

/// What the wall march and the trust rules say of one all-miss pixel (the hole test aside).
struct MissVerdict {
  enum Kind : std::uint8_t {
    kUnknown,         ///< no rule trusts the miss
    kOpenSky,         ///< a trust rule vouches for it
    kBlocked,         ///< inside a scanned wall (the volume rule), blocked_m away
    kUnscannedTop,    ///< over a column whose top the scanner did not see, or unobserved ground
  };
  Kind kind = kUnknown;
  float blocked_m = std::numeric_limits<float>::quiet_NaN();  ///< slant distance, kBlocked only
};

/// Decides the verdict of all-miss pixel m: pixel index pixels[m] (row-major).
using MissDecider = std::function<MissVerdict(std::size_t m)>;

/// Fills out[m] for every all-miss pixel m, pixels[m] ascending in a width_px x height_px image.
/// step_px 1: decide() for each pixel; otherwise coarse-to-fine (above), where two blocked
/// corners agree when their distances lie within 1.25x (one wall across the block). decide()
/// runs on TBB's threads and must be safe to call at once from several; the result depends on
/// the inputs alone, not on the thread count. Returns how many pixels were decided (the rest
/// copied).
std::size_t DecideMisses(std::span<const std::size_t> pixels, int width_px, int height_px, int step_px,
                         const MissDecider& decide, std::span<MissVerdict> out);

}  // namespace skydome::fusion_internal
