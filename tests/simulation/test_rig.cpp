// The camera rig: mount rotations against closed forms, the cameras through the project's Camera
// class, the image plan, cameras inside walls refused; and a look at the world through the rig
// (class images rendered with the ray caster, written as PNGs to the build folder).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "skydome/core/camera.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/simulation/rig.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Rig, MountRotationLooksWhereAsked) {
  // Right camera, 30 deg up: optical axis (0, -cos 30, sin 30) in the vehicle frame (x fwd, y left).
  const Eigen::Matrix3d r = MountRotation(90, 30).toRotationMatrix();
  EXPECT_NEAR((r.col(2) - Eigen::Vector3d(0, -std::cos(30 * kDeg), std::sin(30 * kDeg))).norm(), 0, 1e-12);
  EXPECT_NEAR(r.col(0).z(), 0, 1e-12);  // image rows stay level
  EXPECT_LT(r.col(1).z(), 0);           // image y points down-ish
  EXPECT_NEAR(r.determinant(), 1, 1e-12);
  // Forward level camera: OpenCV (x right, y down, z fwd) = vehicle (-y, -z, x).
  const Eigen::Matrix3d f = MountRotation(0, 0).toRotationMatrix();
  EXPECT_NEAR((f.col(0) + Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
  EXPECT_NEAR((f.col(1) + Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
}

TEST(Rig, SixCalibratedCamerasAndAPano) {
  RigOptions o;
  o.equirectangular = true;
  const auto rig = MakeRig(o);
  ASSERT_EQ(rig.size(), 7u);
  for (const auto& c : rig) {
    EXPECT_NO_THROW(Camera::Create(c.intrinsics, c.name));
    EXPECT_EQ(c.bit_depth, 12);
  }
  EXPECT_EQ(rig[6].intrinsics.model, CameraModel::kEquirectangular);
  EXPECT_EQ(rig[6].intrinsics.width_px, 2 * rig[6].intrinsics.height_px);
  // 90 deg horizontal field: the edge pixel column (-0.5 or W - 0.5) lies at 45 deg (pinhole part).
  const auto& k = rig[0].intrinsics;
  EXPECT_NEAR(std::atan((k.width_px - 1 - k.cx_px + 0.5) / k.fx_px) / kDeg, 45.0, 1e-9);
  int up = 0;
  for (const auto& c : rig) up += (c.R_vehicle_from_camera * Eigen::Vector3d::UnitZ()).z() > std::sin(60 * kDeg);
  EXPECT_EQ(up, 2);
}

TEST(Rig, CameraPoseComposesVehicleAndMount) {
  const auto rig = MakeRig();
  Pose vehicle;  // at the origin, heading north
  vehicle.R_world_from_camera = Eigen::AngleAxisd(90 * kDeg, Eigen::Vector3d::UnitZ());
  vehicle.C_world = {10, 20, 0};
  const Pose left = CameraPose(vehicle, rig[2]);
  // The left camera looks west and 30 deg up, sits 0.6 m west and 0.2 m north of the vehicle origin.
  const Eigen::Vector3d axis = left.WorldFromCameraDirection(Eigen::Vector3d::UnitZ());
  EXPECT_NEAR((axis - Eigen::Vector3d(-std::cos(30 * kDeg), 0, std::sin(30 * kDeg))).norm(), 0, 1e-12);
  EXPECT_NEAR((left.C_world - Eigen::Vector3d(9.4, 20.2, 2.4)).norm(), 0, 1e-12);
  // A point on the optical axis projects to the principal point.
  const Camera cam = Camera::Create(rig[2].intrinsics, "left");
  const auto px = cam.Project(left.CameraFromWorldPoint(left.C_world + 17.0 * axis));
  ASSERT_TRUE(px);
  EXPECT_NEAR(px->x(), rig[2].intrinsics.cx_px, 1e-9);
  EXPECT_NEAR(px->y(), rig[2].intrinsics.cy_px, 1e-9);
}

TEST(Rig, ShotsCarryGivenPosesNearTheTruth) {
  const StreetScene scene = BuildStreetScene({});
  const Trajectory t = Trajectory::AlongStreet(scene, {});
  const auto rig = MakeRig();
  const auto shots = PlanShots(t, rig, {});
  ASSERT_EQ(shots.size(), rig.size() * 5);  // 7.5 s at 1.5 s: firings at 0.75 .. 6.75
  for (const auto& s : shots) {
    const double angle = s.true_pose.R_world_from_camera.angularDistance(s.given_pose.R_world_from_camera) / kDeg;
    EXPECT_LT(angle, 0.05 * 5 * std::sqrt(3.0));
    EXPECT_LT((s.true_pose.C_world - s.given_pose.C_world).norm(), 0.03 * 5 * std::sqrt(3.0));
    EXPECT_GT(s.exposure_s, 0);
    // All cameras of one epoch share the vehicle's error: the same rotation error between cameras.
    const auto& first = shots[s.epoch * rig.size()];
    const Eigen::Quaterniond d = s.given_pose.R_world_from_camera * s.true_pose.R_world_from_camera.conjugate();
    const Eigen::Quaterniond d0 =
        first.given_pose.R_world_from_camera * first.true_pose.R_world_from_camera.conjugate();
    EXPECT_LT(d.angularDistance(d0), 1e-9);
  }
  EXPECT_NO_THROW(CheckCamerasOutsideBuildings(scene, rig, shots));
}

TEST(Rig, CameraInsideAWallIsAnInputError) {
  const StreetScene scene = BuildStreetScene({});
  const Trajectory t = Trajectory::AlongStreet(scene, {});
  auto rig = MakeRig();
  rig[2].position_vehicle_m = {0, 0.5 * scene.options.street_width_m + 4.0, 2.0};  // 4 m into the left row
  const auto shots = PlanShots(t, rig, {});
  bool inside = false;
  for (const auto& s : shots) inside = inside || (s.camera == 2 && scene.BuildingContaining(s.true_pose.C_world) >= 0);
  ASSERT_TRUE(inside);
  try {
    CheckCamerasOutsideBuildings(scene, rig, shots);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("left"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("building_"), std::string::npos);
  }
  rig = MakeRig();
  rig[0].position_vehicle_m.z() = -1;
  EXPECT_THROW(CheckCamerasOutsideBuildings(scene, rig, PlanShots(t, rig, {})), InputError);
}

TEST(Rig, SizesSmallAndFull) {
  const StreetScene scene = BuildStreetScene({});
  const Trajectory t = Trajectory::AlongStreet(scene, {});
  const auto small = PlanShots(t, MakeRig(RigOptions::Small()), ShotOptions::Small());
  EXPECT_EQ(small.size(), 6u);
  const auto full_rig = MakeRig(RigOptions::Full());
  const auto full = PlanShots(t, full_rig, ShotOptions::Full());
  EXPECT_GE(full.size(), 12u);
  for (const auto& c : full_rig) {
    const double mp = 1e-6 * c.intrinsics.width_px * c.intrinsics.height_px;
    EXPECT_GE(mp, 2.0) << c.name;
    EXPECT_LE(mp, 5.0) << c.name;
  }
}

TEST(Rig, BadOptionsAreInputErrors) {
  RigOptions o;
  o.width_px = 0;
  EXPECT_THROW(MakeRig(o), InputError);
  o = {};
  o.horizontal_fov_deg = 180;
  EXPECT_THROW(MakeRig(o), InputError);
  ShotOptions s;
  s.interval_s = 0;
  const StreetScene scene = BuildStreetScene({});
  EXPECT_THROW(PlanShots(Trajectory::AlongStreet(scene, {}), MakeRig(), s), InputError);
}

// Class colours: sky blue, building by material (wall grey, window cyan, roof red), ground dark,
// vegetation green, other objects orange.
cv::Vec3b Colour(const StreetScene& s, const Hit& h) {
  if (!h.hit()) return {235, 190, 120};  // BGR sky
  const MaterialInfo& m = s.materials[s.triangle_material[h.primitive_id]];
  const float shade =
      0.55f + 0.45f * std::abs(h.normal_enu.z() * 0.3f + h.normal_enu.x() * 0.6f + h.normal_enu.y() * 0.2f);
  cv::Vec3f c;
  switch (m.kind) {
    case MaterialKind::kWindow:
      c = {200, 200, 60};
      break;
    case MaterialKind::kWall:
      c = cv::Vec3f(200, 205, 215) * (0.5f + m.albedo_rgb.x());
      break;
    case MaterialKind::kRoof:
      c = {60, 70, 170};
      break;
    case MaterialKind::kRoad:
    case MaterialKind::kSidewalk:
      c = {70, 70, 70};
      break;
    case MaterialKind::kLeaf:
    case MaterialKind::kTrunk:
      c = {40, 150, 40};
      break;
    default:
      c = {0, 140, 255};
  }
  c *= shade;
  return {cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]), cv::saturate_cast<uchar>(c[2])};
}

TEST(Rig, TheStreetSeenThroughTheRigLooksLikeAStreet) {
  StreetSceneOptions so;
  so.crossroads = true;
  const StreetScene scene = BuildStreetScene(so);
  const RayScene rays = MakeRayScene(scene);
  const RayCaster caster(rays);
  RigOptions ro;
  ro.width_px = 480;
  ro.height_px = 360;
  ro.equirectangular = true;
  ro.equirectangular_height_px = 240;
  const auto rig = MakeRig(ro);
  TrajectoryOptions to;
  to.start_along_m = -45;
  const auto shots = PlanShots(Trajectory::AlongStreet(scene, to), rig, {});
  for (std::size_t c = 0; c < rig.size(); ++c) {
    const ImageShot& s = shots[rig.size() + c];  // second epoch
    const Camera cam = Camera::Create(rig[c].intrinsics, rig[c].name);
    std::vector<Eigen::Vector3d> dirs;
    std::vector<std::uint8_t> valid;
    cam.UnprojectImage(dirs, valid);
    std::vector<Ray> batch(dirs.size());
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      batch[i].origin_enu = s.true_pose.C_world;
      batch[i].direction = valid[i] ? Eigen::Vector3f(s.true_pose.WorldFromCameraDirection(dirs[i]).cast<float>())
                                    : Eigen::Vector3f::UnitZ();
      if (!valid[i]) batch[i].t_far = 0, batch[i].t_near = 1;
    }
    std::vector<Hit> hits(batch.size());
    caster.Intersect(batch, hits);
    cv::Mat img(cam.height_px(), cam.width_px(), CV_8UC3);
    std::size_t sky = 0, building = 0, ground = 0;
    for (std::size_t i = 0; i < hits.size(); ++i) {
      img.at<cv::Vec3b>(static_cast<int>(i / cam.width_px()), static_cast<int>(i % cam.width_px())) =
          Colour(scene, hits[i]);
      sky += !hits[i].hit();
      building += hits[i].cls == GeometryClass::kBuilding;
      ground += hits[i].cls == GeometryClass::kGround;
    }
    const double n = static_cast<double>(hits.size());
    cv::imwrite((std::filesystem::path(SKYDOME_BINARY_DIR) / ("street_" + rig[c].name + ".png")).string(), img);
    EXPECT_GT(building / n, 0.05) << rig[c].name;
    if (rig[c].name == "up_left" || rig[c].name == "up_right" || rig[c].name == "pano")
      EXPECT_GT(sky / n, 0.03) << rig[c].name;
    if (rig[c].name == "front" || rig[c].name == "back") EXPECT_GT(ground / n, 0.1) << rig[c].name;
    std::printf("%-8s sky %.3f building %.3f ground %.3f\n", rig[c].name.c_str(), sky / n, building / n, ground / n);
  }
}

}  // namespace
}  // namespace skydome
