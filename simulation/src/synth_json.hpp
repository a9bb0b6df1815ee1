#pragma once
// Internal to segment_synthesizer.cpp: JSON pieces of the manifest and of truth.json.
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "skydome/core/pose.hpp"
#include "skydome/simulation/rig.hpp"
#include "skydome/simulation/synth_presets.hpp"

namespace skydome::synth {

using nlohmann::json;

json Vec(const Eigen::Vector3d& v);
json Arr(const std::array<double, 3>& v);
json Quat(const Eigen::Quaterniond& q);
/// {"position": C, "rotation_wxyz": R_world_from_camera}.
json PoseJson(const Pose& p);
/// A manifest `cameras` entry; its flat-field is calib/<name>_flat.exr.
json CameraJson(const RigCamera& cam, const SensorOptions& sensor, const std::string& flat_field_file);
/// Value, name and contract sky / not-sky of every TruthLabel.
json LabelLegend();
/// Every option of the segment, the seeds of its sub-models included.
json OptionsJson(const SynthOptions& o);
/// Pretty-printed, folders created. Throws ProcessingError naming the file.
void WriteJson(const std::filesystem::path& path, const json& j);

}  // namespace skydome::synth
