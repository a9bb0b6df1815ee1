// `skydome synth`: the world, the sky, the rig along the trajectory, each image rendered and
// exposed, the lidar scanned, the city model derived, and every file written with its truth.
#include "skydome/simulation/segment_synthesizer.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "skydome/core/camera.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/staged_folder.hpp"
#include "skydome/lidar/las_writer.hpp"
#include "skydome/simulation/citygml_writer.hpp"
#include "skydome/simulation/obj_writer.hpp"
#include "skydome/simulation/ply_writer.hpp"
#include "skydome/simulation/render_sky.hpp"
#include "skydome/simulation/renderer.hpp"
#include "skydome/simulation/sensor_io.hpp"
#include "skydome/simulation/street_scene_city.hpp"
#include "skydome/simulation/sun_visibility.hpp"
#include "skydome/simulation/truth_files.hpp"
#include "synth_city.hpp"
#include "synth_crs.hpp"
#include "synth_json.hpp"
#include "synth_sky.hpp"
#include "synth_time.hpp"
#include "synth_world.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using synth::AddSeconds;
using synth::Arr;
using synth::LabelLegend;
using synth::OptionsJson;
using synth::PoseJson;
using synth::Quat;
using synth::Vec;
using synth::WriteJson;

using synth::BuildWorld;
using synth::World;

/// The renderer's sky: the true sky, or the given dome lit by the true sky's sun, its direct
/// irradiance scaled by the ratio of the domes' horizontal irradiances (green), which keeps the
/// true sky's balance of sun and sky in the given dome's units.
std::shared_ptr<const RenderSky> MakeRenderSky(const SynthOptions& o, const TrueSky& sky, std::optional<Dome> given) {
  if (!given) return std::make_shared<TrueSkyLight>(sky);
  const double e_given = synth::HorizontalIrradiance(*given).y();
  const double e_true = synth::HorizontalIrradiance(sky.dome()).y();
  const double scale = e_true > 0 ? e_given / e_true : 0.0;
  const Eigen::Vector3d sun = sky.sun_direction_enu().normalized();
  const Eigen::Vector3d direct =
      sun.z() > 0 ? Eigen::Vector3d(scale * sky.DirectIrradianceRgb()) : Eigen::Vector3d::Zero();
  return std::make_shared<synth::GivenDomeSky>(std::move(*given), sun, direct, o.sky.sun_disk);
}

/// `images/<camera>_<epoch>.png`, the image's path in the segment.
std::string ImageFile(const RigCamera& camera, const ImageShot& shot) {
  char stem[96];
  std::snprintf(stem, sizeof stem, "%s_%03zu", camera.name.c_str(), shot.epoch);
  return std::string("images/") + stem + ".png";
}

/// A user's model has no solids: a camera centre is taken as inside a building when most steep
/// rays from it cross the model's surfaces an odd number of times (CityInsideShare), or below
/// the ground plane.
void CheckCamerasOutsideCity(const RayScene& scene, const World& world, const fs::path& file,
                             const std::vector<RigCamera>& rig, const std::vector<ImageShot>& shots) {
  constexpr double kInsideShare = 2.0 / 3.0;
  for (const ImageShot& shot : shots) {
    const Eigen::Vector3d& c = shot.true_pose.C_world;
    std::ostringstream where;
    where << "--city " << file.string() << ": camera '" << rig.at(shot.camera).name << "' of image "
          << ImageFile(rig.at(shot.camera), shot) << " at ENU (" << c.x() << ", " << c.y() << ", " << c.z() << ") m";
    if (c.z() <= world.ground_z_m) throw InputError(where.str() + " is below the ground (z " +
                                                    std::to_string(world.ground_z_m) + " m)");
    const double share = CityInsideShare(scene, c);
    if (share >= kInsideShare) {
      where << " is inside a building of the model (" << std::lround(100 * share)
            << " % of the upward rays from it cross its surfaces an odd number of times)";
      throw InputError(where.str());
    }
  }
}

std::vector<std::uint8_t> LabelBytes(const RenderedImage& r, bool contract_sky) {
  std::vector<std::uint8_t> out(r.label.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = contract_sky ? (IsSkyInContract(r.label[i]) ? 255 : 0) : static_cast<std::uint8_t>(r.label[i]);
  }
  return out;
}

std::vector<float> DnAsFloat(const SensorOutput& s) { return std::vector<float>(s.dn.begin(), s.dn.end()); }

class Synthesizer {
 public:
  Synthesizer(const SynthOptions& o, const fs::path& dir) : o_(o), dir_(dir), frame_(o.origin) {}

