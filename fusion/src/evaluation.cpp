// `skydome eval` from files: the truth of a synthetic segment, its manifest and images, and a
// result folder of `skydome run` (docs/evaluation.md).
#include "skydome/fusion/evaluation.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "skydome/core/camera.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/pose.hpp"
#include "skydome/core/segment_images.hpp"
#include "skydome/core/segment_manifest.hpp"
#include "skydome/segmentation/horizon.hpp"
#include "skydome/sky/dome_io.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// ---- truth.json -------------------------------------------------------------------------------

struct TruthImage {
  std::string file;
  fs::path labels;  // resolved against the truth folder
  Pose true_pose;
};

struct TruthFile {
  fs::path path;
  fs::path dome;
  Eigen::Vector3d relative_to_truth = Eigen::Vector3d::Ones();
  std::optional<Eigen::Vector3d> sun_dir_enu;
  std::vector<TruthImage> images;
};

std::string Where(const fs::path& file, const std::string& key) {
  return file.string() + ": " + key;
}

json ParseJsonFile(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string() + ": file not found");
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(path.string() + ": not valid JSON: " + e.what());
  }
}

const json& Member(const json& object, const std::string& key, const fs::path& file,
                   const std::string& where) {
  if (!object.is_object() || !object.contains(key)) {
    throw InputError(Where(file, where.empty() ? key : where + "." + key) + ": missing");
  }
  return object.at(key);
}

std::string StringOf(const json& value, const fs::path& file, const std::string& where) {
  if (!value.is_string()) throw InputError(Where(file, where) + ": must be a string");
  return value.get<std::string>();
}

std::vector<double> NumbersOf(const json& value, std::size_t count, const fs::path& file,
                              const std::string& where) {
  if (!value.is_array() || value.size() != count) {
    throw InputError(Where(file, where) + ": must be an array of " + std::to_string(count) +
                     " numbers");
  }
  std::vector<double> numbers;
  for (const json& v : value) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      throw InputError(Where(file, where) + ": must hold finite numbers");
    }
    numbers.push_back(v.get<double>());
  }
  return numbers;
}

Eigen::Vector3d Vector3Of(const json& value, const fs::path& file, const std::string& where) {
  const std::vector<double> v = NumbersOf(value, 3, file, where);
  return {v[0], v[1], v[2]};
}

TruthImage ReadTruthImage(const json& entry, const fs::path& truth_dir, const fs::path& file,
                          const std::string& where) {
  TruthImage image;
  image.file = StringOf(Member(entry, "file", file, where), file, where + ".file");
  image.labels = truth_dir / StringOf(Member(entry, "labels", file, where), file, where + ".labels");
  const std::string pose_key = where + ".true_pose";
  const json& pose = Member(entry, "true_pose", file, where);
  const Eigen::Vector3d position =
      Vector3Of(Member(pose, "position", file, pose_key), file, pose_key + ".position");
  const std::vector<double> q = NumbersOf(Member(pose, "rotation_wxyz", file, pose_key), 4, file,
                                          pose_key + ".rotation_wxyz");
  image.true_pose = MakePose(q[0], q[1], q[2], q[3], position, Where(file, pose_key));
  return image;
}

TruthFile ReadTruthFile(const fs::path& truth_dir) {
  TruthFile truth;
  truth.path = truth_dir / "truth.json";
  const json root = ParseJsonFile(truth.path);
  const fs::path& file = truth.path;
  truth.relative_to_truth =
      Vector3Of(Member(root, "relative_to_truth", file, ""), file, "relative_to_truth");
  if (!(truth.relative_to_truth.minCoeff() > 0)) {
    throw InputError(Where(file, "relative_to_truth") + ": must be > 0 in every channel");
  }
  std::string dome_file = "dome.exr";
  if (root.contains("dome")) {
    const json& dome = root.at("dome");
    if (dome.is_object() && dome.contains("file")) {
      dome_file = StringOf(dome.at("file"), file, "dome.file");
    }
  }
  truth.dome = truth_dir / dome_file;
  if (root.contains("sun") && root.at("sun").is_object() && root.at("sun").contains("direction_enu")) {
    truth.sun_dir_enu = Vector3Of(root.at("sun").at("direction_enu"), file, "sun.direction_enu");
    if (truth.sun_dir_enu->squaredNorm() == 0) {
      throw InputError(Where(file, "sun.direction_enu") + ": must be non-zero");
    }
  }
  const json& images = Member(root, "images", file, "");
  if (!images.is_array()) throw InputError(Where(file, "images") + ": must be an array");
  for (std::size_t i = 0; i < images.size(); ++i) {
    truth.images.push_back(
        ReadTruthImage(images[i], truth_dir, file, "images[" + std::to_string(i) + "]"));
  }
  return truth;
}

