// The ray caster against closed forms: boxes, spheres, discs, grazing rays, rays from inside, an
// empty scene, ray intervals, ids and classes, georeferenced offsets, and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "lidar/ray_test_shapes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/lidar/ray_scene.hpp"

namespace skydome {
namespace {

using test::BoxFace;
using test::BoxTriangle;
using test::FaceNormal;
using test::MakeBox;

constexpr float kInf = std::numeric_limits<float>::infinity();
const RayCastMode kAllModes[] = {RayCastMode::kPacket16, RayCastMode::kPacket8,
                                 RayCastMode::kStream, RayCastMode::kSingleRay};

Ray MakeRay(const Eigen::Vector3d& origin, const Eigen::Vector3f& direction, float t_near = 0.0f,
            float t_far = kInf) {
  Ray r;
  r.origin_enu = origin;
  r.direction = direction;
  r.t_near = t_near;
  r.t_far = t_far;
  return r;
}

std::vector<Hit> IntersectAll(const RayScene& scene, const std::vector<Ray>& rays,
                              RayCasterOptions options = {}) {
  std::vector<Hit> hits(rays.size());
  RayCaster(scene, options).Intersect(rays, hits);
  return hits;
}

std::vector<std::uint8_t> OccludedAll(const RayScene& scene, const std::vector<Ray>& rays,
                                      RayCasterOptions options = {}) {
  std::vector<std::uint8_t> occluded(rays.size());
  RayCaster(scene, options).Occluded(rays, occluded);
  return occluded;
}

RayCasterOptions WithMode(RayCastMode mode) {
  RayCasterOptions options;
  options.mode = mode;
  return options;
}

// Box [0,2] x [0,3] x [0,4] seen from outside: distances to each face, outward normals, and the
// triangle that holds the hit point.
TEST(RayCasterBox, PerpendicularRaysHitEachFaceAtItsDistance) {
  const Eigen::Vector3d lo(0, 0, 0), hi(2, 3, 4);
  RayScene scene;
  scene.AddMesh(MakeBox(lo, hi), GeometryClass::kBuilding);
  scene.Commit();
  struct Case {
    Eigen::Vector3d origin;
    Eigen::Vector3f dir;
    double distance;
    BoxFace face;
    double s, w;  // fractions along the face's b-a and d-a edges
  };
  const Case cases[] = {
      {{-5, 1.0, 3.0}, {1, 0, 0}, 5.0, test::kMinusX, 3.0 / 4.0, 1.0 / 3.0},   // s along z, w along y
      {{7, 0.6, 1.0}, {-1, 0, 0}, 5.0, test::kPlusX, 0.2, 0.25},               // s along y, w along z
      {{0.5, -2.5, 3.5}, {0, 1, 0}, 2.5, test::kMinusY, 0.25, 0.875},         // s along x, w along z
      {{1.5, 10, 0.5}, {0, -1, 0}, 7.0, test::kPlusY, 0.125, 0.75},           // s along z, w along x
      {{1.9, 0.3, -1.25}, {0, 0, 1}, 1.25, test::kMinusZ, 0.1, 0.95},         // s along y, w along x
      {{0.2, 2.7, 9}, {0, 0, -1}, 5.0, test::kPlusZ, 0.1, 0.9},               // s along x, w along y
  };
  for (RayCastMode mode : kAllModes) {
    std::vector<Ray> rays;
    for (const Case& c : cases) rays.push_back(MakeRay(c.origin, c.dir));
    const std::vector<Hit> hits = IntersectAll(scene, rays, WithMode(mode));
    for (std::size_t i = 0; i < std::size(cases); ++i) {
      const Case& c = cases[i];
      SCOPED_TRACE(testing::Message() << "mode " << int(mode) << " case " << i);
      ASSERT_TRUE(hits[i].hit());
      EXPECT_NEAR(hits[i].distance_m, c.distance, 1e-5);
      EXPECT_EQ(hits[i].geometry_id, 0u);
      EXPECT_EQ(hits[i].primitive_id, BoxTriangle(c.face, c.s, c.w));
      EXPECT_EQ(hits[i].cls, GeometryClass::kBuilding);
      EXPECT_TRUE(hits[i].normal_enu.isApprox(FaceNormal(c.face), 1e-6f))
          << hits[i].normal_enu.transpose();
    }
  }
}

TEST(RayCasterBox, ObliqueRayDistanceIsPlaneIntersection) {
  RayScene scene;
  scene.AddMesh(MakeBox({0, 0, 0}, {2, 3, 4}), GeometryClass::kBuilding);
  scene.Commit();
  // From (-3, -1, 0.5) towards +x face... aim at the -x face point (0, 1.4, 2.2).
  const Eigen::Vector3d origin(-3, -1, 0.5), target(0, 1.4, 2.2);
  const Eigen::Vector3f dir = (target - origin).cast<float>() * 7.0f;  // not unit on purpose
  const std::vector<Hit> hits = IntersectAll(scene, {MakeRay(origin, dir)});
  ASSERT_TRUE(hits[0].hit());
  EXPECT_NEAR(hits[0].distance_m, (target - origin).norm(), 2e-6 * (target - origin).norm());
  EXPECT_TRUE(hits[0].normal_enu.isApprox(-Eigen::Vector3f::UnitX(), 1e-6f));
}

TEST(RayCasterBox, RaysFromInsideHitTheInsideFace) {
  const Eigen::Vector3d lo(-1, -2, -3), hi(1, 2, 3);
  RayScene scene;
  scene.AddMesh(MakeBox(lo, hi), GeometryClass::kOther);
  scene.Commit();
  const Eigen::Vector3d centre(0.1, 0.2, 0.3);  // off the diagonals: no edge ties
  std::vector<Ray> rays;
  const Eigen::Vector3f dirs[6] = {-Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitX(),
                                   -Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitY(),
                                   -Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitZ()};
  for (const auto& d : dirs) rays.push_back(MakeRay(centre, d));
  const double expected[6] = {1.1, 0.9, 2.2, 1.8, 3.3, 2.7};
  for (RayCastMode mode : kAllModes) {
    const std::vector<Hit> hits = IntersectAll(scene, rays, WithMode(mode));
    for (int f = 0; f < 6; ++f) {
      SCOPED_TRACE(testing::Message() << "mode " << int(mode) << " face " << f);
      ASSERT_TRUE(hits[f].hit());
      EXPECT_NEAR(hits[f].distance_m, expected[f], 1e-6);
      // The geometric normal is the face's outward one, seen from behind.
      EXPECT_TRUE(hits[f].normal_enu.isApprox(FaceNormal(BoxFace(f)), 1e-6f));
      EXPECT_EQ(hits[f].primitive_id / 2, static_cast<std::uint32_t>(f));
    }
    EXPECT_EQ(OccludedAll(scene, rays, WithMode(mode)), std::vector<std::uint8_t>(6, 1));
  }
}

}  // namespace
}  // namespace skydome
