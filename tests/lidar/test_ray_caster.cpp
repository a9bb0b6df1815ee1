// The ray caster against closed forms: boxes, spheres, discs, grazing rays, rays from inside, an
// empty scene, ray intervals, ids and classes, georeferenced offsets, and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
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
      {{-5, 1.0, 3.0}, {1, 0, 0}, 5.0, test::kMinusX, 3.0 / 4.0, 1.0 / 3.0},  // s along z, w along
                                                                              // y
      {{7, 0.6, 1.0}, {-1, 0, 0}, 5.0, test::kPlusX, 0.2, 0.25},       // s along y, w along z
      {{0.5, -2.5, 3.5}, {0, 1, 0}, 2.5, test::kMinusY, 0.25, 0.875},  // s along x, w along z
      {{1.5, 10, 0.5}, {0, -1, 0}, 7.0, test::kPlusY, 0.125, 0.75},    // s along z, w along x
      {{1.9, 0.3, -1.25}, {0, 0, 1}, 1.25, test::kMinusZ, 0.1, 0.95},  // s along y, w along x
      {{0.2, 2.7, 9}, {0, 0, -1}, 5.0, test::kPlusZ, 0.1, 0.9},        // s along x, w along y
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

// A ray in the plane of the top face: the face itself is edge-on (never hit, no NaN), and the
// watertight test catches the top edge of the -x face it enters through.
TEST(RayCasterBox, GrazingRayInTheTopFacePlaneEntersThroughTheEdge) {
  RayScene scene;
  scene.AddMesh(MakeBox({0, 0, 0}, {2, 3, 4}), GeometryClass::kBuilding);
  scene.Commit();
  const std::vector<Ray> rays = {
      MakeRay({-1, 1.3, 4.0}, {1, 0, 0}),         // exactly in the plane z = 4
      MakeRay({-1, 1.3, 4.0 + 1e-4}, {1, 0, 0}),  // just above: misses everything
      MakeRay({-1, 1.3, 4.0 - 1e-4}, {1, 0, 0}),  // just below: the -x face
  };
  for (RayCastMode mode : kAllModes) {
    SCOPED_TRACE(testing::Message() << "mode " << int(mode));
    const std::vector<Hit> hits = IntersectAll(scene, rays, WithMode(mode));
    ASSERT_TRUE(hits[0].hit());
    EXPECT_NEAR(hits[0].distance_m, 1.0, 1e-6);
    EXPECT_TRUE(std::isfinite(hits[0].normal_enu.squaredNorm()));
    EXPECT_FALSE(hits[1].hit());
    EXPECT_TRUE(std::isinf(hits[1].distance_m));
    ASSERT_TRUE(hits[2].hit());
    EXPECT_NEAR(hits[2].distance_m, 1.0, 1e-6);
    EXPECT_EQ(hits[2].primitive_id / 2, static_cast<std::uint32_t>(test::kMinusX));
    EXPECT_EQ(OccludedAll(scene, rays, WithMode(mode)), (std::vector<std::uint8_t>{1, 0, 1}));
  }
}

// 0.03 degrees above the top face: a hit on the top face where the descending ray meets z = 4.
// The distance is ill-conditioned (a position error dz moves it by dz / sin(angle)), so the
// tolerance is that bound with dz a few float ulps of the coordinates.
TEST(RayCasterBox, NearlyGrazingRayHitsTheTopFaceWithinItsConditioning) {
  RayScene scene;
  scene.AddMesh(MakeBox({0, 0, 0}, {2, 3, 4}), GeometryClass::kBuilding);
  scene.Commit();
  const Eigen::Vector3d origin(-1, 1.3, 4.001);
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 0, -0.0005).normalized();
  const double t_expected = (origin.z() - 4.0) / -dir.z();
  const double sin_angle = -dir.z();
  const double tol = 8.0 * 4.0 * std::numeric_limits<float>::epsilon() / sin_angle;
  for (RayCastMode mode : kAllModes) {
    const std::vector<Hit> hits =
        IntersectAll(scene, {MakeRay(origin, dir.cast<float>())}, WithMode(mode));
    ASSERT_TRUE(hits[0].hit());
    EXPECT_NEAR(hits[0].distance_m, t_expected, tol);
    EXPECT_EQ(hits[0].primitive_id / 2, static_cast<std::uint32_t>(test::kPlusZ));
    EXPECT_TRUE(hits[0].normal_enu.isApprox(Eigen::Vector3f::UnitZ(), 1e-6f));
  }
}