  SynthSummary Run() {
    std::optional<Dome> given_sky;  // read first: a bad file fails before any work
    if (!o_.sky_exr.empty()) given_sky = synth::ReadSkyExr(o_.sky_exr);
    const World world = BuildWorld(o_, frame_);
    const Trajectory& trajectory = world.trajectory;
    const std::vector<RigCamera> rig = MakeRig(o_.rig);
    const std::vector<ImageShot> shots = PlanShots(trajectory, rig, o_.shots);
    const RayScene ray_scene = MakeRayScene(world.scene);
    if (world.city)
      CheckCamerasOutsideCity(ray_scene, world, o_.city_file, rig, shots);
    else
      CheckCamerasOutsideBuildings(world.scene, rig, shots);

    // The truth dome is the sky seen from the segment's centre, at the cameras' height.
    observer_ = trajectory.At(0.5 * trajectory.duration_s()).position_enu;
    observer_.z() += o_.rig.mount_height_m;
    TrueSkyOptions sky_options = o_.sky;
    sky_options.threads = o_.threads;
    sky_options.atmosphere.ground_altitude_m = std::max(0.0, o_.origin.height_m);
    const TrueSky sky = TrueSky::ForSiteAndTime(sky_options, o_.origin, o_.time, observer_);
    const std::shared_ptr<const RenderSky> render_sky = MakeRenderSky(o_, sky, std::move(given_sky));
    crs_ = synth::ChooseCrs(o_.origin);

    summary_.crs = crs_.ToString();
    const ZenithAzimuth sun = ZenithAzimuthFromEnu(sky.sun_direction_enu());
    summary_.sun_zenith_deg = sun.zenith_rad * 180.0 / M_PI;
    summary_.sun_azimuth_deg = sun.azimuth_rad * 180.0 / M_PI;
    summary_.relative_to_truth = RelativeToRadiance(o_.sensor);

    json images = RenderImages(world.scene, ray_scene, render_sky, rig, shots);
    json geometry = WriteGeometry(world, ray_scene, trajectory);
    WriteManifest(rig, images, geometry);
    const auto* given = dynamic_cast<const synth::GivenDomeSky*>(render_sky.get());
    WriteTruth(sky, given ? given->dome() : sky.dome(), images);
    return summary_;
  }

 private:
  json RenderImages(const StreetScene& scene, const RayScene& ray_scene, const std::shared_ptr<const RenderSky>& sky,
                    const std::vector<RigCamera>& rig, const std::vector<ImageShot>& shots) {
    const StreetRenderer renderer(scene.mesh, scene.triangle_material, scene.materials, sky);
    RenderOptions ro;
    ro.samples_per_pixel = o_.samples_per_pixel;
    ro.bounces = o_.bounces;
    ro.window_normal_reflectance = o_.window_normal_reflectance;
    ro.seed = o_.seed;
    ro.threads = o_.threads;
    json images = json::array();
    std::map<std::string, bool> flat_written;
    for (std::size_t i = 0; i < shots.size(); ++i) {
      const ImageShot& shot = shots[i];
      const RigCamera& rc = rig[shot.camera];
      const Camera camera = Camera::Create(rc.intrinsics, "cameras." + rc.name);
      const RenderedImage r = renderer.Render(camera, shot.true_pose, ro, i);
      const LinearRadianceImage linear = AsLinearRadiance(r);
      const double exposure_s = ChooseExposure(linear, o_.gain, o_.sensor, o_.exposure_quantile, o_.exposure_target_dn);
      const SunVisibility sun = SunVisibleFrom(ray_scene, shot.true_pose.C_world, *sky);
      const SensorOutput s = Expose(linear, exposure_s, o_.gain,
                                    LensSunContext(*sky, camera, shot.true_pose, sun.fraction, o_.seed, i), o_.sensor);

      const std::string file = ImageFile(rc, shot);
      const std::string stem = fs::path(file).stem().string();
      WriteStoredImagePng((dir_ / file).string(), s);
      const std::string flat_file = FlatFieldFile(rc);
      if (!flat_written[flat_file]) {
        fs::create_directories(dir_ / "calib");
        if (o_.compact_flat_field)
          WriteFlatFieldHalfExr((dir_ / flat_file).string(), s.flat_field);
        else
          WriteFlatFieldExr((dir_ / flat_file).string(), s.flat_field);
        flat_written[flat_file] = true;
      }
      WriteLabelPng(dir_ / "truth/labels" / file, r.width_px, r.height_px, LabelBytes(r, false));
      WriteLabelPng(dir_ / "truth/labels_sky" / file, r.width_px, r.height_px, LabelBytes(r, true));
      const double white = 0.5 * ((1 << o_.sensor.bit_depth) - 1);
      if (o_.write_previews)
        WritePreviewPng(dir_ / "truth/previews" / (stem + ".png"), s.width_px, s.height_px, DnAsFloat(s), white);

      std::size_t sky_pixels = 0;
      for (const auto l : r.label) sky_pixels += IsSkyInContract(l) ? 1 : 0;
      json entry = {{"file", file},
                    {"camera", rc.name},
                    {"time", AddSeconds(o_.time, shot.time_s).ToIso8601()},
                    {"position", Vec(shot.given_pose.C_world)},
                    {"rotation_wxyz", Quat(shot.given_pose.R_world_from_camera.normalized())},
                    {"exposure_s", exposure_s},
                    {"gain", o_.gain}};
      json truth = {{"file", file},
                    {"labels", "labels/" + file},
                    {"labels_sky", "labels_sky/" + file},
                    {"time_s", shot.time_s},
                    {"true_pose", PoseJson(shot.true_pose)},
                    {"given_pose", PoseJson(shot.given_pose)},
                    {"veil_relative", Arr(s.veil_relative)},
                    {"veil_dn", Arr(s.veil_dn)},
                    {"relative_to_truth", Arr(s.relative_to_radiance)},
                    {"sun_in_view", r.sun_in_view},
                    {"sun_visible", sun.centre_visible},
                    {"sun_visible_fraction", sun.fraction},
                    {"sun_angle_to_axis_deg", r.sun_angle_to_axis_deg},
                    {"sky_pixels", sky_pixels}};
      if (r.sun_in_view) truth["sun_pixel"] = {r.sun_pixel.x(), r.sun_pixel.y()};
      image_truth_.push_back(truth);
      images.push_back(entry);
    }
    summary_.images = shots.size();
    return images;
  }

