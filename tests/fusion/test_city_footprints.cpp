// The city model's footprint grid (SegmentGeometry::city_heights): the cells each triangle's
// horizontal projection touches, not its bounding box (docs/geometry_masks.md, "Both sources:
// the model's footprints and the unobserved band"). Constructed meshes whose answers follow from
// plane geometry, and a street where the bounding boxes hid a building the model dropped.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fusion/geometry_test_scenes.hpp"
#include "lidar/ray_test_shapes.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/fusion/geometry_scene.hpp"

namespace skydome {
namespace {

// A box of `length` x `width` (horizontal, along `angle_rad` from east and across it), from z = 0
// to `top`, its centre at `centre`.
TriangleMesh RotatedBox(const Eigen::Vector2d& centre, double length, double width, double angle_rad, double top) {
  const Eigen::Vector2d along(std::cos(angle_rad), std::sin(angle_rad)), across(-along.y(), along.x());
  TriangleMesh mesh = test::MakeBox({-0.5 * length, -0.5 * width, 0}, {0.5 * length, 0.5 * width, top});
  for (Eigen::Vector3d& v : mesh.vertices) {
    const Eigen::Vector2d xy = centre + v.x() * along + v.y() * across;
    v.head<2>() = xy;
  }
  return mesh;
}

// A flat triangle at the grid's origin corner, so that cell (i, j) spans [i, i + 1] x [j, j + 1].
TriangleMesh OriginMarker() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {0.2, 0, 0}, {0, 0.2, 0}};
  m.triangles = {{0, 1, 2}};
  return m;
}

SegmentGeometry CityOnly(std::vector<TriangleMesh> meshes) {
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kCity;
  return MakeSegmentGeometry(meshes, {}, so);
}

int CellsAt(const LidarHeightGrid& g, float top) {
  int n = 0;
  for (float z : g.max_z) n += z == top ? 1 : 0;
  return n;
}

TEST(CityFootprints, AWallAtAnAngleCoversTheCellsItCrossesNotItsBox) {
  // A wall of no thickness from (0.5, 0.3) to (9.5, 3.6), 12 m tall: it crosses no lattice point
  // (at x = 1..9 its y is 0.3 + (x - 0.5) 3.3 / 9, never whole; at y = 1, 2, 3 its x is 2.41,
  // 5.14, 7.86), so a segment crosses 1 + 9 + 3 = 13 cells (one per vertical and horizontal
  // grid line it crosses, plus the first). Its bounding box holds 10 x 4 = 40.
  TriangleMesh wall;
  wall.vertices = {{0.5, 0.3, 0}, {9.5, 3.6, 0}, {9.5, 3.6, 12}, {0.5, 0.3, 12}};
  wall.triangles = {{0, 1, 2}, {0, 2, 3}};
  const SegmentGeometry g = CityOnly({OriginMarker(), wall});
  ASSERT_EQ(g.city_heights.min_xy, Eigen::Vector2d(0, 0));
  EXPECT_EQ(CellsAt(g.city_heights, 12.0f), 13);
  // The cells of its box it does not cross are empty: e.g. the corners (0, 3) and (9, 0).
  EXPECT_FALSE(std::isfinite(g.city_heights.MaxZAt({0.5, 3.5})));
  EXPECT_FALSE(std::isfinite(g.city_heights.MaxZAt({9.5, 0.5})));
  EXPECT_EQ(g.city_heights.MaxZAt({2.4, 0.9}), 12.0);  // just left of where it crosses y = 1
}

TEST(CityFootprints, ARotatedBuildingCoversItsFootprintAndNotTheGroundBesideIt) {
  // A 10 m x 10 m building turned 45 deg, centred at (20.3, 20.7), 12 m tall: a square of
  // half-diagonal 5 sqrt 2 = 7.07 m. Every cell whose centre lies inside it must be marked; every
  // cell whose centre lies more than half a cell's diagonal (0.71 m) outside it touches no part
  // of it and must be empty, among them the corners of its bounding box (~4.1 m outside).
  const Eigen::Vector2d centre(20.3, 20.7);
  const SegmentGeometry g = CityOnly({OriginMarker(), RotatedBox(centre, 10, 10, std::numbers::pi / 4, 12)});
  const LidarHeightGrid& grid = g.city_heights;
  ASSERT_EQ(grid.min_xy, Eigen::Vector2d(0, 0));
  int inside = 0, outside = 0;
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const Eigen::Vector2d p(i + 0.5, j + 0.5);
      // Distance outside the square |u| + |v| <= 5 sqrt 2 in the turned frame (an L1 ball):
      // (|dx| + |dy|) / sqrt 2 is the distance from the centre along the nearer diagonal.
      const Eigen::Vector2d d = p - centre;
      const double l1_out = (std::abs(d.x()) + std::abs(d.y())) / std::sqrt(2.0) - 5.0;
      const bool marked = grid.MaxZAt(p) == 12.0;
      if (l1_out < 0) {
        EXPECT_TRUE(marked) << "cell " << i << ", " << j << " inside";
        ++inside;
      } else if (l1_out > std::sqrt(0.5) + 1e-9) {
        EXPECT_FALSE(marked) << "cell " << i << ", " << j << " outside";
        ++outside;
      }
    }
  }
  EXPECT_NEAR(inside, 100, 12);  // the footprint's area, 100 m^2, in whole cells
  EXPECT_GT(outside, 0);
  EXPECT_FALSE(std::isfinite(grid.MaxZAt({centre.x() - 6.5, centre.y() - 6.5})));  // the box's corner
}