// A finely tessellated sphere: every hit lies between the sphere and the planes of its
// triangles. A triangle with vertices on the sphere of radius R and circumradius rho lies in a
// plane at h = sqrt(R^2 - rho^2) from the centre, so a ray through the centre meets the mesh at a
// radius in [h, R]; its face normal is within atan(rho / h) of the radial direction.
TEST(RayCasterSphere, HitsLieWithinTheTessellationBound) {
  const Eigen::Vector3d centre(3, -2, 5);
  const double radius = 10.0;
  const TriangleMesh mesh = test::MakeIcosphere(centre, radius, 5);
  double rho_max = 0.0;
  for (const auto& t : mesh.triangles) {
    rho_max = std::max(
        rho_max, test::Circumradius(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]));
  }
  const double h = std::sqrt(radius * radius - rho_max * rho_max);
  ASSERT_LT(radius - h, 3e-3);  // the bound is tight enough to mean something (2.8 mm)
  const double tol = 1e-5;      // float rounding of coordinates ~ 10 m
  const double max_angle = std::atan(rho_max / h) + 1e-5;

  RayScene scene;
  scene.AddMesh(mesh, GeometryClass::kOther);
  scene.Commit();
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss;
  std::vector<Ray> from_outside, from_centre;
  std::vector<Eigen::Vector3d> radial;
  const double far = 30.0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d u = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    radial.push_back(u);
    from_outside.push_back(MakeRay(centre + far * u, (-u).cast<float>()));
    from_centre.push_back(MakeRay(centre, u.cast<float>()));
  }
  for (RayCastMode mode : kAllModes) {
    SCOPED_TRACE(testing::Message() << "mode " << int(mode));
    const std::vector<Hit> outside = IntersectAll(scene, from_outside, WithMode(mode));
    const std::vector<Hit> inside = IntersectAll(scene, from_centre, WithMode(mode));
    for (std::size_t i = 0; i < radial.size(); ++i) {
      ASSERT_TRUE(outside[i].hit() && inside[i].hit()) << i;
      EXPECT_GE(outside[i].distance_m, far - radius - tol);
      EXPECT_LE(outside[i].distance_m, far - h + tol);
      EXPECT_GE(inside[i].distance_m, h - tol);
      EXPECT_LE(inside[i].distance_m, radius + tol);
      const double angle = std::acos(
          std::min(1.0, static_cast<double>(outside[i].normal_enu.cast<double>().dot(radial[i]))));
      EXPECT_LE(angle, max_angle) << i;
    }
  }
}

// View-facing discs: the hit is on the plane through the centre facing the ray, at
// t = (c - o) . d; the ray hits when it passes within the radius of the centre.
TEST(RayCasterDiscs, ViewFacingDiscHitsInsideTheRadiusAndMissesOutside) {
  const Eigen::Vector3d c(5, 1, 2);
  const float r = 0.5f;
  RayScene scene;
  const std::vector<Eigen::Vector3d> centres = {c};
  const std::vector<float> radii = {r};
  const std::vector<GeometryClass> classes = {GeometryClass::kVegetation};
  scene.AddDiscs(centres, radii, {}, classes);
  scene.Commit();
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0.1, 0.05).normalized();
  const Eigen::Vector3d e = d.cross(Eigen::Vector3d::UnitZ()).normalized();  // perpendicular to d
  const std::vector<Ray> rays = {
      MakeRay(c - 10.0 * d, d.cast<float>()),                  // through the centre
      MakeRay(c - 10.0 * d + 0.999 * r * e, d.cast<float>()),  // just inside the rim
      MakeRay(c - 10.0 * d + 1.001 * r * e, d.cast<float>()),  // just outside
      MakeRay(c + 10.0 * d, (-d).cast<float>()),               // from the other side
  };
  for (RayCastMode mode : kAllModes) {
    SCOPED_TRACE(testing::Message() << "mode " << int(mode));
    const std::vector<Hit> hits = IntersectAll(scene, rays, WithMode(mode));
    for (int i : {0, 1, 3}) {
      ASSERT_TRUE(hits[i].hit()) << i;
      EXPECT_NEAR(hits[i].distance_m, 10.0, 1e-5);
      EXPECT_EQ(hits[i].cls, GeometryClass::kVegetation);
      EXPECT_EQ(hits[i].primitive_id, 0u);
      EXPECT_TRUE(hits[i].normal_enu.isApprox(-rays[i].direction.normalized(), 1e-6f));
    }
    EXPECT_FALSE(hits[2].hit());
    EXPECT_EQ(OccludedAll(scene, rays, WithMode(mode)), (std::vector<std::uint8_t>{1, 1, 0, 1}));
  }
}

