// A camera inside a building of a user's city model (a triangle soup, no solids): the parity of
// the surfaces steep rays cross, on closed boxes built here (either orientation), a street between
// blocks, blocks sharing a wall, a roofless courtyard, and the buildings of the Berlin LoD2 sample.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/core/geodesy.hpp"
#include "skydome/lidar/ray_scene.hpp"
#include "skydome/lidar/source_to_enu.hpp"
#include "skydome/simulation/street_scene.hpp"
#include "skydome/simulation/street_scene_city.hpp"

namespace skydome {
namespace {

const std::string kBerlin = std::string(SKYDOME_SHARED_DATA_DIR) + "/citygml/berlin_open_data_sample_data.citygml";

/// An axis-aligned box's triangles; `roof` false leaves the top open, `flip` reverses the winding.
void AddBox(TriangleMesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, bool roof = true,
            bool flip = false) {
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  for (int k = 0; k < 8; ++k)
    m.vertices.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (int f = 0; f < 6; ++f) {
    if (f == 1 && !roof) continue;
    const auto& q = faces[f];
    if (flip) {
      m.triangles.push_back({base + q[0], base + q[2], base + q[1]});
      m.triangles.push_back({base + q[0], base + q[3], base + q[2]});
    } else {
      m.triangles.push_back({base + q[0], base + q[1], base + q[2]});
      m.triangles.push_back({base + q[0], base + q[2], base + q[3]});
    }
  }
}

RayScene SceneOf(const TriangleMesh& mesh) {
  RayScene scene;
  scene.AddMesh(mesh, GeometryClass::kBuilding, "test");
  scene.Commit();
  return scene;
}

TEST(CityInside, AClosedBoxAroundThePointEitherOrientation) {
  for (const bool flip : {false, true}) {
    TriangleMesh box;
    AddBox(box, {-5, -4, 0}, {6, 7, 12}, true, flip);
    const RayScene scene = SceneOf(box);
    EXPECT_DOUBLE_EQ(CityInsideShare(scene, {0, 0, 2.4}), 1.0) << flip;
    EXPECT_DOUBLE_EQ(CityInsideShare(scene, {0, 0, 11.9}), 1.0) << flip;  // just under the roof
    EXPECT_DOUBLE_EQ(CityInsideShare(scene, {0, 0, 12.5}), 0.0) << flip;  // on it
    EXPECT_DOUBLE_EQ(CityInsideShare(scene, {20, 0, 2.4}), 0.0) << flip;  // beside it
  }
}

TEST(CityInside, AStreetBetweenBlocksAndBlocksSharingAWall) {
  TriangleMesh city;
  AddBox(city, {-30, -60, 0}, {-8, 0, 15});
  AddBox(city, {-30, 0, 0}, {-8, 60, 20});  // its wall at y = 0 coincides with its neighbour's
  AddBox(city, {8, -60, 0}, {30, 60, 25});
  const RayScene scene = SceneOf(city);
  // In the street, the steep rays either escape or go in and out of a block (even), except the
  // few that cross the shared wall, whose two faces count once.
  EXPECT_LT(CityInsideShare(scene, {0, 0, 2.4}), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(CityInsideShare(scene, {0, 30, 2.4}), 0.0);
  EXPECT_DOUBLE_EQ(CityInsideShare(scene, {-20, 30, 2.4}), 1.0);
  // Inside, 10 m from the shared wall: only the few rays that reach that wall below the lower
  // roof miscount (its twin faces count once).
  EXPECT_GE(CityInsideShare(scene, {-20, 10, 2.4}), 2.0 / 3.0);
}

TEST(CityInside, ARooflessCourtyardIsOutside) {
  TriangleMesh walls;
  AddBox(walls, {-20, -20, 0}, {20, 20, 15}, false);
  EXPECT_DOUBLE_EQ(CityInsideShare(SceneOf(walls), {0, 0, 2.4}), 0.0);
}

TEST(CityInside, BadInput) {
  TriangleMesh box;
  AddBox(box, {-1, -1, 0}, {1, 1, 1});
  const RayScene scene = SceneOf(box);
  EXPECT_THROW(CityInsideShare(scene, {0, 0, 0.5}, 0), InputError);
  EXPECT_THROW(CityInsideShare(scene, {std::numeric_limits<double>::quiet_NaN(), 0, 0}), InputError);
}

TEST(CityInside, BerlinStreetOutsideBuildingsInside) {
  // The ENU origin at the centre of the sample's UTM 33N bounds.
  const Eigen::Vector2d centre_utm(0.5 * (390477.995 + 390703.084), 0.5 * (5819214.186 + 5819552.649));
  const Eigen::Vector2d ll = GeodeticFromUtm(33, true, centre_utm.x(), centre_utm.y());
  const EnuFrame frame(Geodetic{ll.x(), ll.y(), 0.0});
  const TriangleMesh city = LoadMeshEnu(kBerlin, Crs::Parse("utm:33N"), 0.0, frame);
  ASSERT_GT(city.object_ids.size(), 10u);
  const CityPath path = FindCityPath(city);
  const StreetScene world = SceneFromCityMesh(city, path.start_enu.z());
  const RayScene scene = MakeRayScene(world);
  const double h = path.heading_deg * std::numbers::pi / 180.0;
  for (double s = 0; s <= path.length_m; s += 0.25 * path.length_m) {
    const Eigen::Vector3d p =
        path.start_enu + Eigen::Vector3d(s * std::sin(h), s * std::cos(h), 2.4);
    EXPECT_LT(CityInsideShare(scene, p), 2.0 / 3.0) << "along the path at " << s << " m";
  }
  // Under each roof, 2 m above the building's lowest point: inside (a model's roofs may overhang
  // or be open at the edges; most buildings must be found).
  std::vector<Eigen::Vector3d> roof_centre(city.object_ids.size(), Eigen::Vector3d::Zero());
  std::vector<double> lowest(city.object_ids.size(), std::numeric_limits<double>::infinity());
  std::vector<double> roof_area(city.object_ids.size(), 0.0);
  for (std::size_t t = 0; t < city.triangle_count(); ++t) {
    const std::size_t o = city.object_index[t];
    const auto& tri = city.triangles[t];
    for (auto i : tri) lowest[o] = std::min(lowest[o], city.vertices[i].z());
    if (city.surface.empty() || city.surface[t] != SurfaceKind::kRoof) continue;
    const Eigen::Vector3d a = city.vertices[tri[0]], b = city.vertices[tri[1]], c = city.vertices[tri[2]];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (area > roof_area[o]) {  // the largest roof triangle's centroid
      roof_area[o] = area;
      roof_centre[o] = (a + b + c) / 3.0;
    }
  }
  int tested = 0, inside = 0;
  for (std::size_t o = 0; o < roof_area.size() && tested < 40; ++o) {
    if (roof_area[o] < 20.0) continue;
    const Eigen::Vector3d p(roof_centre[o].x(), roof_centre[o].y(), std::max(lowest[o], path.start_enu.z()) + 2.0);
    if (p.z() >= roof_centre[o].z() - 0.5) continue;  // a roof too low to stand under
    ++tested;
    inside += CityInsideShare(scene, p) >= 2.0 / 3.0 ? 1 : 0;
  }
  ASSERT_GE(tested, 10);
  EXPECT_GE(inside, 0.9 * tested) << inside << " of " << tested;
}

}  // namespace
}  // namespace skydome
