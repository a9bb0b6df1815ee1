// The given LoD2 model against the true world: simpler, heights off by <= 0.5 m, buildings missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "skydome/core/camera.hpp"
#include "skydome/core/error.hpp"
#include "support/scratch.hpp"
#include "skydome/lidar/point_cloud_reader.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/lidar/source_to_enu.hpp"
#include "skydome/simulation/given_geometry.hpp"
#include "skydome/simulation/given_geometry_files.hpp"
#include "skydome/simulation/rig.hpp"

namespace skydome {
namespace {

const StreetScene& Scene() {
  static const StreetScene s = BuildStreetScene({});
  return s;
}

double MaxZ(const Lod2Building& b) {
  double z = 0;
  for (const auto& p : b.polygons)
    for (const auto& v : p.ring_enu) z = std::max(z, v.z());
  return z;
}

TEST(GivenGeometry, HeightsOffByAtMostTheOption) {
  const GivenCityModel m = DeriveCityModel(Scene());
  std::map<std::string, const Building*> truth;
  for (const auto& b : Scene().buildings) truth[b.id] = &b;
  double largest = 0;
  int off = 0;
  for (const auto& b : m.buildings) {
    const Building& t = *truth.at(b.id);
    const double dz = MaxZ(b) - t.ridge_height_m;  // the top, from the polygons themselves
    EXPECT_LE(std::abs(dz), 0.5 + 1e-9) << b.id;
    EXPECT_NEAR(dz, b.height_error_m, 1e-9);
    largest = std::max(largest, std::abs(dz));
    off += std::abs(dz) > 0.01;
  }
  EXPECT_GT(largest, 0.25);  // the errors are used, not all zero
  EXPECT_GT(off, static_cast<int>(m.buildings.size()) / 2);
}

TEST(GivenGeometry, BuildingsMissingAsAsked) {
  const GivenCityModel m = DeriveCityModel(Scene());
  EXPECT_EQ(m.dropped_ids.size(), 2u);
  EXPECT_EQ(m.buildings.size() + 2, Scene().buildings.size());
  std::set<std::string> given;
  for (const auto& b : m.buildings) given.insert(b.id);
  for (const auto& id : m.dropped_ids) EXPECT_EQ(given.count(id), 0u);
  GivenGeometryOptions o;
  o.dropped_buildings = 1000;  // never all of them
  EXPECT_EQ(DeriveCityModel(Scene(), o).buildings.size(), 1u);
}

TEST(GivenGeometry, SimplerThanTheTruth) {
  const GivenCityModel m = DeriveCityModel(Scene());
  const TriangleMesh lod2 = TriangulateCityModel(m);
  std::size_t true_building_triangles = 0;
  for (auto c : Scene().mesh.geometry_class) true_building_triangles += c == GeometryClass::kBuilding;
  EXPECT_LT(lod2.triangle_count() * 20, true_building_triangles);
  for (const auto& b : m.buildings) {
    std::map<SurfaceKind, int> kinds;
    for (const auto& p : b.polygons) ++kinds[p.kind];
    EXPECT_EQ(kinds[SurfaceKind::kGround], 1);
    EXPECT_GE(kinds[SurfaceKind::kRoof], 1);
    EXPECT_EQ(kinds[SurfaceKind::kWall], 4);
  }
  for (auto c : lod2.geometry_class) EXPECT_EQ(c, GeometryClass::kBuilding);
}

// Each polygon is planar and wound counter-clockwise seen from outside: its Newell normal points
// away from the building's centre (a second computation, not the code's own winding logic).
TEST(GivenGeometry, PolygonsPlanarAndFacingOut) {
  for (const auto& b : DeriveCityModel(Scene()).buildings) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    int n = 0;
    for (const auto& p : b.polygons)
      for (const auto& v : p.ring_enu) centre += v, ++n;
    centre /= n;
    for (const auto& p : b.polygons) {
      Eigen::Vector3d normal = Eigen::Vector3d::Zero(), mean = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < p.ring_enu.size(); ++k) {
        normal += p.ring_enu[k].cross(p.ring_enu[(k + 1) % p.ring_enu.size()]);
        mean += p.ring_enu[k];
      }
      mean /= p.ring_enu.size();
      normal.normalize();
      EXPECT_GT(normal.dot(mean - centre), 0) << b.id;
      for (const auto& v : p.ring_enu) EXPECT_NEAR(normal.dot(v - mean), 0, 1e-9);
    }
  }
}

