// The unobserved rule with lidar and a city model together (docs/geometry_masks.md, "ground
// neither source saw"), on a constructed street whose answers follow from the geometry.
//
// The camera stands at (0, 0, 1.5) looking north. The front row: a wall scanned to its top, 10 m,
// on a 0.1 m grid at y = 15, x in [-10, 10] (its top seen 29.5 deg up, more than 10 deg above a
// 15 deg top beam: profiled, so the unscanned-top rule says nothing), and the same building in
// the model, [-10, 10] x [15, 25] x [0, 10]. Far off to the east, a modelled tower 30 m tall,
// [40, 50] x [-10, 0], off every ray below. Behind the front row, at y in [35, 45], stands a
// building 25 m tall that the model dropped and the scanner never saw (in the front row's
// shadow): it is in neither source, so it is not in the scene; the test says what the labels
// must not claim over it.
//
// The ray: the centre column's pixel at row 12, direction (0.5, 100, 62.5) / norm: tan(e) =
// 62.5 / 100.00125 = 0.625 (32.0 deg). It passes the wall at 1.5 + 15 x 0.625 = 10.9 m (above its 10
// m top, a miss), leaves the model's bounds (y = 25) at 17.1 m, below the tower's 30 m (the model
// does not vouch), and is above the lidar's reach line, tan(e) >= (10 + 2 - 1.5) / 30 = 0.35 (the
// lidar would vouch). At y = 35 it is at 1.5 + 35 x 0.625 = 23.4 m, inside the dropped building.
#include <gtest/gtest.h>

#include <cmath>

#include "fusion/geometry_test_scenes.hpp"
#include "lidar/ray_test_shapes.hpp"
#include "skydome/fusion/geometry_labels.hpp"