// Oriented discs: the hit is where the ray meets the disc's plane, t = (c - o) . n / (d . n),
// and counts when that point is within the radius of the centre.
TEST(RayCasterDiscs, OrientedDiscHitsItsPlaneWithinTheRadius) {
  const Eigen::Vector3d c(-2, 4, 1.5);
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, 0.3, 1.0).normalized();
  const float r = 0.4f;
  RayScene scene;
  const std::vector<Eigen::Vector3d> centres = {c};
  const std::vector<float> radii = {r};
  const std::vector<Eigen::Vector3f> normals = {(3.0 * n).cast<float>()};  // normalised inside
  scene.AddDiscs(centres, radii, normals, {});
  scene.Commit();
  EXPECT_EQ(scene.geometry_kind(0), SceneGeometryKind::kOrientedDiscs);
  const Eigen::Vector3d d = Eigen::Vector3d(0.5, -0.2, -1.0).normalized();
  const Eigen::Vector3d in_plane = n.cross(Eigen::Vector3d::UnitX()).normalized();
  auto ray_through = [&](double s) {
    const Eigen::Vector3d p = c + s * r * in_plane;
    return MakeRay(p - 7.0 * d, d.cast<float>());
  };
  const Eigen::Vector3d along_plane = n.cross(in_plane).normalized();
  const std::vector<Ray> rays = {
      ray_through(0.0), ray_through(0.99), ray_through(1.01),
      MakeRay(c - 3.0 * along_plane, along_plane.cast<float>()),  // edge-on: misses
  };
  for (RayCastMode mode : kAllModes) {
    SCOPED_TRACE(testing::Message() << "mode " << int(mode));
    const std::vector<Hit> hits = IntersectAll(scene, rays, WithMode(mode));
    for (int i : {0, 1}) {
      ASSERT_TRUE(hits[i].hit()) << i;
      EXPECT_NEAR(hits[i].distance_m, 7.0, 1e-5);
      EXPECT_EQ(hits[i].cls, GeometryClass::kUnknown);
      EXPECT_TRUE(hits[i].normal_enu.isApprox(n.cast<float>(), 1e-5f))
          << hits[i].normal_enu.transpose();
    }
    EXPECT_FALSE(hits[2].hit());
    EXPECT_FALSE(hits[3].hit());
  }
}

TEST(RayCasterEmpty, EmptySceneMissesEverythingInEveryMode) {
  RayScene scene;
  scene.AddMesh(TriangleMesh{}, GeometryClass::kBuilding);  // no triangles: nothing to hit
  scene.AddDiscs({}, {}, {}, {});
  scene.Commit();
  std::vector<Ray> rays;
  for (int i = 0; i < 100; ++i) {
    rays.push_back(MakeRay({double(i), -double(i), 0.5 * i}, {float(i % 3) - 1.0f, 1.0f, 0.5f}));
  }
  for (RayCastMode mode : kAllModes) {
    const std::vector<Hit> hits = IntersectAll(scene, rays, WithMode(mode));
    for (const Hit& h : hits) {
      EXPECT_FALSE(h.hit());
      EXPECT_TRUE(std::isinf(h.distance_m));
      EXPECT_EQ(h.primitive_id, Hit::kNoId);
    }
    EXPECT_EQ(OccludedAll(scene, rays, WithMode(mode)), std::vector<std::uint8_t>(100, 0));
  }
  std::vector<Hit> none;
  RayCaster(scene).Intersect({}, none);  // zero rays: fine
  SUCCEED();
}

