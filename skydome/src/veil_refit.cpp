// The model and the veil offsets by alternation (veil_refit.hpp).
#include "skydome/sky/veil_refit.hpp"

#include <string>

#include "skydome/core/error.hpp"
#include "skydome/sky/veil_correction.hpp"

namespace skydome {
namespace {

// Each affected source's offset against `model`, at least 0; sources with too few samples above
// the horizon keep 0 (absent from the map).
VeilOffsets EstimateOffsets(const std::vector<SkySample>& blue, const SkyModelRgb& model,
                            const std::vector<std::uint32_t>& affected, int min_samples) {
  VeilOffsets offsets;
  for (const VeilOffset& v : CorrectVeil(blue, model, affected).offsets) {
    if (v.sample_count < min_samples) continue;
    const Eigen::Vector3d physical = PhysicalVeil(v.offset);
    if ((physical.array() > 0).any()) offsets[v.source_id] = physical;
  }
  return offsets;
}

}  // namespace

std::vector<SkySample> SubtractVeilOffsets(const std::vector<SkySample>& samples, const VeilOffsets& offsets) {
  std::vector<SkySample> out = samples;
  for (SkySample& s : out) {
    const auto it = offsets.find(s.source_id);
    if (it == offsets.end()) continue;
    s.rgb = (s.rgb - it->second.cast<float>()).cwiseMax(0.0f);
  }
  return out;
}

VeilRefitResult RefitWithoutVeil(
    const std::vector<SkySample>& blue, const std::vector<SkySample>& sky,
    const std::vector<std::uint32_t>& affected_sources, const SkyModelRgb& first,
    const VeilRefitOptions& options,
    const std::function<SkyModelRgb(const std::vector<SkySample>&, const std::vector<SkySample>&)>& fit) {
  if (options.rounds < 0) throw InputError("RefitWithoutVeil: rounds must be >= 0, got " + std::to_string(options.rounds));
  if (options.min_samples < 1) {
    throw InputError("RefitWithoutVeil: min_samples must be >= 1, got " + std::to_string(options.min_samples));
  }
  if (!first) throw InputError("RefitWithoutVeil: the first model is empty");
  VeilRefitResult r;
  r.model = first;
  for (int k = 0; k < options.rounds; ++k) {
    VeilOffsets offsets = EstimateOffsets(blue, r.model, affected_sources, options.min_samples);
    if (offsets == r.offsets) break;  // the same samples: the same fit
    r.model = fit(SubtractVeilOffsets(blue, offsets), SubtractVeilOffsets(sky, offsets));
    r.offsets = std::move(offsets);
    ++r.rounds_run;
  }
  return r;
}

}  // namespace skydome