  json WriteGeometry(const World& world, const RayScene& ray_scene, const Trajectory& trajectory) {
    LidarScan scan = ScanStreet(world.scene, ray_scene, trajectory, o_.lidar);
    for (auto& p : scan.cloud.xyz) p = synth::CrsFromEnu(frame_, crs_, p);
    fs::create_directories(dir_ / "lidar");
    LasWriteOptions las;
    las.wkt = synth::WktOf(crs_);
    WriteLas((dir_ / "lidar/segment.las").string(), scan.cloud, las);
    if (o_.write_ply) WritePly((dir_ / "lidar/segment.ply").string(), scan.cloud);
    summary_.lidar_points = scan.cloud.size();
    lidar_stats_ = {{"points", scan.cloud.size()},
                    {"pulses", scan.pulses},
                    {"lost", scan.lost},
                    {"glass", scan.glass},
                    {"leaf_passes", scan.leaf_passes}};

    json geometry = json::array();
    geometry.push_back(
        {{"type", "point_cloud"}, {"file", "lidar/segment.las"}, {"crs", crs_.ToString()}, {"height_offset", 0.0}});
    fs::create_directories(dir_ / "city");
    if (world.city) {
      const std::string name = "city/given" + o_.city_file.extension().string();
      fs::copy_file(o_.city_file, dir_ / name);
      geometry.push_back(
          {{"type", "mesh"}, {"file", name}, {"crs", world.city->crs.ToString()}, {"height_offset", 0.0}});
      summary_.city_buildings = world.city->mesh_enu.object_ids.size();
      city_truth_ = {{"source", o_.city_file.string()},
                     {"objects", world.city->mesh_enu.object_ids.size()},
                     {"note", "the given model is the true world's buildings (no LoD2 errors)"}};
    } else {
      const GivenCityModel model = DeriveCityModel(world.scene, o_.given);
      WriteCityGml((dir_ / "city/block.gml").string(), model, frame_, crs_);
      WriteCityModelObj((dir_ / "city/block.obj").string(), model);
      geometry.push_back(
          {{"type", "mesh"}, {"file", "city/block.gml"}, {"crs", crs_.ToString()}, {"height_offset", 0.0}});
      summary_.city_buildings = model.buildings.size();
      city_truth_ = {{"buildings", model.buildings.size()}, {"dropped_ids", model.dropped_ids}};
    }
    return geometry;
  }

  void WriteManifest(const std::vector<RigCamera>& rig, const json& images, const json& geometry) {
    json cameras = json::object();
    for (const auto& cam : rig) cameras[cam.name] = synth::CameraJson(cam, o_.sensor, FlatFieldFile(cam));
    const json manifest = {
        {"version", 1},
        {"name", o_.name},
        {"origin", {{"lat", o_.origin.lat_deg}, {"lon", o_.origin.lon_deg}, {"height", o_.origin.height_m}}},
        {"time", o_.time.ToIso8601()},
        {"cameras", cameras},
        {"images", images},
        {"geometry", geometry}};
    WriteJson(dir_ / "segment.json", manifest);
  }