// A box [0,2]^3 on a ray along +x from x = -5: front face at t = 5, back face at t = 7.
TEST(RayCasterInterval, TNearAndTFarAreRespected) {
  RayScene scene;
  scene.AddMesh(MakeBox({0, 0, 0}, {2, 2, 2}), GeometryClass::kBuilding);
  scene.Commit();
  const Eigen::Vector3d o(-5, 1.3, 0.7);
  const Eigen::Vector3f d(2, 0, 0);  // lengths are metres along the unit direction
  const std::vector<Ray> rays = {
      MakeRay(o, d, 0.0f, 4.9f),  // stops short
      MakeRay(o, d, 0.0f, 5.1f),  // reaches the front face
      MakeRay(o, d, 5.1f),        // starts inside: back face
      MakeRay(o, d, 7.1f),        // starts past the box
      MakeRay(o, d, 6.0f, 3.0f),  // empty interval
      MakeRay(o, d, 4.0f, 6.0f),
  };
  const float expected[] = {kInf, 5.0f, 7.0f, kInf, kInf, 5.0f};
  for (RayCastMode mode : kAllModes) {
    SCOPED_TRACE(testing::Message() << "mode " << int(mode));
    const std::vector<Hit> hits = IntersectAll(scene, rays, WithMode(mode));
    const std::vector<std::uint8_t> occluded = OccludedAll(scene, rays, WithMode(mode));
    for (std::size_t i = 0; i < rays.size(); ++i) {
      if (std::isinf(expected[i])) {
        EXPECT_FALSE(hits[i].hit()) << i;
      } else {
        EXPECT_NEAR(hits[i].distance_m, expected[i], 1e-5) << i;
      }
      EXPECT_EQ(occluded[i], std::isinf(expected[i]) ? 0 : 1) << i;
    }
    EXPECT_TRUE(hits[2].normal_enu.isApprox(Eigen::Vector3f::UnitX(), 1e-6f));
  }
}

// A small city: a grid of boxes of varied heights with per-face classes, a ground mesh with its
// default class, and lidar discs, some oriented. Used for the ids, occlusion and determinism.
struct City {
  RayScene scene;
  std::uint32_t boxes_id = 0, ground_id = 0, trees_id = 0, facade_points_id = 0;
};

std::unique_ptr<City> MakeCity(int build_threads = 0) {
  RaySceneOptions options;
  options.build_threads = build_threads;
  auto city = std::make_unique<City>();
  city->scene = RayScene(options);
  TriangleMesh boxes;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      const double height = 5.0 + 3.0 * ((i * 7 + j * 3) % 5);
      const Eigen::Vector3d lo(20.0 * i, 20.0 * j, 0.0), hi = lo + Eigen::Vector3d(12, 14, height);
      const TriangleMesh box = MakeBox(lo, hi);
      const auto base = static_cast<std::uint32_t>(boxes.vertices.size());
      boxes.vertices.insert(boxes.vertices.end(), box.vertices.begin(), box.vertices.end());
      for (std::size_t t = 0; t < box.triangles.size(); ++t) {
        const auto& tri = box.triangles[t];
        boxes.triangles.push_back({base + tri[0], base + tri[1], base + tri[2]});
        // Walls and roof are building; the bottom face is "ground" contact, "other" on purpose.
        boxes.geometry_class.push_back(t / 2 == test::kMinusZ ? GeometryClass::kOther
                                                              : GeometryClass::kBuilding);
      }
    }
  }
  city->boxes_id = city->scene.AddMesh(boxes, GeometryClass::kUnknown, "boxes");
  TriangleMesh ground;
  ground.vertices = {{-50, -50, -0.05}, {250, -50, -0.05}, {250, 250, -0.05}, {-50, 250, -0.05}};
  ground.triangles = {{0, 1, 2}, {0, 2, 3}};
  city->ground_id = city->scene.AddMesh(ground, GeometryClass::kGround, "ground");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> xy(-10.0, 170.0), z(0.5, 12.0);
  std::uniform_real_distribution<float> radius(0.05f, 0.4f);
  std::vector<Eigen::Vector3d> centres;
  std::vector<float> radii;
  std::vector<GeometryClass> classes;
  for (int k = 0; k < 3000; ++k) {
    centres.emplace_back(xy(rng), xy(rng), z(rng));
    radii.push_back(radius(rng));
    classes.push_back(GeometryClass::kVegetation);
  }
  city->trees_id = city->scene.AddDiscs(centres, radii, {}, classes, "trees");
  std::vector<Eigen::Vector3f> normals;
  for (int k = 0; k < 3000; ++k) normals.emplace_back(float(k % 3) - 1.0f, 1.0f, 0.2f);
  city->facade_points_id = city->scene.AddDiscs(centres, radii, normals, {}, "facade points");
  city->scene.Commit();
  return city;
}