// The sun from truth.json, else from the truth dome's header (sunDirectionEnu, docs/synth.md).
Eigen::Vector3d SunDirection(const TruthFile& truth) {
  if (truth.sun_dir_enu) return truth.sun_dir_enu->normalized();
  const ExrAttributes attributes = ReadExrAttributes(truth.dome);
  const auto found = attributes.find("sunDirectionEnu");
  if (found != attributes.end()) {
    if (const auto* v = std::get_if<Eigen::Vector3d>(&found->second)) {
      if (v->allFinite() && v->squaredNorm() > 0) return v->normalized();
    }
    if (const auto* v = std::get_if<Eigen::Vector3f>(&found->second)) {
      if (v->allFinite() && v->squaredNorm() > 0) return v->cast<double>().normalized();
    }
  }
  throw InputError(truth.path.string() + ": sun.direction_enu is missing, and " +
                   truth.dome.string() + " has no sunDirectionEnu attribute");
}

// ---- masks ------------------------------------------------------------------------------------

// An 8-bit one-channel PNG of the image's size, as label or mask values.
std::vector<std::uint8_t> ReadLabelPng(const fs::path& path, int width_px, int height_px,
                                       const std::string& what) {
  const RawImage raw = ReadImage(path);
  if (raw.stored_type != StoredType::kUint8 || raw.file_channels != 1) {
    throw InputError(path.string() + ": " + what + " must be an 8-bit one-channel image (it is " +
                     ToString(raw.stored_type) + " with " + std::to_string(raw.file_channels) +
                     " channels)");
  }
  if (raw.stored.width_px != width_px || raw.stored.height_px != height_px) {
    throw InputError(path.string() + ": " + what + " is " + std::to_string(raw.stored.width_px) +
                     " x " + std::to_string(raw.stored.height_px) + ", its image is " +
                     std::to_string(width_px) + " x " + std::to_string(height_px));
  }
  std::vector<std::uint8_t> values(raw.stored.PixelCount());
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = static_cast<std::uint8_t>(raw.stored.rgb[3 * i]);
  }
  return values;
}

std::vector<float> ElevationsFromTruePose(const Camera& camera, const Pose& pose) {
  std::vector<Eigen::Vector3d> rays_camera;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays_camera, valid);
  std::vector<Eigen::Vector3f> rays_world(rays_camera.size(), Eigen::Vector3f::Zero());
  for (std::size_t i = 0; i < rays_camera.size(); ++i) {
    if (valid[i]) rays_world[i] = pose.WorldFromCameraDirection(rays_camera[i]).cast<float>();
  }
  return ElevationsDeg(rays_world, valid);
}

// masks/<image path>.png (CONTRACT.md); a path that would climb out of masks/ is looked for under
// masks/_outside/ by its file name, where `skydome run` puts it.
fs::path MaskRelativePath(const std::string& file) {
  fs::path relative = fs::path(file).lexically_normal();
  relative.replace_extension(".png");
  const bool escapes = relative.is_absolute() || relative.empty() || *relative.begin() == "..";
  return escapes ? fs::path("_outside") / relative.filename() : relative;
}

const ImageEntry& ManifestImage(const SegmentManifest& manifest, const TruthImage& image,
                                const fs::path& truth_path) {
  for (const ImageEntry& entry : manifest.images) {
    if (entry.file == image.file) return entry;
  }
  throw InputError(truth_path.string() + ": image " + image.file + " is not in " +
                   (manifest.folder / "segment.json").string());
}

