#include "margin_sky_growth.hpp"

#include "sky_growth.hpp"
#include "skydome/core/error.hpp"

namespace skydome::fusion_internal {

std::vector<std::uint8_t> GrowSkyIntoMargin(const SkyMask& fused, const std::vector<std::uint8_t>& candidates,
                                            const LinearImage* radiance, double max_step,
                                            bool measured_seeds_only) {
  const std::size_t n = fused.labels.size();
  if (candidates.size() != n || (radiance != nullptr && radiance->rgb.size() != 3 * n)) {
    throw InputError("GrowSkyIntoMargin: the candidates or the radiance have another size than the mask");
  }
  std::vector<GrowthRole> roles(n, GrowthRole::kNone);
  for (std::size_t i = 0; i < n; ++i) {
    const auto label = static_cast<MaskLabel>(fused.labels[i]);
    const bool seed = measured_seeds_only ? label == MaskLabel::kBlueSky || label == MaskLabel::kCloud : IsSky(label);
    if (seed) {
      roles[i] = GrowthRole::kSeed;
    } else if (candidates[i] != 0) {
      roles[i] = GrowthRole::kCandidate;
    }
  }
  return GrowFromSeeds(roles, fused.width_px, fused.height_px, radiance, max_step);
}

}  // namespace skydome::fusion_internal
