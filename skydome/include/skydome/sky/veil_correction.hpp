#pragma once
// The per-image veil correction of the paper's section 3.3: for each source (image) flagged as
// affected (bloom, veiling glare), the mean per-channel difference between its sky samples and the
// fitted model is its offset; it is reported with its standard error and subtracted from that
// source's samples. Unaffected sources are left untouched.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "skydome/sky/perez_fit.hpp"
#include "skydome/sky/sky_radiance_function.hpp"
#include "skydome/sky/sky_sample.hpp"

namespace skydome {


struct VeilOffset {
  std::uint32_t source_id = 0;
  /// Weighted mean of (observed - model) per channel.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  /// s / sqrt(n_eff): s the weighted standard deviation of the differences (n_eff / (n_eff - 1)
  /// corrected), n_eff = (sum w)^2 / sum w^2 (n for equal weights). Zero when n_eff <= 1.
  Eigen::Vector3d standard_error = Eigen::Vector3d::Zero();
  int sample_count = 0;
  double effective_count = 0;
};

struct VeilCorrectionResult {
  /// One per affected source that has samples above the horizon, in increasing source id.
  std::vector<VeilOffset> offsets;
  /// The input samples, in order, the affected sources' ones minus their offset.
  std::vector<SkySample> corrected;
  std::string Report() const;
};

/// The offset a lens veil can be: light scattered in the lens only adds, so each channel is at
/// least 0. A negative mean offset says the model is brighter than the image's blue sky (a model
/// fitted on veiled images, or on little sky), not that the lens took light away. Returns the
/// offset with its negative channels set to 0; `negative_channels` (if given) their count.
Eigen::Vector3d PhysicalVeil(const Eigen::Vector3d& offset, int* negative_channels = nullptr);

/// Throws InputError on a non-finite sample or model value, or a weight <= 0.
VeilCorrectionResult CorrectVeil(const std::vector<SkySample>& samples, const SkyModelRgb& model,
                                 const std::vector<std::uint32_t>& affected_sources);
VeilCorrectionResult CorrectVeil(const std::vector<SkySample>& samples, const PerezFitResult& model,
                                 const std::vector<std::uint32_t>& affected_sources);

}  // namespace skydome