TEST(CityFootprints, AnAxisAlignedBoxIsItsBoxAsBefore) {
  // Touching counts: a box on [2, 5] x [3, 4] marks the cells its closed box meets, x 2..5, y 3..4.
  const SegmentGeometry g = CityOnly({OriginMarker(), test::MakeBox({2, 3, 0}, {5, 4, 7})});
  EXPECT_EQ(CellsAt(g.city_heights, 7.0f), 4 * 2);
}

// The street of test_geometry_labels_unobserved.cpp: the camera at (0, 0, 1.5) looking north, a
// front row scanned and modelled at y = 15 (10 m), a modelled 30 m tower off to the east, and
// behind the row, at y in [35, 45], a 25 m building the model dropped and the scanner never saw.
// The ray (centre column, row 12) rises at tan(e) = 0.625: at y = 35 it is 23.4 m up, inside the
// dropped building. Now the model also holds an 8 m slab 2 m thick running from (0, 24) to
// (-26, 50), across the ray's path only at y ~ 24 (where the ray is 16.5 m up, over it) and then
// off to the west: at y = 35 it stands 11 m west of the ray, at y = 45, 21 m. Its walls' bounding
// boxes, [-26.7, 0.7] x [23.3, 50.7], cover the ray's whole path behind the row, so with boxes
// the model "had a building" under the ray everywhere and the dropped one went unnoticed.
TEST(CityFootprints, ASlabAtAnAngleDoesNotHideTheBuildingTheModelDropped) {
  PointCloud lidar = test::WallGrid(-10, 10, 0, 10, 15, 0.1);
  for (double y = -10; y <= 14; y += 2) {
    for (double x = -3; x <= 3; x += 2) {
      lidar.xyz.emplace_back(x, y, 0);
      lidar.las_class.push_back(2);
    }
  }
  const double angle = std::atan2(26.0, -26.0);  // toward the north-west
  const TriangleMesh slab = RotatedBox({-13, 37}, 26 * std::sqrt(2.0), 2, angle, 8);
  const std::vector<TriangleMesh> city = {test::MakeBox({-10, 15, 0}, {10, 25, 10}),
                                          test::MakeBox({40, -10, 0}, {50, 0, 30}), slab};
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kBoth;
  const SegmentGeometry g = MakeSegmentGeometry(city, {lidar}, so);
  // The slab's footprint leaves the ray's path (x ~ 0) free behind the row; its box would not.
  EXPECT_FALSE(g.city_heights.MaxZAt({0.2, 36.5}) > 1.5);
  EXPECT_FALSE(g.city_heights.MaxZAt({0.2, 31.5}) > 1.5);
  EXPECT_EQ(g.city_heights.MaxZAt({-11.0, 35.0}), 8.0);  // on the slab's centre line

  GeometryLabelOptions o;
  o.lidar_unobserved_with_city = true;
  // The 2 m bound (32 m here, the tower's 30 + 2): the ray leaves it at y = 48.8, inside the boxes.
  // With the default 20 m it would run on past them, and the boxes would no longer hide anything.
  o.lidar_unobserved_city_allowance_m = 2.0;
  o.rays_per_pixel = 1;
  o.margin_deg = 0;
  o.city_margin_m = 0;
  o.lidar_margin_m = 0;
  const GeometryLabels labels =
      ComputeGeometryLabels(g, test::Pinhole(200, 150, 100.0), test::LookingNorth({0, 0, 1.5}), o);
  EXPECT_EQ(labels.At(100, 12), GeometryLabel::kUnknown);
}

}  // namespace
}  // namespace skydome
