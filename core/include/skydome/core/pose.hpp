#pragma once
// A camera pose in the world (ENU) frame: R_world_from_camera and the camera centre C.
// Camera frame is OpenCV's: x right, y down, z forward.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace skydome {

struct Pose {
  Eigen::Quaterniond R_world_from_camera = Eigen::Quaterniond::Identity();  ///< unit quaternion
  Eigen::Vector3d C_world = Eigen::Vector3d::Zero();                        ///< camera centre, m

  Eigen::Vector3d WorldFromCameraDirection(const Eigen::Vector3d& d_camera) const {
    return R_world_from_camera * d_camera;
  }
  Eigen::Vector3d CameraFromWorldDirection(const Eigen::Vector3d& d_world) const {
    return R_world_from_camera.conjugate() * d_world;
  }
  Eigen::Vector3d CameraFromWorldPoint(const Eigen::Vector3d& p_world) const {
    return R_world_from_camera.conjugate() * (p_world - C_world);
  }
};

/// Largest accepted | |q| - 1 | for a quaternion read from a file; within it q is normalised.
inline constexpr double kQuaternionNormTolerance = 1e-3;

/// Builds a pose from w, x, y, z and C. Throws InputError naming `where` if the quaternion's norm
/// is off by more than kQuaternionNormTolerance or any number is not finite.
Pose MakePose(double w, double x, double y, double z, const Eigen::Vector3d& C_world,
              const std::string& where);

}  // namespace skydome