  void WriteTruth(const TrueSky& sky, const Dome& dome, const json& images) {
    LinearImage im(dome.grid.width_px, dome.grid.height_px);
    im.rgb = dome.rgb;
    const Eigen::Vector3d sun = sky.sun_direction_enu().normalized();
    const auto& f = summary_.relative_to_truth;
    ExrAttributes attrs{
        {"envmap", ExrEnvmap::kLatLong},
        {"sunDirectionEnu", sun},
        {"sunZenithDeg", summary_.sun_zenith_deg},
        {"sunAzimuthDeg", summary_.sun_azimuth_deg},
        {"timeUtc", o_.time.ToIso8601()},
        {"originLatLonHeight", Eigen::Vector3d(o_.origin.lat_deg, o_.origin.lon_deg, o_.origin.height_m)},
        {"observerEnu", observer_},
        {"relativeToTruth", Eigen::Vector3d(f[0], f[1], f[2])},
        {"skyModel", SkyModelText()},
        {"units", std::string("true-sky radiance (camera RGB of W m-2 sr-1 nm-1); "
                              "= contract relative radiance * relativeToTruth")}};
    fs::create_directories(dir_ / "truth");
    WriteExr(dir_ / "truth/dome.exr", im, attrs);
    if (o_.write_previews)
      WritePreviewPng(dir_ / "truth/previews/dome.png", im.width_px, im.height_px, im.rgb, PreviewWhite(dome));

    const Eigen::Vector3d direct = sky.DirectIrradianceRgb();
    const json truth = {{"version", 1},
                        {"generator", "skydome synth"},
                        {"options", OptionsJson(o_)},
                        {"dome",
                         {{"file", "dome.exr"},
                          {"grid", {dome.grid.width_px, dome.grid.height_px}},
                          {"observer_enu", Vec(observer_)},
                          {"note",
                           "the sky seen from the segment's centre (observer_enu, at the cameras' height); "
                           "clouds at a finite height show parallax from the other camera positions"},
                          {"sun_disk", "left out of the dome; its direct irradiance is direct_irradiance_rgb"},
                          {"units", "true-sky radiance; relative radiance (CONTRACT.md) * relative_to_truth = truth"}}},
                        {"sky_model", SkyModelText()},
                        {"sun",
                         {{"zenith_deg", summary_.sun_zenith_deg},
                          {"azimuth_deg", summary_.sun_azimuth_deg},
                          {"direction_enu", Vec(sun)},
                          {"direct_irradiance_rgb", Vec(direct)}}},
                        {"relative_to_truth", Arr(f)},
                        {"crs", crs_.ToString()},
                        {"lidar", lidar_stats_},
                        {"city_model", city_truth_},
                        {"labels",
                         {{"legend", LabelLegend()},
                          {"labels", "truth/labels/<image path>.png: 8-bit TruthLabel values"},
                          {"labels_sky",
                           "truth/labels_sky/<image path>.png: 255 where the contract takes it as sky "
                           "(sky, cloud, sun), 0 elsewhere"}}},
                        {"images", image_truth_},
                        {"image_count", images.size()}};
    WriteJson(dir_ / "truth/truth.json", truth);
  }

  /// The camera's flat-field in the segment: its own, or (compact) the one that every camera of its
  /// size shares (one vignetting for the whole rig).
  std::string FlatFieldFile(const RigCamera& camera) const {
    if (!o_.compact_flat_field) return "calib/" + camera.name + "_flat.exr";
    return "calib/flat_" + std::to_string(camera.intrinsics.width_px) + "x" +
           std::to_string(camera.intrinsics.height_px) + ".exr";
  }

  std::string SkyModelText() const {
    if (!o_.sky_exr.empty()) return "given lat-long sky " + o_.sky_exr.filename().string() + ", as given";
    return std::string("skydome true sky: single-scattering atmosphere") + (o_.sky.clouds ? " + cloud layer" : "") +
           ", sun disk left out";
  }

  static double PreviewWhite(const Dome& dome) {
    double peak = 0;
    for (const float v : dome.rgb) peak = std::max(peak, static_cast<double>(v));
    return peak > 0 ? peak : 1.0;
  }

  const SynthOptions& o_;
  fs::path dir_;
  EnuFrame frame_;
  Crs crs_;
  Eigen::Vector3d observer_ = Eigen::Vector3d::Zero();
  SynthSummary summary_;
  json image_truth_ = json::array();
  json lidar_stats_ = json::object();
  json city_truth_ = json::object();
};

}  // namespace

SynthSummary SynthesizeSegment(const SynthOptions& options, const fs::path& out_dir) {
  options.Check();
  if (out_dir.empty()) throw InputError("synth: no output folder given");
  StagedFolder staged(out_dir, "--out");
  std::filesystem::create_directories(staged.partial_dir() / "images");
  SynthSummary summary = Synthesizer(options, staged.partial_dir()).Run();
  staged.Commit();
  return summary;
}

}  // namespace skydome
