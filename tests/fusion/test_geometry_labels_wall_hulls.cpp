// The volume rule on the walls' hulls (GeometryLabelOptions::lidar_volume_hulls, session 15): a
// sky slit between two scanned walls, looked at along its length beside one of them, is sky,
// where the rule on whole 1 m cells made it building; a glass hole in either wall, or in a
// facade facing the camera, is still building. The hulls themselves against closed forms:
// the distance from a segment to a scanned wall line, and the margin that bridges a cell's border.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../../fusion/src/wall_hull_march.hpp"
#include "fusion/geometry_test_scenes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/fusion/geometry_scene.hpp"
#include "skydome/fusion/wall_hulls.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The slit: two walls running north (x = kWestX and x = kEastX, y in [5, 40], z in [0, 20], a
// 0.2 m grid of building points), 3.4 m apart; ground points (LAS 2) on a 1 m grid around them so
// that every place is observed. The camera stands 1.5 m up at the origin, between the walls.
constexpr double kWestX = -1.5, kEastX = 1.9, kTop = 20.0, kCamZ = 1.5;

// The east wall's glass: no returns for y in [20, 22], z in [5, 7].
bool InEastGlass(double y, double z) { return y > 20 - 1e-9 && y < 22 + 1e-9 && z > 5 - 1e-9 && z < 7 + 1e-9; }

SegmentGeometry Slit() {
  PointCloud c;
  const auto add = [&](double x, double y, double z, std::uint8_t code) {
    c.xyz.emplace_back(x, y, z);
    c.las_class.push_back(code);
  };
  for (int i = 0; i <= 175; ++i) {
    for (int j = 0; j <= 100; ++j) {
      const double y = 5 + 0.2 * i, z = 0.2 * j;
      add(kWestX, y, z, 6);
      if (!InEastGlass(y, z)) add(kEastX, y, z, 6);
    }
  }
  for (int x = -30; x <= 30; ++x) {
    for (int y = -20; y <= 130; ++y) add(x, y, 0.0, 2);  // out past the march's 120 m
  }
  SegmentGeometryOptions o;
  o.sources = GeometrySources::kLidar;
  return MakeSegmentGeometry({}, {c}, o);
}

// A level-ish camera whose optical axis (the centre pixel of an odd-sized image) is `dir`.
Pose LookingAlong(const Eigen::Vector3d& c, const Eigen::Vector3d& dir) {
  Eigen::Matrix3d r;
  r.col(2) = dir.normalized();
  r.col(0) = r.col(2).cross(Eigen::Vector3d::UnitZ()).normalized();
  r.col(1) = r.col(2).cross(r.col(0));
  Pose p;
  p.R_world_from_camera = Eigen::Quaterniond(r);
  p.C_world = c;
  return p;
}

GeometryLabelOptions Options(bool hulls, double tolerance_m = 0.1) {
  GeometryLabelOptions o;
  o.lidar_volume_hull_tolerance_m = tolerance_m;
  o.rays_per_pixel = 1;
  o.margin_deg = 0;
  o.lidar_margin_m = 0;
  o.lidar_volume_hulls = hulls;
  return o;
}

// The label of the centre pixel of a 31 x 31 pinhole looking along `dir` from the slit's camera.
GeometryLabel CentreLabel(const SegmentGeometry& g, const Eigen::Vector3d& dir, bool hulls, double tolerance_m = 0.1) {
  const GeometryLabels l = ComputeGeometryLabels(g, test::Pinhole(31, 31, 1000.0), LookingAlong({0, 0, kCamZ}, dir),
                                                 Options(hulls, tolerance_m));
  return l.At(15, 15);
}

// A ray north along the slit that ends up 0.2 m west of the east wall at the wall's end (y = 40),
// 15 deg up: from y = 35.3 on it runs through the wall's 1 m cells (the grid starts at the west
// wall, x = -1.5, so the east wall's cell is x in [1.5, 2.5)), 1.9 - 1.5 = 0.4 m to 0.2 m beside
// the wall, at z = 1.5 + 40 tan(15 deg) = 12.2 m at most: below the top (20 m). It passes no
// point within 0.2 m, and above 9.7 deg (tan e >= (20 + 2 - 1.5) / 120, the reach rule with
// lidar alone) the scan vouches for it.
Eigen::Vector3d AlongTheSlit() {
  const double h = std::hypot(1.7, 40.0);
  return Eigen::Vector3d(1.7 / h, 40.0 / h, std::tan(15 * kDeg)).normalized();
}

