// A drive through a real city model (the Berlin LoD2 sample, UTM 33N) and through the synthetic
// street's own LoD2 model, whose street is known. The path is checked against the triangles
// themselves (2D point-in-triangle and point-to-edge distances), not against the raster.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/lidar/source_to_enu.hpp"
#include "skydome/simulation/given_geometry.hpp"
#include "skydome/simulation/lidar_scanner.hpp"
#include "skydome/simulation/street_scene_city.hpp"
#include "skydome/simulation/trajectory.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kBerlin = std::string(SKYDOME_SHARED_DATA_DIR) + "/citygml/berlin_open_data_sample_data.citygml";

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

bool InTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& c) {
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
  return !((d1 < 0 || d2 < 0 || d3 < 0) && (d1 > 0 || d2 > 0 || d3 > 0));
}

/// Smallest 2D distance from the path's samples to any building triangle (0 if inside one).
double PathClearance(const TriangleMesh& m, const CityPath& path) {
  const Eigen::Vector2d dir(std::sin(path.heading_deg * kDeg), std::cos(path.heading_deg * kDeg));
  double best = 1e9;
  for (double s = 0; s <= path.length_m; s += 1.0) {
    const Eigen::Vector2d p = path.start_enu.head<2>() + s * dir;
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
      const auto& tri = m.triangles[t];
      const Eigen::Vector2d a = m.vertices[tri[0]].head<2>(), b = m.vertices[tri[1]].head<2>(),
                            c = m.vertices[tri[2]].head<2>();
      if (InTriangle(p, a, b, c) && std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x()) > 1e-9) return 0;
      best = std::min({best, SegmentDistance(p, a, b), SegmentDistance(p, b, c), SegmentDistance(p, c, a)});
    }
  }
  return best;
}

TEST(CityPath, FindsTheSyntheticStreetInItsOwnLod2Model) {
  const StreetScene scene = BuildStreetScene({});
  const TriangleMesh lod2 = TriangulateCityModel(DeriveCityModel(scene));
  const CityPath path = FindCityPath(lod2);
  EXPECT_NEAR(std::remainder(path.heading_deg, 180.0), 0.0, 1e-9);  // along the street (north-south)
  EXPECT_LT(std::abs(path.start_enu.x()), 0.5 * scene.options.street_width_m - 4.0 + 1e-9);
  EXPECT_GE(path.length_m, 100.0);
  EXPECT_GE(PathClearance(lod2, path), 4.0 - 1.5);  // the raster's cell diagonal
}

TEST(CityPath, DrivesThroughBerlin) {
  const Eigen::Vector2d centre_utm(0.5 * (390477.995 + 390703.084), 0.5 * (5819214.186 + 5819552.649));
  const Eigen::Vector2d ll = GeodeticFromUtm(33, true, centre_utm.x(), centre_utm.y());
  const EnuFrame frame(Geodetic{ll.x(), ll.y(), 0.0});
  const TriangleMesh city = LoadMeshEnu(kBerlin, Crs::Parse("utm:33N"), 0.0, frame);
  const CityPath path = FindCityPath(city);
  EXPECT_GE(path.length_m, 20.0);
  EXPECT_GE(PathClearance(city, path), 4.0 - 1.5);
  EXPECT_GT(path.start_enu.z(), 20.0);  // Berlin's ground: ~30 m (the file's heights)
  EXPECT_LT(path.start_enu.z(), 40.0);
  // The world made of it, and a drive along the path: buildings on both sides within 30 m.
  const StreetScene world = SceneFromCityMesh(city, path.start_enu.z());
  RayScene rays = MakeRayScene(world);
  TrajectoryOptions to;
  to.length_m = path.length_m;
  const Trajectory t = Trajectory::Straight(path.start_enu, path.heading_deg, to);
  const VehicleState mid = t.At(0.5 * t.duration_s());
  EXPECT_NEAR(mid.heading_deg, path.heading_deg, 1e-12);
  const RayCaster caster(rays);
  std::vector<Ray> r(2);
  for (int k = 0; k < 2; ++k) {
    r[k].origin_enu = mid.position_enu + Eigen::Vector3d(0, 0, 3.5);  // the terrain varies by metres
    r[k].direction = (mid.R_world_from_vehicle * Eigen::Vector3d(0, k ? 1.0 : -1.0, 0)).cast<float>();
  }
  std::vector<Hit> hits(2);
  caster.Intersect(r, hits);
  for (const Hit& h : hits) {
    ASSERT_TRUE(h.hit());
    EXPECT_EQ(h.cls, GeometryClass::kBuilding);
    EXPECT_GT(h.distance_m, 4.0 - 1.5);
  }
  EXPECT_LT(std::min(hits[0].distance_m, hits[1].distance_m), 30.0);  // a street, not a square
  // The lidar scans the real model as it scans the procedural street: ground and buildings.
  LidarOptions lo = LidarOptions::Light();
  lo.end_time_s = 1.0;
  const LidarScan scan = ScanStreet(world, rays, t, lo);
  std::map<std::uint8_t, std::size_t> codes;
  for (auto c : scan.cloud.las_class) ++codes[c];
  EXPECT_GT(codes[2], 1000u);
  EXPECT_GT(codes[6], 1000u);
  EXPECT_EQ(codes.size(), 2u);
}

TEST(CityPath, NoBuildingNearTheOriginIsAnInputError) {
  TriangleMesh far;
  far.vertices = {{5000, 5000, 0}, {5010, 5000, 0}, {5000, 5010, 10}};
  far.triangles = {{0, 1, 2}};
  far.geometry_class = {GeometryClass::kBuilding};
  try {
    FindCityPath(far);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no building"), std::string::npos);
  }
  EXPECT_THROW(FindCityPath(TriangleMesh{}), InputError);
  EXPECT_THROW(SceneFromCityMesh(TriangleMesh{}, 0.0), InputError);
}

}  // namespace
}  // namespace skydome
