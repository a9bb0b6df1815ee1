// The light simulation's inputs from a synthetic segment: its true world rebuilt from
// truth/truth.json through the synthesizer's own code path (synth::BuildWorld), truth.json's sun,
// the truth dome and the relative_to_truth factors.
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "skydome/core/error.hpp"
#include "skydome/simulation/street_light.hpp"
#include "skydome/simulation/synth_presets.hpp"
#include "skydome/sky/dome_io.hpp"
#include "synth_world.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// truth.json, parsed, with lookups that name the file and the key when they fail.
class TruthFile {
 public:
  explicit TruthFile(const fs::path& segment_dir) : path_(segment_dir / "truth" / "truth.json") {
    std::ifstream f(path_);
    if (!f) throw InputError(path_.string() + ": missing or unreadable (is this a `skydome synth` segment?)");
    try {
      root_ = json::parse(f);
    } catch (const json::exception& e) {
      throw InputError(path_.string() + ": not valid JSON: " + e.what());
    }
  }

  const json& At(const std::string& dotted) const {
    const json* j = &root_;
    std::stringstream ss(dotted);
    std::string key;
    while (std::getline(ss, key, '.')) {
      if (!j->is_object() || !j->contains(key)) throw InputError(path_.string() + ": no key '" + dotted + "'");
      j = &(*j)[key];
    }
    return *j;
  }
  double Number(const std::string& key) const {
    const json& j = At(key);
    if (!j.is_number() || !std::isfinite(j.get<double>())) {
      throw InputError(path_.string() + ": '" + key + "' is not a finite number");
    }
    return j.get<double>();
  }
  std::string Text(const std::string& key) const {
    const json& j = At(key);
    if (!j.is_string()) throw InputError(path_.string() + ": '" + key + "' is not a string");
    return j.get<std::string>();
  }
  std::uint64_t Unsigned(const std::string& key) const {
    const json& j = At(key);
    if (!j.is_number_integer() || (j.is_number_integer() && !j.is_number_unsigned() && j.get<std::int64_t>() < 0)) {
      throw InputError(path_.string() + ": '" + key + "' is not an unsigned integer");
    }
    return j.get<std::uint64_t>();
  }
  Eigen::Vector3d Vec3(const std::string& key) const {
    const json& j = At(key);
    if (!j.is_array() || j.size() != 3) throw InputError(path_.string() + ": '" + key + "' is not 3 numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      if (!j[i].is_number() || !std::isfinite(j[i].get<double>())) {
        throw InputError(path_.string() + ": '" + key + "' is not 3 finite numbers");
      }
      v[i] = j[i].get<double>();
    }
    return v;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  json root_;
};

/// A recorded option must be what the preset rebuilds, else the world would not be the one rendered.
void Expect(const TruthFile& t, const std::string& key, double rebuilt) {
  const double recorded = t.Number(key);
  if (std::abs(recorded - rebuilt) > 1e-9 * std::max(1.0, std::abs(rebuilt))) {
    std::ostringstream m;
    m << t.path().string() << ": '" << key << "' is " << recorded << " but its preset rebuilds " << rebuilt
      << ": the segment was made by another version of synth, its world cannot be rebuilt";
    throw InputError(m.str());
  }
}

SynthOptions RebuildOptions(const TruthFile& t, const fs::path& segment_dir) {
  SynthOptions o;
  try {
    o = SynthOptions::FromPreset(t.Text("options.preset"), ParseSynthSize(t.Text("options.size")),
                                 t.Unsigned("options.seed"));
  } catch (const InputError& e) {
    throw InputError(t.path().string() + ": options: " + e.what());
  }
  o.origin = Geodetic{t.Number("options.origin.lat"), t.Number("options.origin.lon"), t.Number("options.origin.height")};
  const auto& st = o.street;
  for (const auto& [key, value] : std::vector<std::pair<std::string, double>>{
           {"street_width_m", st.street_width_m},
           {"sidewalk_width_m", st.sidewalk_width_m},
           {"street_length_m", st.street_length_m},
           {"street_heading_deg", st.street_heading_deg},
           {"min_building_height_m", st.min_building_height_m},
           {"max_building_height_m", st.max_building_height_m},
           {"trees", double(st.trees)},
           {"cars", double(st.cars)},
           {"cables", double(st.cables)}}) {
    Expect(t, "options.street." + key, value);
  }
  if (t.Unsigned("options.street.seed") != st.seed) {
    throw InputError(t.path().string() + ": 'options.street.seed' is not what its preset and seed rebuild");
  }
  Expect(t, "options.trajectory.length_m", o.trajectory.length_m);
  Expect(t, "options.trajectory.start_along_m", o.trajectory.start_along_m);
  Expect(t, "options.trajectory.lane_offset_m", o.trajectory.lane_offset_m);
  Expect(t, "options.rig.mount_height_m", o.rig.mount_height_m);

  const std::string city = t.Text("options.city_file");
  if (!city.empty()) {
    // Made with --city: the recorded file, else the copy synth put in the segment.
    fs::path file = city;
    if (!fs::is_regular_file(file)) file = segment_dir / "city" / ("given" + fs::path(city).extension().string());
    if (!fs::is_regular_file(file)) {
      throw InputError(t.path().string() + ": the segment was made with --city " + city +
                       "; neither that file nor " + file.string() + " exists, so its world cannot be rebuilt");
    }
    o.city_file = file;
  }
  return o;
}

}  // namespace

