#pragma once
// `skydome eval`'s light part: the paper's section 4.2 light simulation (simulation/street_light.hpp)
// of the segment's street under the truth dome and the result's domes.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "skydome/fusion/evaluation.hpp"

namespace skydome::cli {

struct EvalLightOptions {
  int paths_per_probe = 1 << 16;
  int threads = 0;
};

/// Runs the light simulation on the segment of `truth_dir` (its parent) with the truth dome and
/// the result's dome.exr ("corrected"), dome_model.exr ("model") and dome_uncorrected.exr
/// ("uncorrected"), whichever exist, each multiplied per channel by `relative_to_truth`. A world
/// that cannot be rebuilt from truth.json (a segment not made by synth, a --city file gone) or
/// without a sunlit and a shadowed probe adds a warning and gives nullopt; a bad result dome
/// (grid, negative or non-finite value) throws InputError naming the file.
std::optional<LightEvaluation> EvaluateLight(const std::filesystem::path& truth_dir,
                                             const std::filesystem::path& result_dir,
                                             const Eigen::Vector3d& relative_to_truth,
                                             const EvalLightOptions& options, std::vector<std::string>& warnings);

/// The text table of the light part.
std::string FormatLight(const LightEvaluation& light);

}  // namespace skydome::cli