std::vector<Ray> RandomRays(int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-20.0, 180.0), z(0.2, 30.0);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<float> t_far(5.0f, 300.0f);
  std::vector<Ray> rays;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d d(gauss(rng), gauss(rng), gauss(rng));
    rays.push_back(
        MakeRay({xy(rng), xy(rng), z(rng)}, d.cast<float>(), 0.0f, i % 4 == 0 ? t_far(rng) : kInf));
  }
  return rays;
}

TEST(RayCasterIds, GeometryPrimitiveAndClassAreReported) {
  const auto city = MakeCity();
  // Straight down onto the roof of box (i, j) = (2, 5): box index 2*8+5 = 21, roof = +z face.
  const Eigen::Vector3d roof_point(20.0 * 2 + 3.0, 20.0 * 5 + 10.0, 100.0);
  // Straight down onto open ground between boxes, away from any disc's reach (z of discs <= 12.4,
  // so a ray from z = 0.45 downwards sees only the ground).
  const Eigen::Vector3d ground_point(17.0, 17.0, 0.45);
  // Up from between the ground (z = -0.05) and the bottom face of box (0, 0): class "other".
  const Eigen::Vector3d under_box(6.0, 3.0, -0.02);
  const std::vector<Ray> rays = {MakeRay(roof_point, -Eigen::Vector3f::UnitZ()),
                                 MakeRay(ground_point, -Eigen::Vector3f::UnitZ()),
                                 MakeRay(under_box, Eigen::Vector3f::UnitZ())};
  for (RayCastMode mode : kAllModes) {
    SCOPED_TRACE(testing::Message() << "mode " << int(mode));
    const std::vector<Hit> hits = IntersectAll(*&city->scene, rays, WithMode(mode));
    ASSERT_TRUE(hits[0].hit());
    if (hits[0].geometry_id == city->boxes_id) {
      const double height = 5.0 + 3.0 * ((2 * 7 + 5 * 3) % 5);
      EXPECT_NEAR(hits[0].distance_m, 100.0 - height, 1e-5);
      EXPECT_EQ(hits[0].primitive_id / 12, 21u);
      EXPECT_EQ(hits[0].primitive_id % 12 / 2, static_cast<std::uint32_t>(test::kPlusZ));
      EXPECT_EQ(hits[0].cls, GeometryClass::kBuilding);
    } else {
      // A disc above the roof took it; then it must be one of the disc geometries.
      EXPECT_TRUE(hits[0].geometry_id == city->trees_id ||
                  hits[0].geometry_id == city->facade_points_id);
    }
    ASSERT_TRUE(hits[1].hit());
    EXPECT_EQ(hits[1].geometry_id, city->ground_id);
    EXPECT_EQ(hits[1].cls, GeometryClass::kGround);
    EXPECT_NEAR(hits[1].distance_m, 0.5, 1e-6);
    ASSERT_TRUE(hits[2].hit());
    EXPECT_EQ(hits[2].geometry_id, city->boxes_id);
    EXPECT_EQ(hits[2].primitive_id % 12 / 2, static_cast<std::uint32_t>(test::kMinusZ));
    EXPECT_EQ(hits[2].cls, GeometryClass::kOther);
    EXPECT_NEAR(hits[2].distance_m, 0.02, 1e-6);
  }
  // Every reported class is the scene's table entry for that primitive.
  const std::vector<Ray> random = RandomRays(3000, 11);
  const std::vector<Hit> hits = IntersectAll(city->scene, random);
  int disc_hits = 0;
  for (const Hit& h : hits) {
    if (!h.hit()) continue;
    EXPECT_EQ(h.cls, city->scene.primitive_class(h.geometry_id, h.primitive_id));
    disc_hits += h.geometry_id == city->trees_id || h.geometry_id == city->facade_points_id;
  }
  EXPECT_GT(disc_hits, 10);
}