TEST(WallHulls, ASkySlitSeenAlongItsLengthIsSky) {
  const SegmentGeometry g = Slit();
  ASSERT_EQ(g.building_heights.cell_m, 1.0);
  ASSERT_DOUBLE_EQ(g.building_heights.min_xy.x(), kWestX);
  // The whole cell: inside the wall.
  EXPECT_EQ(CentreLabel(g, AlongTheSlit(), false), GeometryLabel::kBuilding);
  // The hulls: beside it, open sky.
  EXPECT_EQ(CentreLabel(g, AlongTheSlit(), true), GeometryLabel::kOpenSky);
  // It passes the wall's end, (1.9, 40), 0.2 m off (the perpendicular from the end to the ray):
  // a tolerance of 0.19 m leaves it sky, 0.21 m takes it into the wall.
  EXPECT_EQ(CentreLabel(g, AlongTheSlit(), true, 0.19), GeometryLabel::kOpenSky);
  EXPECT_EQ(CentreLabel(g, AlongTheSlit(), true, 0.21), GeometryLabel::kBuilding);
  // Straight up the slit's middle (x = 0: 1.5 m from the west wall, 1.9 m from the east one, in
  // a cell of its own) both rules see sky.
  const Eigen::Vector3d middle = Eigen::Vector3d(0, 1, std::tan(15 * kDeg)).normalized();
  EXPECT_EQ(CentreLabel(g, middle, false), GeometryLabel::kOpenSky);
  EXPECT_EQ(CentreLabel(g, middle, true), GeometryLabel::kOpenSky);
}

TEST(WallHulls, AGlassHoleInTheSlitsWallIsStillBuilding) {
  const SegmentGeometry g = Slit();
  // Through the glass's middle, (1.9, 21, 6): the ray crosses the wall's line there, where the
  // points above and below the glass stand; behind the wall nothing is scanned, so every disc is
  // missed.
  const Eigen::Vector3d glass = Eigen::Vector3d(kEastX, 21, 6 - kCamZ).normalized();
  EXPECT_EQ(CentreLabel(g, glass, false), GeometryLabel::kBuilding);
  EXPECT_EQ(CentreLabel(g, glass, true), GeometryLabel::kBuilding);
  const GeometryLabels l = ComputeGeometryLabels(g, test::Pinhole(31, 31, 1000.0), LookingAlong({0, 0, kCamZ}, glass),
                                                 Options(true));
  EXPECT_GT(l.volume_blocked, 0u);  // by the volume rule, not a disc
}

TEST(WallHulls, AGlassHoleInAFacadeFacingTheCameraIsStillBuilding) {
  // A wall at y = 15 (x in [-10, 10], z in [0, 10], 0.1 m grid) with a 2 x 2 m window at
  // x in [-1, 1], z in [3, 5]; the camera 1.5 m up at the origin looks at the window's centre.
  SegmentGeometryOptions go;
  go.sources = GeometrySources::kLidar;
  const SegmentGeometry g = MakeSegmentGeometry(
      {}, {test::WallGrid(-10, 10, 0, 10, 15, 0.1, Eigen::AlignedBox2d(Eigen::Vector2d(-1, 3), Eigen::Vector2d(1, 5)))},
      go);
  const Eigen::Vector3d window = Eigen::Vector3d(0, 15, 4 - kCamZ).normalized();
  for (bool hulls : {false, true}) {
    const GeometryLabels l = ComputeGeometryLabels(g, test::Pinhole(31, 31, 1000.0),
                                                   LookingAlong({0, 0, kCamZ}, window), Options(hulls));
    EXPECT_EQ(l.At(15, 15), GeometryLabel::kBuilding) << hulls;
    EXPECT_EQ(l.volume_blocked, 31u * 31u) << hulls;  // the whole view lies inside the window
  }
}

