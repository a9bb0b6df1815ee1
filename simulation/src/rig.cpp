#include "skydome/simulation/rig.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "skydome/core/error.hpp"
#include "street_random.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

RigCamera Perspective(const std::string& name, const RigOptions& o, double yaw, double elevation,
                      const Eigen::Vector3d& position, double exposure_scale) {
  RigCamera c;
  c.name = name;
  c.intrinsics.model = CameraModel::kOpenCV;
  c.intrinsics.width_px = o.width_px;
  c.intrinsics.height_px = o.height_px;
  c.intrinsics.fx_px = c.intrinsics.fy_px = 0.5 * o.width_px / std::tan(0.5 * o.horizontal_fov_deg * kDeg);
  c.intrinsics.cx_px = 0.5 * (o.width_px - 1);
  c.intrinsics.cy_px = 0.5 * (o.height_px - 1);
  c.intrinsics.distortion = {o.k1, o.k2, 0.0, 0.0, 0.0};
  c.R_vehicle_from_camera = MountRotation(yaw, elevation);
  c.position_vehicle_m = position;
  c.exposure_scale = exposure_scale;
  return c;
}

}  // namespace

void RigOptions::Check() const {
  if (width_px < 16 || height_px < 16 || width_px > 20000 || height_px > 20000)
    throw InputError("rig option 'width_px/height_px': must be in [16, 20000]");
  for (double v : {horizontal_fov_deg, k1, k2, mount_height_m, side_tilt_deg, up_tilt_deg})
    if (!std::isfinite(v)) throw InputError("rig options: a value is not finite");
  if (horizontal_fov_deg <= 10 || horizontal_fov_deg >= 150)
    throw InputError("rig option 'horizontal_fov_deg': must be in (10, 150)");
  if (mount_height_m <= 0.5) throw InputError("rig option 'mount_height_m': must be > 0.5 m");
  if (std::abs(side_tilt_deg) > 80 || up_tilt_deg < 0 || up_tilt_deg > 89)
    throw InputError("rig option 'side_tilt_deg/up_tilt_deg': side in [-80, 80], up in [0, 89]");
  if (equirectangular && equirectangular_height_px < 8)
    throw InputError("rig option 'equirectangular_height_px': must be >= 8");
}

RigOptions RigOptions::Small() {
  RigOptions o;
  o.width_px = 640;
  o.height_px = 480;
  return o;
}

RigOptions RigOptions::Full() {
  RigOptions o;
  o.width_px = 2048;
  o.height_px = 1536;
  o.equirectangular = true;
  o.equirectangular_height_px = 1024;
  return o;
}

ShotOptions ShotOptions::Small() {
  ShotOptions o;
  o.max_epochs = 1;
  return o;
}

ShotOptions ShotOptions::Full() {
  ShotOptions o;
  o.max_epochs = 2;
  o.interval_s = 3.0;
  return o;
}

Eigen::Quaterniond MountRotation(double yaw_right_deg, double elevation_deg) {
  const double psi = yaw_right_deg * kDeg, e = elevation_deg * kDeg;
  const Eigen::Vector3d h(std::cos(psi), -std::sin(psi), 0.0);  // horizontal view, vehicle frame
  const Eigen::Vector3d z = std::cos(e) * h + std::sin(e) * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d x = h.cross(Eigen::Vector3d::UnitZ());  // image right, horizontal
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return Eigen::Quaterniond(r).normalized();
}