namespace skydome {
namespace {

constexpr double kF = 100.0;
constexpr int kW = 200, kH = 150;
constexpr int kU = 100, kV = 12;  // the ray above
const Eigen::Vector3d kCamera(0, 0, 1.5);

GeometryLabelOptions Exact() {
  GeometryLabelOptions o;
  o.lidar_unobserved_with_city = true;  // the rule under test (on by default since session 10)
  // The bound these cases were made for: the tallest known building + 2 m (the default is 20 m
  // since session 10; test_city_footprints.cpp and AnAllowanceOf20mReachesATallerDroppedBuilding).
  o.lidar_unobserved_city_allowance_m = 2.0;
  o.rays_per_pixel = 1;
  o.margin_deg = 0;
  o.city_margin_m = 0;
  o.lidar_margin_m = 0;
  return o;
}

struct Street {
  double wall_x0 = -10, wall_x1 = 10;  // the front row, lidar and model
  bool tower = true;                   // the modelled 30 m tower in the east
  bool ground_behind = false;          // scanned ground behind the front row, x in [-3, 3]
};

PointCloud Lidar(const Street& s) {
  PointCloud c = test::WallGrid(s.wall_x0, s.wall_x1, 0, 10, 15, 0.1);
  for (double y = -10; y <= (s.ground_behind ? 100.0 : 14.0); y += 2) {
    for (double x = -3; x <= 3; x += 2) {
      c.xyz.emplace_back(x, y, 0);
      c.las_class.push_back(2);
    }
  }
  return c;
}

std::vector<TriangleMesh> City(const Street& s) {
  std::vector<TriangleMesh> city = {test::MakeBox({s.wall_x0, 15, 0}, {s.wall_x1, 25, 10})};
  if (s.tower) city.push_back(test::MakeBox({40, -10, 0}, {50, 0, 30}));
  return city;
}

GeometryLabel LabelOfTheRay(const Street& s, GeometrySources sources, const GeometryLabelOptions& o = Exact()) {
  SegmentGeometryOptions so;
  so.sources = sources;
  const SegmentGeometry g = MakeSegmentGeometry(City(s), {Lidar(s)}, so);
  const GeometryLabels labels = ComputeGeometryLabels(g, test::Pinhole(kW, kH, kF), test::LookingNorth(kCamera), o);
  return labels.At(kU, kV);
}

TEST(GeometryLabelsUnobserved, TheRayIsWhatTheHeaderSays) {
  const Eigen::Vector3d d = Eigen::Vector3d(kU - (kW - 1) / 2.0, kF, (kH - 1) / 2.0 - kV).normalized();
  const double tan_e = d.z() / std::hypot(d.x(), d.y());
  EXPECT_NEAR(tan_e, 0.625, 1e-4);
  EXPECT_GT(kCamera.z() + 15 * tan_e, 10.0);  // over the front row
  EXPECT_LT(kCamera.z() + 25 * tan_e, 30.0);  // below the tower's top where it leaves the model
  EXPECT_LT(kCamera.z() + 35 * tan_e, 25.0);  // inside the dropped building
  EXPECT_GT(tan_e, (10.0 + 2.0 - 1.5) / 30.0);  // the lidar's reach rule would vouch
}

TEST(GeometryLabelsUnobserved, NoOpenSkyOverABuildingInTheScannersShadowThatTheModelDropped) {
  EXPECT_EQ(LabelOfTheRay({}, GeometrySources::kBoth), GeometryLabel::kUnknown);
  // Before the rule (off): the lidar's reach rule vouched for it.
  GeometryLabelOptions off = Exact();
  off.lidar_unobserved_with_city = false;
  EXPECT_EQ(LabelOfTheRay({}, GeometrySources::kBoth, off), GeometryLabel::kOpenSky);
  // Lidar alone the rule was there already; the city alone does not vouch (it leaves below 30 m).
  EXPECT_EQ(LabelOfTheRay({}, GeometrySources::kLidar), GeometryLabel::kUnknown);
  EXPECT_EQ(LabelOfTheRay({}, GeometrySources::kCity), GeometryLabel::kUnknown);
}

TEST(GeometryLabelsUnobserved, GroundTheScannerCoveredBehindTheRowIsOpenSky) {
  Street s;
  s.ground_behind = true;  // every 5 m cell along the ray holds a point: observed, nothing stands
  EXPECT_EQ(LabelOfTheRay(s, GeometrySources::kBoth), GeometryLabel::kOpenSky);
}

TEST(GeometryLabelsUnobserved, UnscannedGroundInTheScannersLineOfSightIsOpenSkyWithAModel) {
  // The front row moved east, x in [20, 40]: no wall between the camera and the ground along the
  // ray, so a building there would have returned pulses. With the model: open sky. Lidar alone
  // the same (session 8, lidar_alone_unobserved_shadow_only); before, every empty cell beyond the
  // reach was unobserved: unknown.
  Street s;
  s.wall_x0 = 20;
  s.wall_x1 = 40;
  EXPECT_EQ(LabelOfTheRay(s, GeometrySources::kBoth), GeometryLabel::kOpenSky);
  EXPECT_EQ(LabelOfTheRay(s, GeometrySources::kLidar), GeometryLabel::kOpenSky);
  GeometryLabelOptions everywhere = Exact();
  everywhere.lidar_alone_unobserved_shadow_only = false;
  EXPECT_EQ(LabelOfTheRay(s, GeometrySources::kLidar, everywhere), GeometryLabel::kUnknown);
}

TEST(GeometryLabelsUnobserved, AboveTheTallestKnownBuildingTheShadowDoesNotMatter) {
  // Without the tower the tallest wall or model building is 10 m: a dropped building is taken as
  // no taller than 10 + 2 m, and the ray is at 1.5 + 30 x 0.625 = 20.3 m once beyond the 30 m
  // reach. The model now vouches too (the ray leaves its bounds at 17.1 m, above its 10 m top): open sky.
  Street s;
  s.tower = false;
  EXPECT_EQ(LabelOfTheRay(s, GeometrySources::kBoth), GeometryLabel::kOpenSky);
}

TEST(GeometryLabelsUnobserved, AModelledBuildingBehindTheRowIsTheModelsWord) {
  // The model has a 20 m building at y in [35, 55] (the ray passes over it at 23.4 m and more,
  // and is at 1.5 + 55 x 0.625 = 35.9 m, above the 30 + 2 m bound, where it ends): that ground is
  // the model's word, observed. But on its way the ray passes over y in (30, 35), beyond the 30 m
  // reach, where neither a point nor a modelled building stands: unknown, though the model now
  // vouches (the ray leaves its bounds at 35.9 m, above the tower). Fill that gap in the model
  // ([-10, 10] x [25, 35], 5 m tall, under the ray's 17-23 m) and the whole path is known.
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kBoth;
  std::vector<TriangleMesh> city = City({});
  city.push_back(test::MakeBox({-10, 35, 0}, {10, 55, 20}));
  const Camera camera = test::Pinhole(kW, kH, kF);
  const GeometryLabels gap =
      ComputeGeometryLabels(MakeSegmentGeometry(city, {Lidar({})}, so), camera, test::LookingNorth(kCamera), Exact());
  EXPECT_EQ(gap.At(kU, kV), GeometryLabel::kUnknown);
  city.push_back(test::MakeBox({-10, 25, 0}, {10, 35, 5}));
  const GeometryLabels known =
      ComputeGeometryLabels(MakeSegmentGeometry(city, {Lidar({})}, so), camera, test::LookingNorth(kCamera), Exact());
  EXPECT_EQ(known.At(kU, kV), GeometryLabel::kOpenSky);
}

TEST(GeometryLabelsUnobserved, AnAllowanceOf20mReachesATallerDroppedBuilding) {
  // Without the tower the tallest known building is the 10 m front row. Beyond the 30 m reach the
  // ray is 1.5 + 30 x 0.625 = 20.3 m up: above a 10 + 2 m bound (open sky, the case above), below
  // a 10 + 20 m one, which it passes only at y = (30 - 1.5) / 0.625 = 45.6 m, so the ground it
  // crosses at y in (30, 45.6), where the dropped 25 m building stands unseen, makes it unknown.
  Street s;
  s.tower = false;
  GeometryLabelOptions o = Exact();
  o.lidar_unobserved_city_allowance_m = 20.0;
  EXPECT_EQ(LabelOfTheRay(s, GeometrySources::kBoth, o), GeometryLabel::kUnknown);
  EXPECT_EQ(LabelOfTheRay(s, GeometrySources::kBoth), GeometryLabel::kOpenSky);  // the 2 m bound
  // The default is the rule on with 20 m.
  EXPECT_TRUE(GeometryLabelOptions{}.lidar_unobserved_with_city);
  EXPECT_EQ(GeometryLabelOptions{}.lidar_unobserved_city_allowance_m, 20.0);
}

}  // namespace
}  // namespace skydome