TEST(WallHulls, TheHullOfAScannedLineIsTheLine) {
  // Points every 0.05 m on y = 0.3 for x in [0.1, 0.9] in one 1 m cell (the grid's origin at
  // (0, 0) from a point there): the hull is the segment (0.1, 0.3)-(0.9, 0.3).
  std::vector<Eigen::Vector3d> points = {{0, 0, 0}};
  for (int i = 0; i <= 16; ++i) points.emplace_back(0.1 + 0.05 * i, 0.3, 5.0);
  LidarHeightGrid grid;
  grid.cell_m = 1.0;
  grid.nx = grid.ny = 1;
  grid.max_z = {5.0f};
  const WallHulls hulls = MakeWallHulls(grid, points, 0.0);
  ASSERT_EQ(hulls.offsets.size(), 2u);
  // The origin point too: a triangle (0, 0), (0.9, 0.3), (0.1, 0.3).
  EXPECT_EQ(hulls.offsets[1] - hulls.offsets[0], 3u);
  points.erase(points.begin());
  const WallHulls line = MakeWallHulls(grid, points, 0.0);
  ASSERT_EQ(line.offsets[1], 2u);
  // A segment parallel to the line, d away: meets it within tolerance t exactly when d <= t.
  const auto parallel = [&](double d) {
    return line.SegmentMeets(0, Eigen::Vector2d(0.2, 0.3 + d), Eigen::Vector2d(0.8, 0.3 + d), 0.1);
  };
  EXPECT_TRUE(parallel(0.0));
  EXPECT_TRUE(parallel(0.099));
  EXPECT_FALSE(parallel(0.101));
  EXPECT_FALSE(parallel(-0.101));
  // Crossing it (a window's ray through the wall): met with no tolerance at all.
  EXPECT_TRUE(line.SegmentMeets(0, Eigen::Vector2d(0.5, 0.0), Eigen::Vector2d(0.6, 1.0), 0.0));
  // Past its end, beyond the tolerance: not met. The end (0.9, 0.3) lies 0.15 m from x = 1.05.
  EXPECT_FALSE(line.SegmentMeets(0, Eigen::Vector2d(1.05, 0.0), Eigen::Vector2d(1.05, 1.0), 0.1));
  EXPECT_TRUE(line.SegmentMeets(0, Eigen::Vector2d(1.05, 0.0), Eigen::Vector2d(1.05, 1.0), 0.16));
}

TEST(WallHulls, TheMarginBridgesAGapAtACellsBorder) {
  // A wall on y = 0.5 with points every 0.1 m for x in [0, 0.7] and [1.3, 2.0] (0.6 m of glass
  // around the border x = 1 of two 1 m cells). Without a margin the cells' hulls end 0.3 m short
  // of the border, and a ray crossing the wall at x = 1 (through the glass) meets neither; with a
  // 0.5 m margin each cell takes the other's points up to 0.5 m over, and the hulls close the gap.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 20; ++i) {
    const double x = 0.1 * i;
    if (x > 0.7 + 1e-9 && x < 1.3 - 1e-9) continue;
    points.emplace_back(x, 0.5, 10.0);
  }
  points.emplace_back(0.0, 0.0, 0.0);  // the grid's origin at (0, 0)
  LidarHeightGrid grid;
  grid.cell_m = 1.0;
  grid.nx = 3;
  grid.ny = 1;
  grid.max_z = {10.0f, 10.0f, 10.0f};
  const Eigen::Vector2d a(0.98, 0.0), b(0.98, 1.0);  // the ray crossing in cell 0 (x < 1)
  const WallHulls none = MakeWallHulls(grid, points, 0.0);
  EXPECT_FALSE(none.SegmentMeets(0, a, b, 0.1));
  const WallHulls half = MakeWallHulls(grid, points, 0.5);
  EXPECT_TRUE(half.SegmentMeets(0, a, b, 0.0));
  EXPECT_TRUE(half.SegmentMeets(1, Eigen::Vector2d(1.02, 0.0), Eigen::Vector2d(1.02, 1.0), 0.0));
  EXPECT_THROW(MakeWallHulls(grid, points, 1.5), InputError);
  EXPECT_THROW(MakeWallHulls(grid, points, -0.1), InputError);
}

}  // namespace
}  // namespace skydome