LightWorld LoadSegmentLightWorld(const fs::path& segment_dir, Eigen::Vector3d* centre_enu,
                                 Eigen::Vector2d* street_axis_enu) {
  const TruthFile t(segment_dir);
  const SynthOptions o = RebuildOptions(t, segment_dir);
  const synth::World world = synth::BuildWorld(o, EnuFrame(o.origin));

  // The rebuilt drive must pass where the truth dome was seen from (the segment's centre).
  const VehicleState mid = world.trajectory.At(0.5 * world.trajectory.duration_s());
  const Eigen::Vector3d observer = t.Vec3("dome.observer_enu");
  if ((mid.position_enu + Eigen::Vector3d(0, 0, o.rig.mount_height_m) - observer).norm() > 0.01) {
    throw InputError(t.path().string() + ": 'dome.observer_enu' is not the rebuilt trajectory's centre: the world "
                     "rebuilt from the options is not the segment's");
  }
  if (centre_enu) *centre_enu = mid.position_enu;
  if (street_axis_enu) {
    const double h = mid.heading_deg * std::numbers::pi / 180;
    *street_axis_enu = Eigen::Vector2d(std::sin(h), std::cos(h));
  }

  LightWorld w;
  w.mesh = world.scene.mesh;
  w.triangle_material = world.scene.triangle_material;
  w.materials = world.scene.materials;
  const Eigen::Vector3d sun = t.Vec3("sun.direction_enu");
  if (!(sun.norm() > 0)) throw InputError(t.path().string() + ": 'sun.direction_enu' is zero");
  w.sun_direction_enu = sun.normalized();
  w.sun_irradiance_rgb = t.Vec3("sun.direct_irradiance_rgb");
  if (w.sun_irradiance_rgb.minCoeff() < 0) {
    throw InputError(t.path().string() + ": 'sun.direct_irradiance_rgb' is negative");
  }
  const double diameter_deg = t.Number("options.sky.sun_angular_diameter_deg");
  if (!(diameter_deg > 0 && diameter_deg <= 10)) {
    throw InputError(t.path().string() + ": 'options.sky.sun_angular_diameter_deg' is outside (0, 10]");
  }
  w.sun_angular_radius_rad = 0.5 * diameter_deg * std::numbers::pi / 180;
  std::ostringstream d;
  if (o.city_file.empty()) {
    d << "the procedural street of preset " << o.preset << ", size " << ToString(o.size) << ", seed " << o.seed;
  } else {
    d << "the city model " << o.city_file.string() << " (segment made with --city), ground at "
      << mid.position_enu.z() << " m";
  }
  d << " (" << w.mesh.triangles.size() << " triangles)";
  if (!t.Text("options.sky_exr").empty()) {
    d << "; sky given by --sky-exr: truth.json's direct irradiance is the simulated sun's";
  }
  w.description = d.str();
  return w;
}

NamedDome LoadTruthDome(const fs::path& segment_dir) {
  const fs::path file = segment_dir / "truth" / "dome.exr";
  if (!fs::is_regular_file(file)) throw InputError(file.string() + ": no truth dome");
  return NamedDome{"truth", ReadDomeExr(file), {1.0, 1.0, 1.0}, file.string()};
}

std::array<double, 3> LoadRelativeToTruth(const fs::path& segment_dir) {
  const TruthFile t(segment_dir);
  const Eigen::Vector3d f = t.Vec3("relative_to_truth");
  if (!(f.minCoeff() > 0)) throw InputError(t.path().string() + ": 'relative_to_truth' must be > 0");
  return {f.x(), f.y(), f.z()};
}

StreetLightResult SimulateStreetLight(const fs::path& segment_dir, const std::vector<NamedDome>& domes,
                                      const StreetLightOptions& options) {
  options.Check();
  Eigen::Vector3d centre;
  Eigen::Vector2d axis;
  const LightWorld world = LoadSegmentLightWorld(segment_dir, &centre, &axis);
  std::vector<NamedDome> all;
  all.reserve(domes.size() + 1);
  all.push_back(LoadTruthDome(segment_dir));
  all.insert(all.end(), domes.begin(), domes.end());
  const std::vector<LightProbe> probes = ChooseStreetProbes(world, centre, axis, options.threads);
  return SimulateLight(world, probes, all, options);
}

}  // namespace skydome
