#include <gtest/gtest.h>

#include <cmath>

#include "skydome/core/error.hpp"
#include "skydome/core/pose.hpp"

namespace skydome {
namespace {

TEST(Pose, ContractExampleLooksEastWithImageDownAlongWorldDown) {
  // CONTRACT.md's example quaternion (0.5, -0.5, 0.5, -0.5). The closed-form matrix of a unit
  // quaternion, R = [[1-2(y²+z²), 2(xy-wz), 2(xz+wy)], [2(xy+wz), 1-2(x²+z²), 2(yz-wx)],
  // [2(xz-wy), 2(yz+wx), 1-2(x²+y²)]], gives columns (0,-1,0), (0,0,-1), (1,0,0): the camera looks
  // east, image right is south, image down is world down.
  const Pose pose = MakePose(0.5, -0.5, 0.5, -0.5, Eigen::Vector3d(1, 2, 3), "test");
  const Eigen::Vector3d forward = pose.WorldFromCameraDirection(Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d down = pose.WorldFromCameraDirection(Eigen::Vector3d::UnitY());
  EXPECT_NEAR(forward.z(), 0.0, 1e-15);
  EXPECT_NEAR(down.z(), -1.0, 1e-15);
  EXPECT_NEAR(forward.x(), 1.0, 1e-15);
  const Eigen::Vector3d right = pose.WorldFromCameraDirection(Eigen::Vector3d::UnitX());
  EXPECT_NEAR(right.y(), -1.0, 1e-15);
}

TEST(Pose, PointRoundTripThroughCameraFrame) {
  const Pose pose = MakePose(0.9, 0.1, -0.3, std::sqrt(1.0 - 0.81 - 0.01 - 0.09), Eigen::Vector3d(650000.0, 6860000.0, 35.0),
                             "test");
  const Eigen::Vector3d p(650010.0, 6860005.0, 40.0);
  const Eigen::Vector3d p_camera = pose.CameraFromWorldPoint(p);
  const Eigen::Vector3d back = pose.WorldFromCameraDirection(p_camera) + pose.C_world;
  EXPECT_NEAR((back - p).norm(), 0.0, 1e-8);
}

TEST(Pose, RejectsQuaternionFarFromUnit) {
  EXPECT_THROW(MakePose(1.0, 0.1, 0.0, 0.0, Eigen::Vector3d::Zero(), "images[3]"), InputError);
  try {
    MakePose(2.0, 0.0, 0.0, 0.0, Eigen::Vector3d::Zero(), "images[3]");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("images[3]"), std::string::npos);
  }
}

TEST(Pose, RejectsNonFiniteNumbers) {
  EXPECT_THROW(MakePose(NAN, 0, 0, 0, Eigen::Vector3d::Zero(), "x"), InputError);
  EXPECT_THROW(MakePose(1, 0, 0, 0, Eigen::Vector3d(INFINITY, 0, 0), "x"), InputError);
}

TEST(Pose, NormalisesSlightlyOffUnitQuaternion) {
  const Pose pose = MakePose(1.0005, 0, 0, 0, Eigen::Vector3d::Zero(), "x");
  EXPECT_NEAR(pose.R_world_from_camera.norm(), 1.0, 1e-15);
}

}  // namespace
}  // namespace skydome