TEST(RayCasterOcclusion, OccludedAgreesWithIntersect) {
  const auto city = MakeCity();
  const std::vector<Ray> rays = RandomRays(5000, 5);
  for (RayCastMode mode : kAllModes) {
    SCOPED_TRACE(testing::Message() << "mode " << int(mode));
    const std::vector<Hit> hits = IntersectAll(city->scene, rays, WithMode(mode));
    const std::vector<std::uint8_t> occluded = OccludedAll(city->scene, rays, WithMode(mode));
    int n_hit = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      EXPECT_EQ(occluded[i], hits[i].hit() ? 1 : 0) << i;
      if (hits[i].hit()) {
        ++n_hit;
        EXPECT_LE(hits[i].distance_m, rays[i].t_far);
        EXPECT_GE(hits[i].distance_m, rays[i].t_near);
      }
    }
    EXPECT_GT(n_hit, 1000);
    EXPECT_LT(n_hit, 4900);
  }
}

// A box around ENU (1e7, 1e7, 100): 1e7 m is where a float has 1 m steps. Every face is hit to
// 1 mm from 50 m away, thanks to the local origin.
TEST(RayCasterPrecision, GeoreferencedBoxHitsToOneMillimetre) {
  const Eigen::Vector3d lo(1e7 - 2.123, 1e7 - 3.456, 97.789), hi(1e7 + 2.345, 1e7 + 3.2, 104.567);
  RayScene scene;
  scene.AddMesh(MakeBox(lo, hi), GeometryClass::kBuilding);
  scene.Commit();
  EXPECT_LT(scene.stats().max_local_coordinate_m, 10.0);
  const Eigen::Vector3d p = 0.5 * (lo + hi) + Eigen::Vector3d(0.1234, -0.2345, 0.3456);
  std::vector<Ray> rays;
  std::vector<double> expected;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      Eigen::Vector3d origin = p;
      origin[axis] = side == 0 ? lo[axis] - 50.0 : hi[axis] + 50.0;
      Eigen::Vector3f dir = Eigen::Vector3f::Zero();
      dir[axis] = side == 0 ? 1.0f : -1.0f;
      rays.push_back(MakeRay(origin, dir));
      expected.push_back(50.0);
    }
  }
  // An oblique one from 40 m off, aimed at a known point of the +x face.
  const Eigen::Vector3d target(hi.x(), 1e7 + 1.111, 101.234);
  const Eigen::Vector3d start = target + Eigen::Vector3d(30.0, -20.0, 20.0);
  rays.push_back(MakeRay(start, (target - start).cast<float>()));
  expected.push_back((target - start).norm());
  for (RayCastMode mode : kAllModes) {
    const std::vector<Hit> hits = IntersectAll(scene, rays, WithMode(mode));
    for (std::size_t i = 0; i < rays.size(); ++i) {
      ASSERT_TRUE(hits[i].hit()) << i;
      EXPECT_NEAR(hits[i].distance_m, expected[i], 1e-3) << i;
    }
  }
}

// The control: the same box with the float origin at ENU (0, 0, 0) loses the faces' decimals
// (floats step by 1 m there), so the test above is not passing by accident.
TEST(RayCasterPrecision, WithoutTheLocalOriginTheSameBoxMissesByDecimetres) {
  const Eigen::Vector3d lo(1e7 - 2.123, 1e7 - 3.456, 97.789), hi(1e7 + 2.345, 1e7 + 3.2, 104.567);
  RaySceneOptions options;
  options.local_origin_enu = Eigen::Vector3d::Zero();
  RayScene scene(options);
  scene.AddMesh(MakeBox(lo, hi), GeometryClass::kBuilding);
  scene.Commit();
  EXPECT_GT(scene.stats().max_local_coordinate_m, 9e6);
  const Eigen::Vector3d origin(hi.x() + 50.5, 1e7 + 0.3, 100.0);
  const std::vector<Hit> hits = IntersectAll(scene, {MakeRay(origin, -Eigen::Vector3f::UnitX())});
  ASSERT_TRUE(hits[0].hit());
  EXPECT_GT(std::abs(hits[0].distance_m - 50.5), 0.1);
}

bool SameBits(const Hit& a, const Hit& b) {
  return std::memcmp(&a.distance_m, &b.distance_m, sizeof(float)) == 0 &&
         a.geometry_id == b.geometry_id && a.primitive_id == b.primitive_id && a.cls == b.cls &&
         std::memcmp(a.normal_enu.data(), b.normal_enu.data(), 3 * sizeof(float)) == 0;
}

