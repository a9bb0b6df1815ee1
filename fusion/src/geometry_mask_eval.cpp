#include "skydome/fusion/geometry_mask_eval.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>

#include "skydome/core/camera.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/segment_images.hpp"
#include "skydome/segmentation/camera_mask_inputs.hpp"
#include "skydome/segmentation/horizon.hpp"

namespace skydome {

MaskScore& MaskScore::operator+=(const MaskScore& o) {
  evaluated += o.evaluated;
  truth_sky += o.truth_sky;
  false_sky += o.false_sky;
  missed_sky += o.missed_sky;
  return *this;
}

MaskScore ScoreSkyMask(std::span<const std::uint8_t> labels, std::span<const std::uint8_t> truth_sky,
                       std::span<const std::uint8_t> evaluate) {
  if (labels.size() != truth_sky.size() || labels.size() != evaluate.size()) {
    throw InputError("ScoreSkyMask: " + std::to_string(labels.size()) + " labels, " +
                     std::to_string(truth_sky.size()) + " truth values, " + std::to_string(evaluate.size()) +
                     " evaluation flags");
  }
  MaskScore s;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!evaluate[i]) continue;
    ++s.evaluated;
    const bool truth = truth_sky[i] != 0, taken = labels[i] != 0;
    s.truth_sky += truth ? 1 : 0;
    s.false_sky += (taken && !truth) ? 1 : 0;
    s.missed_sky += (truth && !taken) ? 1 : 0;
  }
  return s;
}

namespace {

Pose PoseFromJson(const nlohmann::json& j, const std::string& where) {
  const auto& p = j.at("position");
  const auto& q = j.at("rotation_wxyz");
  return MakePose(q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>(), q.at(3).get<double>(),
                  Eigen::Vector3d(p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()), where);
}

}  // namespace

std::vector<SyntheticTruthImage> ReadSyntheticTruth(const std::filesystem::path& segment_folder) {
  const auto path = segment_folder / "truth" / "truth.json";
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot be opened");
  std::vector<SyntheticTruthImage> out;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto& images = j.at("images");
    for (std::size_t i = 0; i < images.size(); ++i) {
      const auto& e = images.at(i);
      SyntheticTruthImage t;
      t.file = e.at("file").get<std::string>();
      t.true_pose = PoseFromJson(e.at("true_pose"), path.string() + ": images[" + std::to_string(i) + "]");
      t.labels_sky = segment_folder / "truth" / e.at("labels_sky").get<std::string>();
      out.push_back(std::move(t));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": " + e.what());
  }
  return out;
}

std::vector<std::uint8_t> AboveHorizon(const CameraSpec& spec, const Pose& pose, double horizon_deg) {
  const Camera camera = Camera::Create(spec.intrinsics, "cameras." + spec.name);
  std::vector<Eigen::Vector3f> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  for (auto& r : rays) r = (pose.R_world_from_camera.cast<float>() * r).eval();
  const std::vector<float> elevation = ElevationsDeg(rays, valid);
  std::vector<std::uint8_t> above(elevation.size(), 0);
  for (std::size_t i = 0; i < above.size(); ++i) above[i] = elevation[i] >= horizon_deg ? 1 : 0;
  return above;
}

SkyMask ComputeImageColourMask(const SegmentManifest& manifest, const ImageEntry& image,
                               const FlatField* flat_field, const SkyMaskOptions& options,
                               std::vector<std::uint8_t>* overexposed, LinearImage* radiance_out) {
  const CameraSpec& spec = manifest.cameras.at(image.camera);
  const RawImage raw = ReadImage(image.path, ReadOptionsFor(spec));
  const LinearImage radiance = ToRelativeRadiance(raw, ExposureFor(spec, image), flat_field);
  MaskInputs inputs = MaskInputsFor(spec, image, raw.stored_type, flat_field);
  const Camera camera = Camera::Create(spec.intrinsics, "cameras." + spec.name);
  std::vector<Eigen::Vector3f> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  for (auto& r : rays) r = (image.pose.R_world_from_camera.cast<float>() * r).eval();
  const std::vector<float> elevation = ElevationsDeg(rays, valid);
  inputs.elevation_deg = elevation;
  if (overexposed != nullptr) {
    overexposed->assign(radiance.saturated.size(), 0);
    for (std::size_t i = 0; i < radiance.saturated.size(); ++i) (*overexposed)[i] = radiance.saturated[i] != 0;
  }
  SkyMask mask = ComputeColourSkyMask(radiance, inputs, options);
  if (radiance_out != nullptr) *radiance_out = radiance;
  return mask;
}

std::vector<std::uint8_t> ReadLabelPng(const std::filesystem::path& path, int width_px, int height_px) {
  const cv::Mat m = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (m.empty() || m.type() != CV_8UC1) throw InputError(path.string() + ": not an 8-bit one-channel PNG");
  if (m.cols != width_px || m.rows != height_px) {
    throw InputError(path.string() + ": " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
                     " where " + std::to_string(width_px) + "x" + std::to_string(height_px) + " was expected");
  }
  return std::vector<std::uint8_t>(m.datastart, m.dataend);
}

}  // namespace skydome
