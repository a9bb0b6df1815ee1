// The ray-casting scene: local origin, bounds, ids, classes, counts, and the inputs it refuses.
#include <gtest/gtest.h>

#include <embree3/rtcore.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "../../lidar/src/embree_scene.hpp"
#include "lidar/ray_test_shapes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/lidar/ray_scene.hpp"

namespace skydome {
namespace {

using test::MakeBox;

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(RayScene, LocalOriginIsTheCentreOfTheFirstGeometryBounds) {
  RayScene scene;
  EXPECT_FALSE(scene.local_origin_enu().has_value());
  scene.AddMesh(TriangleMesh{}, GeometryClass::kBuilding);  // empty: does not fix the origin
  EXPECT_FALSE(scene.local_origin_enu().has_value());
  scene.AddMesh(MakeBox({1e7 - 4, 2e6, 90}, {1e7 + 6, 2e6 + 20, 130}), GeometryClass::kBuilding);
  ASSERT_TRUE(scene.local_origin_enu().has_value());
  EXPECT_EQ(*scene.local_origin_enu(), Eigen::Vector3d(1e7 + 1, 2e6 + 10, 110));
  const std::vector<Eigen::Vector3d> far = {{0, 0, 0}};
  const std::vector<float> radius = {1.0f};
  scene.AddDiscs(far, radius, {}, {});
  EXPECT_EQ(*scene.local_origin_enu(), Eigen::Vector3d(1e7 + 1, 2e6 + 10, 110));  // kept
  // The second geometry lies 1e7 m from the local origin: the precision figure says so.
  EXPECT_GT(scene.stats().max_local_coordinate_m, 9.9e6);
}

TEST(RayScene, GivenLocalOriginIsKept) {
  RaySceneOptions options;
  options.local_origin_enu = Eigen::Vector3d(5, 6, 7);
  RayScene scene(options);
  scene.AddMesh(MakeBox({100, 100, 0}, {101, 102, 3}), GeometryClass::kBuilding);
  EXPECT_EQ(*scene.local_origin_enu(), Eigen::Vector3d(5, 6, 7));
  EXPECT_DOUBLE_EQ(scene.stats().max_local_coordinate_m, 96.0);
  RaySceneOptions bad;
  bad.local_origin_enu = Eigen::Vector3d(0, std::nan(""), 0);
  EXPECT_THROW(RayScene{bad}, InputError);
  RaySceneOptions bad_threads;
  bad_threads.build_threads = -2;
  EXPECT_THROW(RayScene{bad_threads}, InputError);
}

TEST(RayScene, BoundsCoverMeshesAndDiscsPaddedByTheirRadius) {
  RayScene scene;
  EXPECT_TRUE(scene.bounds_enu().isEmpty());
  scene.AddMesh(MakeBox({0, 0, 0}, {2, 3, 4}), GeometryClass::kBuilding);
  const std::vector<Eigen::Vector3d> centres = {{10, -1, 2}, {-3, 1, 8}};
  const std::vector<float> radii = {0.5f, 0.25f};
  scene.AddDiscs(centres, radii, {}, {});
  scene.Commit();
  EXPECT_TRUE(scene.bounds_enu().min().isApprox(Eigen::Vector3d(-3.25, -1.5, 0)));
  EXPECT_TRUE(scene.bounds_enu().max().isApprox(Eigen::Vector3d(10.5, 3, 8.25)));
}

TEST(RayScene, IdsKindsClassesAndCounts) {
  RayScene scene;
  TriangleMesh box = MakeBox({0, 0, 0}, {1, 1, 1});
  box.geometry_class.assign(12, GeometryClass::kBuilding);
  box.geometry_class[11] = GeometryClass::kVegetation;
  const std::vector<Eigen::Vector3d> centres = {{5, 5, 5}, {6, 6, 6}, {7, 7, 7}};
  const std::vector<float> radii = {0.1f, 0.2f, 0.3f};
  const std::vector<Eigen::Vector3f> normals = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  const std::vector<GeometryClass> classes = {GeometryClass::kGround, GeometryClass::kOther,
                                              GeometryClass::kBuilding};
  EXPECT_EQ(scene.AddMesh(box, GeometryClass::kGround), 0u);
  EXPECT_EQ(scene.AddMesh(MakeBox({3, 0, 0}, {4, 1, 1}), GeometryClass::kGround), 1u);
  EXPECT_EQ(scene.AddDiscs(centres, radii, {}, classes), 2u);
  EXPECT_EQ(scene.AddDiscs(centres, radii, normals, {}), 3u);
  scene.Commit();
  EXPECT_TRUE(scene.committed());
  EXPECT_EQ(scene.geometry_count(), 4u);
  EXPECT_EQ(scene.geometry_kind(0), SceneGeometryKind::kTriangles);
  EXPECT_EQ(scene.geometry_kind(2), SceneGeometryKind::kViewFacingDiscs);
  EXPECT_EQ(scene.geometry_kind(3), SceneGeometryKind::kOrientedDiscs);
  EXPECT_EQ(scene.primitive_class(0, 0), GeometryClass::kBuilding);  // the mesh's own classes win
  EXPECT_EQ(scene.primitive_class(0, 11), GeometryClass::kVegetation);
  EXPECT_EQ(scene.primitive_class(1, 5), GeometryClass::kGround);  // the default class
  EXPECT_EQ(scene.primitive_class(2, 1), GeometryClass::kOther);
  EXPECT_EQ(scene.primitive_class(3, 2), GeometryClass::kUnknown);  // no classes given
  EXPECT_THROW(scene.primitive_class(0, 12), std::out_of_range);
  EXPECT_THROW(scene.primitive_class(4, 0), std::out_of_range);
  EXPECT_EQ(scene.stats().geometries, 4u);
  EXPECT_EQ(scene.stats().triangles, 24u);
  EXPECT_EQ(scene.stats().discs, 6u);
  EXPECT_EQ(scene.stats().degenerate_triangles, 0u);
}

TEST(RayScene, DegenerateTrianglesAreCountedAndNeverHit) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2},   // collinear
                    {0, 0, 3},   // repeated vertex
                    {0, 1, 3}};  // a real one
  RayScene scene;
  scene.AddMesh(mesh, GeometryClass::kOther);
  scene.Commit();
  EXPECT_EQ(scene.stats().degenerate_triangles, 2u);
  const RayCaster caster(scene);
  std::vector<Ray> rays(2);
  rays[0].origin_enu = {0.5, 0.0,
                        1.0};  // onto the collinear triangle's line (and the real one's edge)
  rays[0].direction = {0, 0, -1};
  rays[1].origin_enu = {0.25, 0.25, 1.0};  // inside the real triangle
  rays[1].direction = {0, 0, -1};
  std::vector<Hit> hits(2);
  caster.Intersect(rays, hits);
  ASSERT_TRUE(hits[1].hit());
  EXPECT_EQ(hits[1].primitive_id, 2u);
  EXPECT_NEAR(hits[1].distance_m, 1.0, 1e-6);
  if (hits[0].hit()) EXPECT_EQ(hits[0].primitive_id, 2u);  // the edge of the real one, if any
}

