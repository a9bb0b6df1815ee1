#pragma once
// The sky model and the affected images' veil offsets fitted together (docs/performance.md,
// "The veil and the model fitted together, session 14"): where the model is fitted on images that carry a
// veil (no reliable image stands in), fit-then-offset leaves the veil in the model. Alternating
// the two exact steps, the offsets given the model (each source's mean excess over it, at least
// 0: PhysicalVeil) and the model given the offsets (the fit on the samples less their source's
// offset), descends on the joint least-squares problem; the least-veiled source anchors the level.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "skydome/sky/sky_radiance_function.hpp"
#include "skydome/sky/sky_sample.hpp"

namespace skydome {

/// Per source id, the veil offset (R, G, B) taken off its samples.
using VeilOffsets = std::map<std::uint32_t, Eigen::Vector3d>;

struct VeilRefitOptions {
  /// Rounds of offsets-then-fit after the first fit; 0: none (fit-then-offset).
  int rounds = 0;
  /// A source's offset is estimated only from at least this many of its samples above the
  /// horizon (else it stays 0), as the veil stage's min_veil_samples.
  int min_samples = 50;
};

struct VeilRefitResult {
  SkyModelRgb model;        ///< the last fit
  VeilOffsets offsets;      ///< the offsets that last fit was made with
  int rounds_run = 0;       ///< rounds done (fewer than asked when the offsets stopped moving)
};

/// The samples, in order, each affected source's less its offset per channel (read as 0 below 0,
/// as the veil stage reads a corrected pixel).
std::vector<SkySample> SubtractVeilOffsets(const std::vector<SkySample>& samples, const VeilOffsets& offsets);

/// `fit` fits a model on (blue, sky) samples; `first` is its fit on the samples as measured. Each
/// round estimates the affected sources' offsets from `blue` against the last model
/// (CorrectVeil's mean, then PhysicalVeil) and fits again on both sample sets less them. Stops
/// early when a round's offsets equal the last round's (the same fit would follow).
/// Deterministic when `fit` is. Throws InputError on rounds < 0 or min_samples < 1.
VeilRefitResult RefitWithoutVeil(
    const std::vector<SkySample>& blue, const std::vector<SkySample>& sky,
    const std::vector<std::uint32_t>& affected_sources, const SkyModelRgb& first,
    const VeilRefitOptions& options,
    const std::function<SkyModelRgb(const std::vector<SkySample>& blue, const std::vector<SkySample>& sky)>& fit);

}  // namespace skydome
