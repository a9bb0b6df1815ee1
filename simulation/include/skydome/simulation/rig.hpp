#pragma once
// The camera rig on the vehicle's roof, like a mobile-mapping van's: calibrated OpenCV cameras
// (front, back, left and right tilted up, two looking steeply up) and an optional equirectangular
// 360° camera; 12-bit linear sensors. And the image plan: which camera fires when, its true and
// given poses, its exposure.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "skydome/core/camera_intrinsics.hpp"
#include "skydome/core/pose.hpp"
#include "skydome/simulation/street_scene.hpp"
#include "skydome/simulation/trajectory.hpp"

namespace skydome {

struct RigCamera {
  std::string name;
  CameraIntrinsics intrinsics;
  /// Camera (OpenCV: x right, y down, z forward) to vehicle (x forward, y left, z up).
  Eigen::Quaterniond R_vehicle_from_camera = Eigen::Quaterniond::Identity();
  Eigen::Vector3d position_vehicle_m = Eigen::Vector3d::Zero();  ///< camera centre in the vehicle frame
  int bit_depth = 12;
  double exposure_scale = 1.0;  ///< relative to the base exposure (cameras facing the sky get less)
};

struct RigOptions {
  int width_px = 1024;  ///< perspective cameras
  int height_px = 768;
  double horizontal_fov_deg = 90.0;
  double k1 = -0.06, k2 = 0.01;  ///< mild barrel distortion (OpenCV k1 k2, p1 = p2 = k3 = 0)
  double mount_height_m = 2.4;   ///< camera centres above the ground
  double side_tilt_deg = 30.0;   ///< elevation of the left and right cameras
  double up_tilt_deg = 65.0;     ///< elevation of the two cameras looking up
  bool equirectangular = false;  ///< add a 360° camera
  int equirectangular_height_px = 512;
  /// Throws InputError naming the field.
  void Check() const;
  /// The `small` size: 640 x 480. The `full` size: 2048 x 1536 (3.1 MP) and the 360° camera (2048 x 1024).
  static RigOptions Small();
  static RigOptions Full();
};

/// The rotation of a camera looking at `yaw_right_deg` (0 forward, + to the right) and
/// `elevation_deg` (+ up) in the vehicle frame, its image x axis horizontal.
Eigen::Quaterniond MountRotation(double yaw_right_deg, double elevation_deg);

/// front, back, left, right, up_left, up_right [, pano].
std::vector<RigCamera> MakeRig(const RigOptions& options = {});

/// The camera's pose in the world for a vehicle pose (R_world_from_vehicle, vehicle origin).
Pose CameraPose(const Pose& vehicle_world, const RigCamera& camera);

struct ImageShot {
  std::size_t camera = 0;  ///< index into the rig
  std::size_t epoch = 0;   ///< index of the firing (all cameras fire together)
  double time_s = 0;       ///< from the start of the trajectory
  Pose true_pose;
  Pose given_pose;  ///< with the INS-like error of its epoch
  double exposure_s = 0;
};

struct ShotOptions {
  double interval_s = 1.5;  ///< between firings
  int max_epochs = 0;       ///< 0: as many as fit the trajectory
  double base_exposure_s = 0.002;
  double exposure_jitter = 0.15;  ///< per image, log-normal standard deviation
  PoseErrorOptions pose_errors;
  std::uint64_t seed = 9;
  void Check() const;
  /// The `small` size: one firing (6 images). The `full` size: two firings (a dozen images).
  static ShotOptions Small();
  static ShotOptions Full();
};

/// All cameras fire at t = 0.5 interval, 1.5 interval, ... Throws InputError for bad options.
std::vector<ImageShot> PlanShots(const Trajectory& trajectory, const std::vector<RigCamera>& rig,
                                 const ShotOptions& options = {});

/// Throws InputError naming the camera, the time and the building when a camera centre lies
/// inside a building, or below the ground.
void CheckCamerasOutsideBuildings(const StreetScene& scene, const std::vector<RigCamera>& rig,
                                  const std::vector<ImageShot>& shots);

}  // namespace skydome