TEST(RayScene, MeshInputErrorsNameTheSourceAndIndex) {
  RayScene scene;
  TriangleMesh bad_vertex = MakeBox({0, 0, 0}, {1, 1, 1});
  bad_vertex.vertices[5].y() = std::numeric_limits<double>::infinity();
  const std::string m1 =
      MessageOf([&] { scene.AddMesh(bad_vertex, GeometryClass::kOther, "a.gml"); });
  EXPECT_TRUE(Contains(m1, "a.gml") && Contains(m1, "vertex 5")) << m1;

  TriangleMesh bad_index = MakeBox({0, 0, 0}, {1, 1, 1});
  bad_index.triangles[7][2] = 8;
  const std::string m2 =
      MessageOf([&] { scene.AddMesh(bad_index, GeometryClass::kOther, "b.obj"); });
  EXPECT_TRUE(Contains(m2, "b.obj") && Contains(m2, "triangle 7")) << m2;

  TriangleMesh bad_classes = MakeBox({0, 0, 0}, {1, 1, 1});
  bad_classes.geometry_class.assign(5, GeometryClass::kBuilding);
  const std::string m3 =
      MessageOf([&] { scene.AddMesh(bad_classes, GeometryClass::kOther, "c.ply"); });
  EXPECT_TRUE(Contains(m3, "c.ply") && Contains(m3, "geometry_class")) << m3;
  EXPECT_EQ(scene.geometry_count(), 0u);  // nothing half-added
}