ImageMaskEvaluation EvaluateImageMask(const SegmentManifest& manifest, const TruthImage& image,
                                      const fs::path& truth_path, const fs::path& masks_dir,
                                      std::vector<std::string>& warnings) {
  const ImageEntry& entry = ManifestImage(manifest, image, truth_path);
  const CameraSpec& spec = manifest.cameras.at(entry.camera);
  const Camera camera = Camera::Create(spec.intrinsics, "cameras." + spec.name);
  const int w = camera.width_px();
  const int h = camera.height_px();

  ImageMaskEvaluation result;
  result.file = image.file;
  result.truth_labels = image.labels.string();
  result.result_mask = (masks_dir / MaskRelativePath(image.file)).string();

  const RawImage stored = ReadImage(entry.path, ReadOptionsFor(spec));
  if (stored.stored.width_px != w || stored.stored.height_px != h) {
    throw InputError(entry.path.string() + ": the image is not its camera's size");
  }
  std::vector<std::uint8_t> overexposed(stored.stored.PixelCount());
  for (std::size_t i = 0; i < overexposed.size(); ++i) {
    overexposed[i] = stored.stored.saturated[i] != 0 ? 1 : 0;
  }
  const std::vector<std::uint8_t> labels = ReadLabelPng(image.labels, w, h, "the truth labels");
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] >= kTruthLabelCount) {
      throw InputError(image.labels.string() + ": label " + std::to_string(labels[i]) +
                       " at pixel (" + std::to_string(i % w) + ", " + std::to_string(i / w) +
                       ") is not one of 0.." + std::to_string(kTruthLabelCount - 1));
    }
  }
  // `skydome run` writes no mask for an image it skipped (unreadable): it took nothing there as
  // sky, and is scored so. A mask that is there but unreadable is an error.
  std::vector<std::uint8_t> mask(labels.size(), 0);
  std::error_code ec;
  if (fs::exists(result.result_mask, ec)) {
    mask = ReadLabelPng(result.result_mask, w, h, "the mask");
  } else {
    warnings.push_back(result.result_mask + " not found: image " + image.file +
                       " is scored as if nothing in it were taken as sky");
  }
  result.counts = CountMaskAgreement(labels, mask, ElevationsFromTruePose(camera, image.true_pose),
                                     overexposed);
  return result;
}

MaskEvaluation EvaluateMasks(const TruthFile& truth, const fs::path& segment_json,
                             const fs::path& masks_dir, std::vector<std::string>& warnings) {
  const SegmentManifest manifest = LoadSegmentManifest(segment_json);
  MaskEvaluation masks;
  for (const TruthImage& image : truth.images) {
    masks.images.push_back(EvaluateImageMask(manifest, image, truth.path, masks_dir, warnings));
    masks.pooled.Add(masks.images.back().counts);
  }
  return masks;
}

// ---- domes ------------------------------------------------------------------------------------

struct Coverage {
  fs::path path;
  DomeGrid grid;
  std::vector<float> values;
};

Coverage ReadCoverage(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw InputError(path.string() + ": file not found (the result's domes need their coverage)");
  }
  Coverage coverage;
  coverage.path = path;
  coverage.values = ReadExrChannel(path, "Y", &coverage.grid.width_px, &coverage.grid.height_px);
  if (coverage.grid.height_px < 2 || coverage.grid.width_px != 2 * coverage.grid.height_px) {
    throw InputError(path.string() + ": the coverage map is " +
                     std::to_string(coverage.grid.width_px) + " x " +
                     std::to_string(coverage.grid.height_px) + ", not W = 2H");
  }
  return coverage;
}

DomeEvaluation EvaluateDomeFile(const std::string& name, const fs::path& file,
                                const Coverage& coverage, const fs::path& truth_file,
                                const DomeMeasureInputs& inputs) {
  DomeEvaluation evaluation;
  evaluation.name = name;
  evaluation.file = file;
  const Dome result = ReadDomeExr(file);
  if (result.grid.width_px != coverage.grid.width_px ||
      result.grid.height_px != coverage.grid.height_px) {
    throw InputError(file.string() + ": the dome is " + std::to_string(result.grid.width_px) +
                     " x " + std::to_string(result.grid.height_px) + ", its coverage " +
                     coverage.path.string() + " is " + std::to_string(coverage.grid.width_px) +
                     " x " + std::to_string(coverage.grid.height_px));
  }
  try {
    evaluation.measures = MeasureDome(result, coverage.values, inputs);
  } catch (const InputError& e) {
    throw InputError(file.string() + " against " + truth_file.string() + ": " + e.what());
  }
  return evaluation;
}

