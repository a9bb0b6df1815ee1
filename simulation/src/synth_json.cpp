// The JSON of `skydome synth`: manifest pieces and the record of every option in truth.json.
#include "synth_json.hpp"

#include <fstream>

#include "skydome/core/error.hpp"
#include "skydome/simulation/renderer.hpp"

namespace skydome::synth {

namespace fs = std::filesystem;

json Vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json Arr(const std::array<double, 3>& v) { return json::array({v[0], v[1], v[2]}); }
json Quat(const Eigen::Quaterniond& q) { return json::array({q.w(), q.x(), q.y(), q.z()}); }

json PoseJson(const Pose& p) {
  return {{"position", Vec(p.C_world)}, {"rotation_wxyz", Quat(p.R_world_from_camera.normalized())}};
}

json CameraJson(const RigCamera& cam, const SensorOptions& sensor, const std::string& flat_field_file) {
  const auto& k = cam.intrinsics;
  json j = {{"model", ToString(k.model)},
            {"width", k.width_px},
            {"height", k.height_px},
            {"bit_depth", sensor.bit_depth},
            {"flat_field", flat_field_file},
            {"white_balance", Arr(sensor.white_balance)}};
  if (k.model != CameraModel::kEquirectangular) {
    j["fx"] = k.fx_px;
    j["fy"] = k.fy_px;
    j["cx"] = k.cx_px;
    j["cy"] = k.cy_px;
    j["distortion"] = k.distortion;
  }
  return j;
}

json LabelLegend() {
  json legend = json::array();
  for (int v = 0; v <= static_cast<int>(TruthLabel::kOther); ++v) {
    const auto l = static_cast<TruthLabel>(v);
    legend.push_back({{"value", v}, {"name", ToString(l)}, {"contract_sky", IsSkyInContract(l)}});
  }
  return legend;
}

json OptionsJson(const SynthOptions& o) {
  json sky = {{"grid", {o.sky.grid.width_px, o.sky.grid.height_px}},
              {"angstrom_turbidity", o.sky.atmosphere.angstrom_turbidity},
              {"angstrom_exponent", o.sky.atmosphere.angstrom_exponent},
              {"ozone_column_du", o.sky.atmosphere.ozone_column_du},
              {"surface_pressure_hpa", o.sky.atmosphere.surface_pressure_hpa},
              {"ground_albedo", o.sky.atmosphere.ground_albedo},
              {"sun_angular_diameter_deg", o.sky.sun_disk.angular_diameter_deg},
              {"sun_limb_darkening_u", o.sky.sun_disk.limb_darkening_u}};
  if (o.sky.clouds) {
    const auto& c = *o.sky.clouds;
    sky["clouds"] = {{"cover", c.cover},
                     {"height_m", c.height_m},
                     {"feature_size_m", c.feature_size_m},
                     {"octaves", c.octaves},
                     {"seed", c.seed},
                     {"optical_depth_max", c.optical_depth_max},
                     {"optical_depth_floor", c.optical_depth_floor},
                     {"asymmetry", c.asymmetry}};
  } else {
    sky["clouds"] = nullptr;
  }
  const auto& s = o.sensor;
  json sensor = {{"bit_depth", s.bit_depth},
                 {"full_well_e", s.full_well_e},
                 {"gain_e_per_dn", s.gain_e_per_dn},
                 {"read_noise_e", s.read_noise_e},
                 {"shot_noise", s.shot_noise},
                 {"radiance_to_electrons", Arr(s.radiance_to_electrons)},
                 {"white_balance", Arr(s.white_balance)},
                 {"vignetting",
                  {{"enabled", s.vignetting.enabled},
                   {"strength", s.vignetting.strength},
                   {"corner_angle_deg", s.vignetting.corner_angle_deg}}},
                 {"bloom", {{"enabled", s.bloom.artifact.enabled}, {"strength", s.bloom.artifact.strength},
                            {"sigma_px", s.bloom.sigma_px}}},
                 {"smear", {{"enabled", s.smear.artifact.enabled}, {"strength", s.smear.artifact.strength}}},
                 {"flare",
                  {{"veil", {{"enabled", s.flare.veil.enabled}, {"strength", s.flare.veil.strength}}},
                   {"veil_exponent", s.flare.veil_exponent},
                   {"veil_scene", {{"enabled", s.flare.veil_scene.enabled}, {"strength", s.flare.veil_scene.strength}}},
                   {"glare", {{"enabled", s.flare.glare.enabled}, {"strength", s.flare.glare.strength}}},
                   {"glare_radius_px", s.flare.glare_radius_px},
                   {"sun_visibility",
                    "the sun's part of veil and glare is scaled by the share of the sun disk visible from the camera "
                    "centre (images[].sun_visible_fraction)"}}}};
  const auto& st = o.street;
  json street = {{"street_width_m", st.street_width_m},
                 {"sidewalk_width_m", st.sidewalk_width_m},
                 {"street_length_m", st.street_length_m},
                 {"street_heading_deg", st.street_heading_deg},
                 {"min_building_height_m", st.min_building_height_m},
                 {"max_building_height_m", st.max_building_height_m},
                 {"trees", st.trees},
                 {"cars", st.cars},
                 {"cables", st.cables},
                 {"crane", st.crane},
                 {"seed", st.seed}};
  // Only a street with glass facades records them: the other presets' truth.json stay as they were.
  if (st.curtain_wall_probability > 0 || o.window_normal_reflectance != SynthOptions{}.window_normal_reflectance) {
    street["glass_facades"] = {{"curtain_wall_probability", st.curtain_wall_probability},
                               {"curtain_mullion_m", st.curtain_mullion_m},
                               {"curtain_spandrel_m", st.curtain_spandrel_m},
                               {"curtain_recess_m", st.curtain_recess_m},
                               {"window_normal_reflectance", o.window_normal_reflectance},
                               {"min_wall_albedo", st.min_wall_albedo},
                               {"max_wall_albedo", st.max_wall_albedo},
                               {"bright_wall_probability", st.bright_wall_probability}};
  }
  return {{"preset", o.preset},
          {"size", ToString(o.size)},
          {"seed", o.seed},
          {"time", o.time.ToIso8601()},
          {"origin", {{"lat", o.origin.lat_deg}, {"lon", o.origin.lon_deg}, {"height", o.origin.height_m}}},
          {"city_file", o.city_file.string()},
          {"sky_exr", o.sky_exr.string()},
          {"street", street},
          {"trajectory",
           {{"speed_mps", o.trajectory.speed_mps},
            {"start_along_m", o.trajectory.start_along_m},
            {"length_m", o.trajectory.length_m},
            {"lane_offset_m", o.trajectory.lane_offset_m},
            {"seed", o.trajectory.seed}}},
          {"rig",
           {{"width_px", o.rig.width_px},
            {"height_px", o.rig.height_px},
            {"horizontal_fov_deg", o.rig.horizontal_fov_deg},
            {"k1", o.rig.k1},
            {"k2", o.rig.k2},
            {"mount_height_m", o.rig.mount_height_m},
            {"equirectangular", o.rig.equirectangular}}},
          {"shots",
           {{"interval_s", o.shots.interval_s},
            {"max_epochs", o.shots.max_epochs},
            {"seed", o.shots.seed},
            {"pose_errors",
             {{"attitude_sigma_deg", o.shots.pose_errors.attitude_sigma_deg},
              {"position_sigma_m", o.shots.pose_errors.position_sigma_m},
              {"seed", o.shots.pose_errors.seed}}}}},
          {"lidar",
           {{"multi_beam", o.lidar.use_multi_beam},
            {"profiler", o.lidar.use_profiler},
            {"multi_beam_azimuth_step_deg", o.lidar.multi_beam.azimuth_step_deg},
            {"profiler_line_rate_hz", o.lidar.profiler.line_rate_hz},
            {"profiler_angle_step_deg", o.lidar.profiler.angle_step_deg},
            {"range_noise_m", o.lidar.range_noise_m},
            {"seed", o.lidar.seed}}},
          {"given_city_model",
           {{"max_height_error_m", o.given.max_height_error_m},
            {"dropped_buildings", o.given.dropped_buildings},
            {"seed", o.given.seed}}},
          {"sky", sky},
          {"sensor", sensor},
          {"render", {{"samples_per_pixel", o.samples_per_pixel}, {"bounces", o.bounces}}},
          {"files",
           {{"write_ply", o.write_ply},
            {"write_previews", o.write_previews},
            {"compact_flat_field", o.compact_flat_field}}},
          {"exposure", {{"quantile", o.exposure_quantile}, {"target_dn", o.exposure_target_dn}, {"gain", o.gain}}}};
}

void WriteJson(const std::filesystem::path& path, const json& j) {
  fs::create_directories(path.parent_path());
  std::ofstream f(path);
  f << j.dump(2) << "\n";
  if (!f) throw ProcessingError(path.string() + ": cannot write");
}

}  // namespace skydome::synth
