#include "skydome/core/pose.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "skydome/core/error.hpp"

namespace skydome {

Pose MakePose(double w, double x, double y, double z, const Eigen::Vector3d& C_world,
              const std::string& where) {
  if (!std::isfinite(w) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    throw InputError(where + ": rotation_wxyz has a non-finite component");
  }
  if (!C_world.allFinite()) throw InputError(where + ": position has a non-finite component");
  const double norm = std::sqrt(w * w + x * x + y * y + z * z);
  if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
    std::ostringstream message;
    message << where << ": rotation_wxyz has norm " << norm
            << ", not a unit quaternion (tolerance " << kQuaternionNormTolerance << ")";
    throw InputError(message.str());
  }
  Pose pose;
  pose.R_world_from_camera = Eigen::Quaterniond(w / norm, x / norm, y / norm, z / norm);
  pose.C_world = C_world;
  return pose;
}

}  // namespace skydome