TEST(RayScene, DiscInputErrorsNameTheSourceAndIndex) {
  RayScene scene;
  std::vector<Eigen::Vector3d> centres(10, Eigen::Vector3d(1, 2, 3));
  std::vector<float> radii(10, 0.1f);
  std::vector<Eigen::Vector3f> normals(10, Eigen::Vector3f::UnitZ());
  const std::vector<GeometryClass> classes(10, GeometryClass::kGround);
  auto add = [&] { scene.AddDiscs(centres, radii, normals, classes, "scan.las"); };
  for (float bad : {0.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(),
                    std::numeric_limits<float>::infinity()}) {
    radii[4] = bad;
    const std::string m = MessageOf(add);
    EXPECT_TRUE(Contains(m, "scan.las") && Contains(m, "radius") && Contains(m, "point 4")) << m;
  }
  radii[4] = 0.1f;
  centres[6].z() = std::nan("");
  const std::string m_centre = MessageOf(add);
  EXPECT_TRUE(Contains(m_centre, "centre") && Contains(m_centre, "point 6")) << m_centre;
  centres[6].z() = 3.0;
  normals[8] = Eigen::Vector3f::Zero();
  const std::string m_normal = MessageOf(add);
  EXPECT_TRUE(Contains(m_normal, "normal") && Contains(m_normal, "point 8")) << m_normal;
  normals[8] = Eigen::Vector3f(0, 0, std::nanf(""));
  EXPECT_TRUE(Contains(MessageOf(add), "point 8"));
  normals[8] = Eigen::Vector3f::UnitX();
  radii.pop_back();
  EXPECT_TRUE(Contains(MessageOf(add), "9 radii for 10 points"));
  radii.push_back(0.1f);
  normals.pop_back();
  EXPECT_TRUE(Contains(MessageOf(add), "9 normals for 10 points"));
  normals.push_back(Eigen::Vector3f::UnitX());
  EXPECT_NO_THROW(add());
  EXPECT_EQ(scene.geometry_count(), 1u);
}