TEST(GivenGeometry, BadOptionsAreInputErrors) {
  GivenGeometryOptions o;
  o.max_height_error_m = -1;
  EXPECT_THROW(DeriveCityModel(Scene(), o), InputError);
  o = {};
  o.dropped_buildings = -1;
  EXPECT_THROW(DeriveCityModel(Scene(), o), InputError);
}

TEST(GivenGeometry, FilesForTheManifestReadBack) {
  const auto dir = test::ScratchDir() / "given_files";
  std::filesystem::remove_all(dir);
  const GivenCityModel m = DeriveCityModel(Scene());
  PointCloud lidar;
  lidar.xyz = {{1, 2, 0}, {3, -4, 5.5}};
  lidar.las_class = {2, 6};
  const EnuFrame frame(Geodetic{48.8443, 2.4237, 35.0});
  const auto files = WriteGivenGeometryFiles(dir.string(), m, lidar, frame);
  ASSERT_EQ(files.size(), 4u);
  for (const auto& f : files) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / f.file)) << f.file;
    EXPECT_FALSE(std::filesystem::exists(dir / (f.file + ".partial"))) << f.file;
    if (f.type == "point_cloud") {
      EXPECT_EQ(ReadPointCloud((dir / f.file).string()).las_class, lidar.las_class) << f.file;
    } else {
      const TriangleMesh mesh = LoadMeshEnu((dir / f.file).string(), Crs::Parse(f.crs), 0.0, frame);
      EXPECT_EQ(mesh.triangle_count(), TriangulateCityModel(m).triangle_count()) << f.file;
    }
  }
  EXPECT_EQ(files[0].crs, "lambert93");
  EXPECT_TRUE(files[0].primary && files[1].primary);
}

// A sky mask from the given geometry (LoD2 model, given pose) against the truth (true world, true
// pose) for a camera looking up: close, but not the same (trees, cables, crane, balconies, height
// and pose errors, missing buildings).
TEST(GivenGeometry, MaskFromTheGivenGeometryIsNotTriviallyPerfect) {
  const StreetScene& s = Scene();
  const RayScene truth = MakeRayScene(s);
  RayScene given;
  given.AddMesh(TriangulateCityModel(DeriveCityModel(s)), GeometryClass::kBuilding);
  given.Commit();
  RigOptions ro;
  ro.width_px = 320;
  ro.height_px = 240;
  const auto rig = MakeRig(ro);
  const auto shots = PlanShots(Trajectory::AlongStreet(s, {}), rig, {});
  std::size_t differ = 0, sky = 0, total = 0;
  for (const auto& shot : shots) {
    if (rig[shot.camera].name != "up_left" && rig[shot.camera].name != "up_right") continue;
    const Camera cam = Camera::Create(rig[shot.camera].intrinsics, "up");
    std::vector<Eigen::Vector3d> dirs;
    std::vector<std::uint8_t> valid;
    cam.UnprojectImage(dirs, valid);
    std::vector<Ray> a(dirs.size()), b(dirs.size());
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      a[i].origin_enu = shot.true_pose.C_world;
      a[i].direction = shot.true_pose.WorldFromCameraDirection(dirs[i]).cast<float>();
      b[i].origin_enu = shot.given_pose.C_world;
      b[i].direction = shot.given_pose.WorldFromCameraDirection(dirs[i]).cast<float>();
    }
    std::vector<std::uint8_t> oa(a.size()), ob(b.size());
    RayCaster(truth).Occluded(a, oa);
    RayCaster(given).Occluded(b, ob);
    for (std::size_t i = 0; i < oa.size(); ++i) {
      differ += oa[i] != ob[i];
      sky += !oa[i];
      ++total;
    }
  }
  ASSERT_GT(total, 0u);
  const double rate = static_cast<double>(differ) / total;
  std::printf("given-geometry mask: %.2f %% of the pixels differ from the truth (sky %.1f %%)\n", 100 * rate,
              100.0 * sky / total);
  EXPECT_GT(rate, 0.005);
  EXPECT_LT(rate, 0.3);
}

}  // namespace
}  // namespace skydome
