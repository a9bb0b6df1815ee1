#pragma once
// `skydome eval`: a result folder of `skydome run` against the truth of a synthetic segment
// (CONTRACT.md, "Measures"; docs/evaluation.md). Reads files only: DIR/truth/truth.json, the truth
// dome and label PNGs, DIR/segment.json and its images (for the overexposure flags), and the
// result's dome.exr, dome_model.exr, dome_uncorrected.exr, coverage.exr and masks/.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "skydome/fusion/evaluation_dome.hpp"
#include "skydome/fusion/evaluation_masks.hpp"

namespace skydome {

struct EvaluationOptions {
  /// Radius (deg) of the cap around the sun's centre left out of the dome RMSE. Default: the
  /// contract's 3 deg.
  double sun_exclusion_deg = kSunExclusionRadiusDeg;
};

/// One result dome file and its measures.
struct DomeEvaluation {
  std::string name;  ///< "corrected" (dome.exr), "model" (dome_model.exr), "uncorrected"
  std::filesystem::path file;
  DomeMeasures measures;
};

/// One dome's light at one probe of the light simulation (simulation/street_light.hpp), truth
/// units: the radiance the probe reflects, its standard error, and the relative difference to the
/// truth dome's (with its standard error, from common random numbers).
struct LightDomeEvaluation {
  std::string dome;  ///< "truth" (the reference), "corrected", "model", "uncorrected"
  Eigen::Vector3d radiance_rgb = Eigen::Vector3d::Zero();
  Eigen::Vector3d standard_error_rgb = Eigen::Vector3d::Zero();
  Eigen::Vector3d relative_difference_rgb = Eigen::Vector3d::Zero();
  Eigen::Vector3d relative_difference_se_rgb = Eigen::Vector3d::Zero();
};

/// A probe point of the street ("A" sunlit, "B" in a building's shadow) and each dome's light there.
struct LightProbeEvaluation {
  std::string name;
  bool sunlit = false;
  Eigen::Vector3d position_enu = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_enu = Eigen::Vector3d::UnitZ();
  std::string material;
  std::string shadow_caster;  ///< for a shadowed probe, the building's id
  Eigen::Vector3d sun_part_rgb = Eigen::Vector3d::Zero();  ///< the sun's share, the same for every dome
  std::vector<LightDomeEvaluation> domes;                   ///< domes[0] is the truth
};

/// The paper's section 4.2 (figure 9): the street lit by each dome (docs/light_simulation.md).
/// Filled by `skydome eval` (apps/), not by EvaluateResult.
struct LightEvaluation {
  std::string world;
  int interreflections = 2;
  int paths_per_probe = 0;
  double sun_exclusion_deg = 3.0;
  std::vector<LightProbeEvaluation> probes;
};

/// The seam measure `skydome run` wrote to report.json ("seams"; docs/dome_aggregation.md):
/// truth-free, read back and shown beside the truth-based measures.
struct SeamEvaluation {
  std::optional<double> uncorrected;  ///< rms_relative; nullopt: no pixel seen by two images
  std::optional<double> corrected;
  long long pixels = 0;        ///< compared pixels (uncorrected aggregation)
  double solid_angle_sr = 0;   ///< their solid angle
};

struct Evaluation {
  std::filesystem::path truth_dir;
  std::filesystem::path result_dir;
  double sun_exclusion_deg = kSunExclusionRadiusDeg;
  Eigen::Vector3d sun_dir_enu = Eigen::Vector3d::UnitZ();             ///< from truth.json
  Eigen::Vector3d relative_to_truth = Eigen::Vector3d::Ones();        ///< from truth.json
  /// nullopt when the result has no masks/ folder (a warning says so).
  std::optional<MaskEvaluation> masks;
  /// nullopt for a dome file the result does not hold.
  std::optional<DomeEvaluation> corrected, model, uncorrected;
  /// The paper's section 4.2 light simulation: filled by `skydome eval` when the segment's world
  /// can be rebuilt (JSON null otherwise).
  std::optional<LightEvaluation> light;
  /// From OUT/report.json; nullopt when it is missing or holds no seams (a failed run).
  std::optional<SeamEvaluation> seams;
  std::vector<std::string> warnings;
};

/// Evaluates `result_dir` against `truth_dir` (the segment is truth_dir's parent). Throws
/// InputError naming the file for: a missing or unreadable truth.json (or a key it lacks), truth
/// dome, label PNG, segment.json, image or coverage.exr (when a result dome exists), or an
/// unreadable mask (a missing one is scored as nothing taken as sky, with a warning: `skydome
/// run` writes none for an image it skipped); a
/// result dome that is not W = 2H; a coverage map whose grid is not its dome's; a mask or label
/// PNG that is not 8-bit, one channel, of the image's size; a result holding neither a dome nor
/// a masks/ folder.
Evaluation EvaluateResult(const std::filesystem::path& truth_dir,
                          const std::filesystem::path& result_dir,
                          const EvaluationOptions& options = {});

/// The JSON object of `skydome eval --json` (docs/evaluation.md gives every key): the contract's
/// "mask", "dome" and "irradiance" (of dome.exr), "domes", "images", "confusion", "light",
/// "warnings". `indent` < 0: one line.
std::string EvaluationToJson(const Evaluation& evaluation, int indent = 2);

}  // namespace skydome