int CountDifferences(const std::vector<Hit>& a, const std::vector<Hit>& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += !SameBits(a[i], b[i]);
  return n;
}

// Same rays, 1, 2 and 4 threads, several block sizes: bit-identical hits (each ray's result
// depends on that ray alone and is written at its index).
TEST(RayCasterDeterminism, BitIdenticalForAnyThreadCountAndBlockSize) {
  const auto city = MakeCity();
  const std::vector<Ray> rays = RandomRays(20011, 17);  // not a multiple of any block or packet
  for (RayCastMode mode : kAllModes) {
    SCOPED_TRACE(testing::Message() << "mode " << int(mode));
    RayCasterOptions options = WithMode(mode);
    options.threads = 1;
    options.block_size = 1024;
    const std::vector<Hit> reference = IntersectAll(city->scene, rays, options);
    const std::vector<std::uint8_t> reference_occluded = OccludedAll(city->scene, rays, options);
    for (int threads : {2, 4}) {
      for (std::size_t block : {std::size_t{7}, std::size_t{64}, std::size_t{1024}}) {
        options.threads = threads;
        options.block_size = block;
        EXPECT_EQ(CountDifferences(reference, IntersectAll(city->scene, rays, options)), 0)
            << threads << " threads, block " << block;
        EXPECT_EQ(OccludedAll(city->scene, rays, options), reference_occluded);
      }
    }
  }
}

// The BVH built with 1 or 4 threads gives the same answers (Embree's builder is deterministic
// here; were it not, ties between primitives at equal distance could flip).
TEST(RayCasterDeterminism, BitIdenticalForAnyBuildThreadCount) {
  const auto one = MakeCity(1);
  const auto four = MakeCity(4);
  const std::vector<Ray> rays = RandomRays(20000, 23);
  EXPECT_EQ(CountDifferences(IntersectAll(one->scene, rays), IntersectAll(four->scene, rays)), 0);
}

// Packets of 16 and 8, streams and single rays run different Embree kernels. Checked here: the
// hits are bit-identical on this build; the documented fallback promise is 1e-5 m.
TEST(RayCasterDeterminism, ModesAgreeWithSingleRays) {
  const auto city = MakeCity();
  const std::vector<Ray> rays = RandomRays(20000, 29);
  const std::vector<Hit> single =
      IntersectAll(city->scene, rays, WithMode(RayCastMode::kSingleRay));
  for (RayCastMode mode : {RayCastMode::kPacket16, RayCastMode::kPacket8, RayCastMode::kStream}) {
    SCOPED_TRACE(testing::Message() << "mode " << int(mode));
    const std::vector<Hit> hits = IntersectAll(city->scene, rays, WithMode(mode));
    int bitwise_differences = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(hits[i].hit(), single[i].hit()) << i;
      if (!hits[i].hit()) continue;
      EXPECT_NEAR(hits[i].distance_m, single[i].distance_m, 1e-5) << i;
      bitwise_differences += !SameBits(hits[i], single[i]);
    }
    EXPECT_EQ(bitwise_differences, 0);
  }
}

