// Mask agreement counts and their shares (docs/evaluation.md, "Mask measures").
#include "skydome/fusion/evaluation_masks.hpp"

#include <cmath>
#include <string>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

constexpr const char* kLabelNames[kTruthLabelCount] = {
    "none", "sky", "cloud", "sun", "building", "window", "vegetation", "ground", "other"};

void CheckLabel(int label) {
  if (label < 0 || label >= kTruthLabelCount) {
    throw InputError("truth label " + std::to_string(label) + " is outside 0.." +
                     std::to_string(kTruthLabelCount - 1));
  }
}

std::optional<double> Share(std::int64_t part, std::int64_t whole) {
  if (whole <= 0) return std::nullopt;
  return double(part) / double(whole);
}

}  // namespace

std::string TruthLabelName(int label) {
  CheckLabel(label);
  return kLabelNames[label];
}

bool TruthLabelIsSky(int label) {
  CheckLabel(label);
  return label == 1 || label == 2 || label == 3;
}

void MaskCounts::Add(const MaskCounts& other) {
  pixels += other.pixels;
  below_horizon += other.below_horizon;
  overexposed += other.overexposed;
  counted += other.counted;
  truth_sky += other.truth_sky;
  false_sky += other.false_sky;
  missed_sky += other.missed_sky;
  for (int label = 0; label < kTruthLabelCount; ++label) {
    confusion[label][0] += other.confusion[label][0];
    confusion[label][1] += other.confusion[label][1];
  }
}

MaskRates RatesOf(const MaskCounts& counts) {
  MaskRates rates;
  rates.error_rate = Share(counts.errors(), counts.counted);
  rates.false_sky = Share(counts.false_sky, counts.counted);
  rates.missed_sky = Share(counts.missed_sky, counts.counted);
  rates.false_sky_within_truth_not_sky = Share(counts.false_sky, counts.truth_not_sky());
  rates.missed_sky_within_truth_sky = Share(counts.missed_sky, counts.truth_sky);
  return rates;
}

MaskCounts CountMaskAgreement(std::span<const std::uint8_t> truth_labels,
                              std::span<const std::uint8_t> result_mask,
                              std::span<const float> elevation_deg,
                              std::span<const std::uint8_t> overexposed) {
  const std::size_t n = truth_labels.size();
  if (result_mask.size() != n || elevation_deg.size() != n || overexposed.size() != n) {
    throw InputError("mask agreement: " + std::to_string(n) + " truth labels, " +
                     std::to_string(result_mask.size()) + " mask values, " +
                     std::to_string(elevation_deg.size()) + " elevations and " +
                     std::to_string(overexposed.size()) + " overexposure flags differ in size");
  }
  MaskCounts counts;
  counts.pixels = std::int64_t(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int label = truth_labels[i];
    if (label >= kTruthLabelCount) {
      throw InputError("mask agreement: truth label " + std::to_string(label) + " at pixel " +
                       std::to_string(i) + " is outside 0.." +
                       std::to_string(kTruthLabelCount - 1));
    }
    // The order of the colour masks' reasons: below the horizon first, then overexposure.
    if (!(elevation_deg[i] > 0.0f)) {
      ++counts.below_horizon;
      continue;
    }
    if (overexposed[i] != 0) {
      ++counts.overexposed;
      continue;
    }
    ++counts.counted;
    const bool truth_sky = TruthLabelIsSky(label);
    const bool result_sky = result_mask[i] != 0;
    counts.truth_sky += truth_sky ? 1 : 0;
    counts.false_sky += (!truth_sky && result_sky) ? 1 : 0;
    counts.missed_sky += (truth_sky && !result_sky) ? 1 : 0;
    ++counts.confusion[label][result_sky ? 1 : 0];
  }
  return counts;
}

}  // namespace skydome
