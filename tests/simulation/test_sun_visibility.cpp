// Lens flare needs the sun's light on the lens: shadow rays from the camera centre to the sun's
// disk against a tiny scene (a building in front of the sun, a wall whose top cuts the disk in
// half), and the veil the sensor then adds, against closed forms written here.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skydome/core/camera.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_scene.hpp"
#include "skydome/simulation/render_sky.hpp"
#include "skydome/simulation/sensor_model.hpp"
#include "skydome/simulation/sun_visibility.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// An axis-aligned box's 12 triangles.
void AddBox(TriangleMesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  for (int k = 0; k < 8; ++k)
    m.vertices.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& f : faces) {
    m.triangles.push_back({base + f[0], base + f[1], base + f[2]});
    m.triangles.push_back({base + f[0], base + f[2], base + f[3]});
  }
}

RayScene SceneOf(const TriangleMesh& mesh) {
  RayScene scene;
  if (!mesh.triangles.empty()) scene.AddMesh(mesh, GeometryClass::kBuilding, "test");
  scene.Commit();
  return scene;
}

const Eigen::Vector3d kCamera(0, 0, 2);
// The sun 30 deg up in the east.
const Eigen::Vector3d kSun(std::cos(30 * kDeg), 0, std::sin(30 * kDeg));

UniformSky Sky() { return UniformSky(Eigen::Vector3d(0.01, 0.02, 0.03), kSun, Eigen::Vector3d(300, 250, 200)); }

TEST(SunVisibility, OpenSkyWholeDiskABuildingNothing) {
  const UniformSky sky = Sky();
  const SunVisibility open = SunVisibleFrom(SceneOf({}), kCamera, sky);
  EXPECT_TRUE(open.centre_visible);
  EXPECT_DOUBLE_EQ(open.fraction, 1.0);
  TriangleMesh building;
  AddBox(building, {10, -10, 0}, {20, 10, 30});  // the ray to the sun meets its wall at z = 7.8 m
  const SunVisibility hidden = SunVisibleFrom(SceneOf(building), kCamera, sky);
  EXPECT_FALSE(hidden.centre_visible);
  EXPECT_DOUBLE_EQ(hidden.fraction, 0.0);
  // A building behind the camera (to the west) does not hide the sun.
  TriangleMesh behind;
  AddBox(behind, {-20, -10, 0}, {-10, 10, 30});
  EXPECT_DOUBLE_EQ(SunVisibleFrom(SceneOf(behind), kCamera, sky).fraction, 1.0);
}

TEST(SunVisibility, AWallTopThroughTheSunsCentreLeavesHalfTheDisk) {
  // The wall's top edge at the sun's elevation, 10 m away: the limb-darkened disk is symmetric about
  // that (locally straight) edge, so half its light gets through, to the pattern's resolution.
  const double top = kCamera.z() + 10.0 * std::tan(30 * kDeg);
  TriangleMesh wall;
  AddBox(wall, {10, -50, 0}, {10.5, 50, top});
  const SunVisibility v = SunVisibleFrom(SceneOf(wall), kCamera, Sky(), 256);
  EXPECT_NEAR(v.fraction, 0.5, 0.02);
  // Lowered by the disk's radius (0.265 deg at 10 m: 4.6 cm) and more, the whole disk shows.
  TriangleMesh low;
  AddBox(low, {10, -50, 0}, {10.5, 50, top - 0.06});
  EXPECT_DOUBLE_EQ(SunVisibleFrom(SceneOf(low), kCamera, Sky()).fraction, 1.0);
}

TEST(SunVisibility, SunBelowTheHorizonAndBadInput) {
  const UniformSky night(Eigen::Vector3d(0.01, 0.01, 0.01), Eigen::Vector3d(1, 0, -0.1), Eigen::Vector3d(300, 300, 300));
  const SunVisibility v = SunVisibleFrom(SceneOf({}), kCamera, night);
  EXPECT_FALSE(v.centre_visible);
  EXPECT_EQ(v.fraction, 0.0);
  EXPECT_THROW(SunVisibleFrom(SceneOf({}), kCamera, Sky(), 0), InputError);
  EXPECT_THROW(SunVisibleFrom(SceneOf({}), Eigen::Vector3d(NAN, 0, 0), Sky()), InputError);
}

/// A 90 deg pinhole looking straight at the sun.
struct SunCamera {
  Camera camera;
  Pose pose;
};

SunCamera LookingAtTheSun() {
  CameraIntrinsics k;
  k.width_px = 64;
  k.height_px = 48;
  k.fx_px = k.fy_px = 32;
  k.cx_px = 31.5;
  k.cy_px = 23.5;
  const Eigen::Vector3d forward = kSun;
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Matrix3d r;
  r << right, down, forward;
  Pose pose;
  pose.R_world_from_camera = Eigen::Quaterniond(r);
  pose.C_world = kCamera;
  return {Camera::Create(k, "test camera"), pose};
}

TEST(SunVisibility, AHiddenSunLeavesOnlyTheBaseVeil) {
  const UniformSky sky = Sky();
  const SunCamera cam = LookingAtTheSun();
  SensorOptions o = SensorOptions::Ideal();
  o.flare.veil = {true, 0.02};
  o.flare.veil_scene = {true, 0.01};
  LinearRadianceImage image{64, 48, std::vector<float>(3 * 64 * 48)};
  const double radiance[3] = {1.0, 2.0, 3.0};
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<float>(radiance[i % 3]);
  const double relative_to_radiance = 4.5 / 30000.0;  // gain_e_per_dn / radiance_to_electrons (Ideal)

  TriangleMesh building;
  AddBox(building, {10, -10, 0}, {20, 10, 30});
  const SunVisibility hidden = SunVisibleFrom(SceneOf(building), cam.pose.C_world, sky);
  const SensorContext behind_building = LensSunContext(sky, cam.camera, cam.pose, hidden.fraction, 1, 0);
  const SunVisibility open = SunVisibleFrom(SceneOf({}), cam.pose.C_world, sky);
  const SensorContext in_the_open = LensSunContext(sky, cam.camera, cam.pose, open.fraction, 1, 0);
  ASSERT_TRUE(in_the_open.sun_px.has_value());
  EXPECT_NEAR(in_the_open.sun_px->x(), 31.5, 1e-6);  // on the axis
  EXPECT_NEAR(in_the_open.sun_direction_camera.z(), 1.0, 1e-12);

  const SensorOutput veiled_base = Expose(image, 0.001, 1.0, behind_building, o);
  const SensorOutput veiled_sun = Expose(image, 0.001, 1.0, in_the_open, o);
  const double e_sun[3] = {300, 250, 200};
  for (int c = 0; c < 3; ++c) {
    // The base veil: 1 % of the (uniform) image's median radiance.
    const double base = 0.01 * radiance[c];
    EXPECT_NEAR(veiled_base.veil_relative[c], base / relative_to_radiance, 1e-9) << c;
    // With the sun on the lens: + 2 % of its irradiance over pi, the sun on the axis (cos 1).
    const double with_sun = base + 0.02 * e_sun[c] / std::numbers::pi;
    EXPECT_NEAR(veiled_sun.veil_relative[c], with_sun / relative_to_radiance, 1e-6) << c;
    EXPECT_GT(veiled_sun.veil_dn[c], 10 * veiled_base.veil_dn[c]);
  }
  EXPECT_THROW(LensSunContext(sky, cam.camera, cam.pose, 1.5, 1, 0), InputError);
}

}  // namespace
}  // namespace skydome