TEST(RayCasterInput, BadRaysAreInputErrorsNamingTheLowestIndex) {
  RayScene scene;
  scene.AddMesh(MakeBox({0, 0, 0}, {1, 1, 1}), GeometryClass::kBuilding);
  scene.Commit();
  RayCasterOptions options;
  options.block_size = 64;
  const RayCaster caster(scene, options);
  auto message_for = [&](std::vector<Ray> rays) -> std::string {
    std::vector<Hit> hits(rays.size());
    try {
      caster.Intersect(rays, hits);
    } catch (const InputError& e) {
      std::vector<std::uint8_t> occluded(rays.size());
      EXPECT_THROW(caster.Occluded(rays, occluded), InputError);
      return e.what();
    }
    return "no error";
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto rays_with = [&](std::size_t index, Ray bad) {
    std::vector<Ray> rays(500, MakeRay({-1, 0.5, 0.5}, {1, 0, 0}));
    rays[index] = bad;
    return rays;
  };
  EXPECT_NE(message_for(rays_with(3, MakeRay({nan, 0, 0}, {1, 0, 0}))).find("ray 3:"),
            std::string::npos);
  EXPECT_NE(message_for(rays_with(7, MakeRay({0, 0, 0}, {0, 0, 0}))).find("ray 7:"),
            std::string::npos);
  EXPECT_NE(message_for(rays_with(9, MakeRay({0, 0, 0}, {1, nan, 0}))).find("ray 9:"),
            std::string::npos);
  EXPECT_NE(message_for(rays_with(11, MakeRay({0, 0, 0}, {1, 0, 0}, -1.0f))).find("ray 11:"),
            std::string::npos);
  EXPECT_NE(message_for(rays_with(13, MakeRay({0, 0, 0}, {1, 0, 0}, 0.0f, nan))).find("ray 13:"),
            std::string::npos);
  EXPECT_NE(message_for(rays_with(15, MakeRay({0, 0, 0}, {1, 0, 0}, kInf))).find("ray 15:"),
            std::string::npos);
  // Two bad rays in different blocks: the lower index is named, whatever thread finished first.
  std::vector<Ray> two = rays_with(450, MakeRay({nan, 0, 0}, {1, 0, 0}));
  two[130] = MakeRay({0, 0, 0}, {0, 0, 0});
  EXPECT_NE(message_for(two).find("ray 130:"), std::string::npos);
}

TEST(RayCasterInput, SizeMismatchAndBadOptionsAreRejected) {
  RayScene scene;
  scene.Commit();
  const RayCaster caster(scene);
  std::vector<Ray> rays(3);
  std::vector<Hit> hits(2);
  EXPECT_THROW(caster.Intersect(rays, hits), std::invalid_argument);
  std::vector<std::uint8_t> occluded(4);
  EXPECT_THROW(caster.Occluded(rays, occluded), std::invalid_argument);
  RayCasterOptions bad_block;
  bad_block.block_size = 0;
  EXPECT_THROW(RayCaster(scene, bad_block), InputError);
  RayCasterOptions bad_threads;
  bad_threads.threads = -1;
  EXPECT_THROW(RayCaster(scene, bad_threads), InputError);
  RayScene uncommitted;
  EXPECT_THROW(RayCaster{uncommitted}, ProcessingError);
}

// Two coplanar copies of a floor: every hit is an exact tie. Which copy wins depends on the
// BVH traversal order, which depends on which rays share a packet, never on threads: with the
// block size fixed (a multiple of 16), any thread count gives the same ids; across modes only
// the distance is promised.
TEST(RayCasterDeterminism, ExactTiesAreResolvedTheSameWayForAnyThreadCount) {
  TriangleMesh floor;
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 40; ++j) floor.vertices.emplace_back(i, j, 0.0);
  }
  for (std::uint32_t i = 0; i < 40; ++i) {
    for (std::uint32_t j = 0; j < 40; ++j) {
      const std::uint32_t v = i * 41 + j;
      floor.triangles.push_back({v, v + 41, v + 42});
      floor.triangles.push_back({v, v + 42, v + 1});
    }
  }
  RayScene scene;
  scene.AddMesh(floor, GeometryClass::kGround, "floor");
  scene.AddMesh(floor, GeometryClass::kOther, "floor copy");
  scene.Commit();
  std::vector<Ray> rays = RandomRays(10000, 31);
  for (Ray& r : rays) {
    r.origin_enu = Eigen::Vector3d(r.origin_enu.x() / 5.0, r.origin_enu.y() / 5.0, 3.0);
    r.direction.z() = -std::abs(r.direction.z()) - 0.5f;
    r.t_far = kInf;
  }
  for (RayCastMode mode : kAllModes) {
    RayCasterOptions options = WithMode(mode);
    options.threads = 1;
    const std::vector<Hit> reference = IntersectAll(scene, rays, options);
    for (int threads : {2, 4}) {
      options.threads = threads;
      EXPECT_EQ(CountDifferences(reference, IntersectAll(scene, rays, options)), 0);
    }
    const std::vector<Hit> single = IntersectAll(scene, rays, WithMode(RayCastMode::kSingleRay));
    for (std::size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(reference[i].hit(), single[i].hit());
      if (reference[i].hit()) EXPECT_NEAR(reference[i].distance_m, single[i].distance_m, 1e-5);
    }
  }
}

}  // namespace
}  // namespace skydome