// report.json's "seams" (written by skydome run): absent or null gives nullopt; a report that is
// there but not JSON, or seams of the wrong shape, is bad input.
std::optional<SeamEvaluation> ReadSeams(const fs::path& report_path) {
  std::error_code ec;
  if (!fs::is_regular_file(report_path, ec)) return std::nullopt;
  const json report = ParseJsonFile(report_path);
  if (!report.is_object() || !report.contains("seams") || report["seams"].is_null()) {
    return std::nullopt;
  }
  try {
    const json& seams = report.at("seams");
    SeamEvaluation out;
    const auto rms = [&](const char* key) -> std::optional<double> {
      const json& s = seams.at(key);
      if (s.is_null() || s.at("rms_relative").is_null()) return std::nullopt;
      return s.at("rms_relative").get<double>();
    };
    out.uncorrected = rms("uncorrected");
    out.corrected = rms("corrected");
    if (!seams.at("uncorrected").is_null()) {
      out.pixels = seams["uncorrected"].at("pixels").get<long long>();
      out.solid_angle_sr = seams["uncorrected"].at("solid_angle_sr").get<double>();
    }
    return out;
  } catch (const json::exception& e) {
    throw InputError(Where(report_path, "seams") + ": " + e.what());
  }
}

}  // namespace

Evaluation EvaluateResult(const fs::path& truth_dir_in, const fs::path& result_dir,
                          const EvaluationOptions& options) {
  // "DIR/truth/" names the same folder as "DIR/truth": its parent is DIR either way.
  const fs::path truth_dir =
      truth_dir_in.has_filename() ? truth_dir_in : truth_dir_in.parent_path();
  Evaluation evaluation;
  evaluation.truth_dir = truth_dir;
  evaluation.result_dir = result_dir;
  evaluation.sun_exclusion_deg = options.sun_exclusion_deg;

  const TruthFile truth = ReadTruthFile(truth_dir);
  evaluation.relative_to_truth = truth.relative_to_truth;
  std::error_code ec;
  if (!fs::is_directory(result_dir, ec)) {
    throw InputError(result_dir.string() + ": result folder not found");
  }

  const fs::path masks_dir = result_dir / "masks";
  const std::vector<std::pair<std::string, fs::path>> dome_files = {
      {"corrected", result_dir / "dome.exr"},
      {"model", result_dir / "dome_model.exr"},
      {"uncorrected", result_dir / "dome_uncorrected.exr"}};
  bool any_dome = false;
  for (const auto& [name, file] : dome_files) any_dome = any_dome || fs::exists(file, ec);
  const bool has_masks = fs::is_directory(masks_dir, ec);
  if (!any_dome && !has_masks) {
    throw InputError(result_dir.string() +
                     ": holds neither dome.exr, dome_model.exr, dome_uncorrected.exr nor masks/");
  }

  if (has_masks) {
    fs::path segment_dir = truth_dir.parent_path();
    if (segment_dir.empty()) segment_dir = ".";
    evaluation.masks = EvaluateMasks(truth, segment_dir / "segment.json", masks_dir,
                                     evaluation.warnings);
  } else {
    evaluation.warnings.push_back(masks_dir.string() +
                                  " not found: the mask measures are left out");
  }

  evaluation.seams = ReadSeams(result_dir / "report.json");
  if (any_dome) {
    const Dome truth_dome = ReadDomeExr(truth.dome);
    evaluation.sun_dir_enu = SunDirection(truth);
    const Coverage coverage = ReadCoverage(result_dir / "coverage.exr");
    DomeMeasureInputs inputs;
    inputs.truth = &truth_dome;
    inputs.relative_to_truth = truth.relative_to_truth;
    inputs.sun_dir_enu = evaluation.sun_dir_enu;
    inputs.sun_exclusion_deg = options.sun_exclusion_deg;
    for (const auto& [name, file] : dome_files) {
      if (!fs::exists(file, ec)) {
        evaluation.warnings.push_back(file.string() + " not found: its measures are left out");
        continue;
      }
      DomeEvaluation dome = EvaluateDomeFile(name, file, coverage, truth.dome, inputs);
      if (!dome.measures.observed) {
        evaluation.warnings.push_back(coverage.path.string() +
                                      ": no direction of the hemisphere is observed; " + name +
                                      " has no rmse_rel_observed");
      }
      if (name == "corrected") evaluation.corrected = std::move(dome);
      if (name == "model") evaluation.model = std::move(dome);
      if (name == "uncorrected") evaluation.uncorrected = std::move(dome);
    }
  } else {
    evaluation.warnings.push_back(result_dir.string() +
                                  " holds no dome file: the dome and irradiance measures are left "
                                  "out");
  }
  return evaluation;
}

}  // namespace skydome
