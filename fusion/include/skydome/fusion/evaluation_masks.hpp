#pragma once
// The mask measures of `skydome eval` (CONTRACT.md, "Measures"; docs/evaluation.md): over the
// pixels above the horizon (from the true pose) and not overexposed, how often the result's
// sky / not-sky differs from the truth's, split into false sky and missed sky, and a confusion
// table per truth label.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace skydome {

/// The truth labels of docs/synth.md: 0 none, 1 sky, 2 cloud, 3 sun, 4 building, 5 window,
/// 6 vegetation, 7 ground, 8 other.
inline constexpr int kTruthLabelCount = 9;

/// "none", "sky", "cloud", "sun", "building", "window", "vegetation", "ground", "other".
/// Throws InputError for a value outside 0..8.
std::string TruthLabelName(int label);
/// The contract's sky: sky, cloud and sun (labels 1, 2, 3). Throws InputError outside 0..8.
bool TruthLabelIsSky(int label);

/// Pixel counts of one image or of several pooled.
struct MaskCounts {
  std::int64_t pixels = 0;         ///< every pixel looked at
  std::int64_t below_horizon = 0;  ///< left out: elevation <= 0 deg, or no ray
  std::int64_t overexposed = 0;    ///< left out: above the horizon, some channel clipped
  std::int64_t counted = 0;        ///< above the horizon and not overexposed: the denominator
  std::int64_t truth_sky = 0;      ///< counted pixels whose truth label is sky, cloud or sun
  std::int64_t false_sky = 0;      ///< counted, truth not sky, result sky
  std::int64_t missed_sky = 0;     ///< counted, truth sky, result not sky
  /// confusion[label][0]: counted pixels of that truth label the result took as not sky;
  /// confusion[label][1]: those it took as sky.
  std::array<std::array<std::int64_t, 2>, kTruthLabelCount> confusion{};

  std::int64_t truth_not_sky() const { return counted - truth_sky; }
  std::int64_t errors() const { return false_sky + missed_sky; }
  /// Adds `other`'s counts (pooling over images).
  void Add(const MaskCounts& other);
};

/// The shares of MaskCounts; nullopt where the denominator is 0.
struct MaskRates {
  std::optional<double> error_rate;  ///< (false_sky + missed_sky) / counted
  std::optional<double> false_sky;   ///< false_sky / counted
  std::optional<double> missed_sky;  ///< missed_sky / counted
  std::optional<double> false_sky_within_truth_not_sky;  ///< false_sky / truth_not_sky
  std::optional<double> missed_sky_within_truth_sky;     ///< missed_sky / truth_sky
};
MaskRates RatesOf(const MaskCounts& counts);

/// Counts one image, all spans row-major over the same pixels: the truth label (0..8), the
/// result's mask (non-zero: sky), the elevation of the pixel's ray from the true pose in
/// degrees (NaN: no ray) and whether the stored pixel has a clipped channel (non-zero). A pixel
/// counts when its elevation is > 0 and it is not overexposed. Throws InputError when the spans
/// differ in size or a label is outside 0..8.
MaskCounts CountMaskAgreement(std::span<const std::uint8_t> truth_labels,
                              std::span<const std::uint8_t> result_mask,
                              std::span<const float> elevation_deg,
                              std::span<const std::uint8_t> overexposed);

/// One image's counts, and the files they came from.
struct ImageMaskEvaluation {
  std::string file;         ///< the image as the manifest names it
  std::string truth_labels; ///< path of the truth label PNG
  std::string result_mask;  ///< path of the result's mask PNG
  MaskCounts counts;
};

/// Every image of the segment and the pooled counts (the sum over the images: a pooled rate is
/// the rate of all counted pixels together, not a mean of the images' rates).
struct MaskEvaluation {
  std::vector<ImageMaskEvaluation> images;
  MaskCounts pooled;
};

}  // namespace skydome