std::vector<RigCamera> MakeRig(const RigOptions& o) {
  o.Check();
  const double h = o.mount_height_m;
  std::vector<RigCamera> rig = {
      Perspective("front", o, 0, 10, {1.3, 0, h}, 1.0),
      Perspective("back", o, 180, 10, {-1.3, 0, h}, 1.0),
      Perspective("left", o, -90, o.side_tilt_deg, {0.2, 0.6, h}, 0.8),
      Perspective("right", o, 90, o.side_tilt_deg, {0.2, -0.6, h}, 0.8),
      Perspective("up_left", o, -90, o.up_tilt_deg, {-0.3, 0.5, h + 0.1}, 0.5),
      Perspective("up_right", o, 90, o.up_tilt_deg, {-0.3, -0.5, h + 0.1}, 0.5),
  };
  if (o.equirectangular) {
    RigCamera pano;
    pano.name = "pano";
    pano.intrinsics.model = CameraModel::kEquirectangular;
    pano.intrinsics.height_px = o.equirectangular_height_px;
    pano.intrinsics.width_px = 2 * o.equirectangular_height_px;
    pano.R_vehicle_from_camera = MountRotation(0, 0);
    pano.position_vehicle_m = {0, 0, h + 0.4};
    pano.exposure_scale = 0.6;
    rig.push_back(pano);
  }
  return rig;
}

Pose CameraPose(const Pose& vehicle, const RigCamera& camera) {
  Pose p;
  p.R_world_from_camera = (vehicle.R_world_from_camera * camera.R_vehicle_from_camera).normalized();
  p.C_world = vehicle.C_world + vehicle.R_world_from_camera * camera.position_vehicle_m;
  return p;
}

void ShotOptions::Check() const {
  if (!std::isfinite(interval_s) || interval_s <= 0) throw InputError("shot option 'interval_s': must be > 0");
  if (max_epochs < 0) throw InputError("shot option 'max_epochs': must be >= 0");
  if (!std::isfinite(base_exposure_s) || base_exposure_s <= 0 || base_exposure_s > 10)
    throw InputError("shot option 'base_exposure_s': must be in (0, 10] s");
  if (!std::isfinite(exposure_jitter) || exposure_jitter < 0 || exposure_jitter > 2)
    throw InputError("shot option 'exposure_jitter': must be in [0, 2]");
  pose_errors.Check();
}

std::vector<ImageShot> PlanShots(const Trajectory& trajectory, const std::vector<RigCamera>& rig,
                                 const ShotOptions& o) {
  o.Check();
  if (rig.empty()) throw InputError("image plan: the rig has no camera");
  std::vector<double> times;
  for (double t = 0.5 * o.interval_s; t <= trajectory.duration_s() + 1e-9; t += o.interval_s) {
    if (o.max_epochs > 0 && static_cast<int>(times.size()) >= o.max_epochs) break;
    times.push_back(t);
  }
  if (times.empty()) throw InputError("image plan: the trajectory is shorter than half an interval");
  const std::vector<PoseError> errors = SamplePoseErrors(times, o.pose_errors);
  street_random::Rng rng(o.seed);
  std::vector<ImageShot> shots;
  for (std::size_t e = 0; e < times.size(); ++e) {
    const Pose vehicle = trajectory.At(times[e]).AsPose();
    const Pose given_vehicle = ApplyPoseError(vehicle, errors[e]);
    for (std::size_t c = 0; c < rig.size(); ++c) {
      ImageShot s;
      s.camera = c;
      s.epoch = e;
      s.time_s = times[e];
      s.true_pose = CameraPose(vehicle, rig[c]);
      s.given_pose = CameraPose(given_vehicle, rig[c]);
      s.exposure_s = o.base_exposure_s * rig[c].exposure_scale * std::exp(o.exposure_jitter * rng.Normal());
      shots.push_back(s);
    }
  }
  return shots;
}

void CheckCamerasOutsideBuildings(const StreetScene& scene, const std::vector<RigCamera>& rig,
                                  const std::vector<ImageShot>& shots) {
  for (const ImageShot& s : shots) {
    const Eigen::Vector3d& c = s.true_pose.C_world;
    const std::string where = "camera '" + rig.at(s.camera).name + "' at t = " + std::to_string(s.time_s) + " s";
    if (c.z() <= 0) throw InputError(where + " is below the ground");
    const int b = scene.BuildingContaining(c);
    if (b >= 0) throw InputError(where + " is inside " + scene.buildings[b].id + " (a camera inside a wall)");
  }
}

}  // namespace skydome