// A point cloud as discs: LAS codes give the classes (2 ground, 5 vegetation, 6 building, 1
// unknown), its normals make the discs oriented, and the hits say so.
TEST(RayScene, PointCloudBecomesDiscsWithLasClasses) {
  PointCloud cloud;
  cloud.xyz = {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {30, 0, 0}};
  cloud.las_class = {2, 5, 6, 1};
  cloud.normals.assign(4, Eigen::Vector3f::UnitZ());
  const std::vector<float> radii(4, 0.5f);
  RayScene scene;
  const std::uint32_t id = scene.AddPointCloud(cloud, radii, GeometryClass::kOther, "scan.las");
  scene.Commit();
  EXPECT_EQ(scene.geometry_kind(id), SceneGeometryKind::kOrientedDiscs);
  std::vector<Ray> rays(4);
  for (int i = 0; i < 4; ++i) {
    rays[i].origin_enu = cloud.xyz[i] + Eigen::Vector3d(0.2, -0.1, 3.0);
    rays[i].direction = -Eigen::Vector3f::UnitZ();
  }
  std::vector<Hit> hits(4);
  RayCaster(scene).Intersect(rays, hits);
  const GeometryClass expected[] = {GeometryClass::kGround, GeometryClass::kVegetation,
                                    GeometryClass::kBuilding, GeometryClass::kUnknown};
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(hits[i].hit()) << i;
    EXPECT_EQ(hits[i].primitive_id, static_cast<std::uint32_t>(i));
    EXPECT_EQ(hits[i].cls, expected[i]);
    EXPECT_NEAR(hits[i].distance_m, 3.0, 1e-6);
  }
  // Without LAS codes the default class applies; without normals the discs face the rays.
  PointCloud plain;
  plain.xyz = cloud.xyz;
  RayScene second;
  second.AddPointCloud(plain, radii, GeometryClass::kVegetation);
  EXPECT_EQ(second.primitive_class(0, 3), GeometryClass::kVegetation);
  EXPECT_EQ(second.geometry_kind(0), SceneGeometryKind::kViewFacingDiscs);
  PointCloud short_codes = cloud;
  short_codes.las_class.pop_back();
  EXPECT_TRUE(Contains(
      MessageOf([&] { second.AddPointCloud(short_codes, radii, GeometryClass::kOther, "x.las"); }),
      "3 classification codes for 4 points"));
}

TEST(RayScene, NothingCanBeAddedAfterCommit) {
  RayScene scene;
  scene.Commit();
  EXPECT_TRUE(scene.committed());
  EXPECT_THROW(scene.AddMesh(MakeBox({0, 0, 0}, {1, 1, 1}), GeometryClass::kOther),
               std::logic_error);
  EXPECT_THROW(scene.AddDiscs({}, {}, {}, {}), std::logic_error);
}

TEST(RayScene, MovedSceneStillCasts) {
  RayScene first;
  first.AddMesh(MakeBox({0, 0, 0}, {1, 1, 1}), GeometryClass::kBuilding);
  RayScene scene = std::move(first);
  scene.Commit();
  std::vector<Ray> rays(1);
  rays[0].origin_enu = {0.3, 0.4, 5.0};
  rays[0].direction = {0, 0, -1};
  std::vector<Hit> hits(1);
  RayCaster(scene).Intersect(rays, hits);
  EXPECT_NEAR(hits[0].distance_m, 4.0, 1e-6);
  // A caster made before the move keeps working after it (it holds the scene's pimpl).
  const RayCaster caster(scene);
  RayScene moved_again = std::move(scene);
  hits[0] = Hit{};
  caster.Intersect(rays, hits);
  EXPECT_NEAR(hits[0].distance_m, 4.0, 1e-6);
  EXPECT_TRUE(moved_again.committed());
}

// Embree reports errors through the device callback; they come back as ProcessingError with
// Embree's message. Provoked here by giving a triangle mesh a vertex buffer of bytes.
TEST(EmbreeErrorSink, EmbreeErrorsBecomeProcessingErrorsWithTheMessage) {
  EmbreeErrorSink sink;
  RTCDevice device = NewEmbreeDevice(sink);
  EXPECT_NO_THROW(sink.ThrowIfError("nothing yet"));
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_UCHAR, 1, 3);
  try {
    sink.ThrowIfError("test commit");
    ADD_FAILURE() << "no error was recorded";
  } catch (const ProcessingError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(Contains(what, "Embree error during test commit")) << what;
    EXPECT_GT(what.size(), std::string("Embree error during test commit: ").size() + 5) << what;
  }
  EXPECT_NO_THROW(sink.ThrowIfError("after"));  // reported once
  rtcReleaseGeometry(geometry);
  rtcReleaseDevice(device);
}

}  // namespace
}  // namespace skydome
