// Images with no sky in view, found before casting: a camera looking down, a camera inside a
// city-model building, a camera facing a scanned wall at arm's length; and the open street.
#include <gtest/gtest.h>

#include "fusion/geometry_test_scenes.hpp"
#include "lidar/ray_test_shapes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/sky_in_view.hpp"

namespace skydome {
namespace {

constexpr int kW = 160, kH = 120;
constexpr double kF = 80.0;

// The image's unit world rays, row-major (what the per-image stage hands over).
std::vector<Eigen::Vector3f> WorldRays(const Camera& camera, const Pose& pose) {
  std::vector<Eigen::Vector3f> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  const Eigen::Matrix3f r = pose.R_world_from_camera.toRotationMatrix().cast<float>();
  for (std::size_t i = 0; i < rays.size(); ++i) rays[i] = valid[i] ? Eigen::Vector3f(r * rays[i]) : Eigen::Vector3f::Constant(NAN);
  return rays;
}

Pose Pitched(const Eigen::Vector3d& c, double pitch_deg) {
  Pose p = test::LookingNorth(c);
  p.R_world_from_camera =
      Eigen::Quaterniond(Eigen::AngleAxisd(pitch_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitX())) *
      p.R_world_from_camera;
  return p;
}

SegmentGeometry City() {
  SegmentGeometryOptions o;
  o.sources = GeometrySources::kCity;
  return MakeSegmentGeometry({test::MakeBox({-5, 20, -2}, {5, 30, 10}), test::MakeBox({-50, -50, -3}, {50, 50, -2})}, {},
                             o);
}

TEST(SkyInView, TheOpenStreetSeesSky) {
  const Pose pose = Pitched({0, 0, 1.5}, 0);
  const SkyInView v = ImageSkyInView(City(), pose.C_world, WorldRays(test::Pinhole(kW, kH, kF), pose), kW, 0.0, {});
  EXPECT_TRUE(v.possible) << v.why;
  EXPECT_GT(v.probe_rays, 100u);
}

TEST(SkyInView, ACameraLookingDownSeesNone) {
  // Pitched 60 deg down: the top edge of the view is 60 - atan(60 / 80) = 23 deg below the horizon.
  const Pose pose = Pitched({0, 0, 1.5}, -60);
  const SkyInView v = ImageSkyInView(City(), pose.C_world, WorldRays(test::Pinhole(kW, kH, kF), pose), kW, 0.0, {});
  EXPECT_FALSE(v.possible);
  EXPECT_NE(v.why.find("horizon"), std::string::npos) << v.why;
  EXPECT_EQ(v.probe_rays, 0u);
  // With the horizon put 30 deg down, its top rows are above it.
  EXPECT_TRUE(ImageSkyInView(City(), pose.C_world, WorldRays(test::Pinhole(kW, kH, kF), pose), kW, -30.0, {}).possible);
}

TEST(SkyInView, ACameraInsideABuildingSeesNone) {
  const Pose pose = Pitched({0, 25, 1.5}, 10);
  const SkyInView v = ImageSkyInView(City(), pose.C_world, WorldRays(test::Pinhole(kW, kH, kF), pose), kW, 0.0, {});
  EXPECT_FALSE(v.possible);
  EXPECT_NE(v.why.find("inside"), std::string::npos) << v.why;
}

TEST(SkyInView, ACameraAgainstAScannedWallSeesNone) {
  // A wall of points 0.3 m in front, 20 m wide and tall: every probe hits within 0.5 m... of
  // the centre ray; the oblique ones at the edges of a 90 deg view hit within 0.3 / cos(45 deg).
  SegmentGeometryOptions o;
  o.sources = GeometrySources::kLidar;
  const SegmentGeometry wall = MakeSegmentGeometry({}, {test::WallGrid(-10, 10, -5, 15, 0.3, 0.05)}, o);
  const Pose pose = Pitched({0, 0, 1.5}, 0);
  const SkyInView v = ImageSkyInView(wall, pose.C_world, WorldRays(test::Pinhole(kW, kH, kF), pose), kW, 0.0, {});
  EXPECT_FALSE(v.possible);
  EXPECT_NE(v.why.find("probe rays hit within"), std::string::npos) << v.why;
  // Two metres back the same wall is an ordinary view (the share is over 0.5 m no longer).
  const Pose back = Pitched({0, -2, 1.5}, 0);
  EXPECT_TRUE(ImageSkyInView(wall, back.C_world, WorldRays(test::Pinhole(kW, kH, kF), back), kW, 0.0, {}).possible);
}

TEST(SkyInView, RaysOfAnotherSizeAreRefused) {
  std::vector<Eigen::Vector3f> rays(10, Eigen::Vector3f::UnitZ());
  EXPECT_THROW(ImageSkyInView(City(), Eigen::Vector3d::Zero(), rays, 3, 0.0, {}), InputError);
}

}  // namespace
}  // namespace skydome
