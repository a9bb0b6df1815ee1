// Lidar as the only geometry (docs/geometry_masks.md, "Lidar alone"): the reach rule guards only
// against what lies beyond the scanner's range, empty ground in the scanner's line of sight is
// empty, and a far wall whose top the scanner saw is as tall as it is. Constructed scenes whose
// answers follow from the geometry; the camera stands at (0, 0, 1.5) looking north (a 200 x 150
// pinhole, f = 100 px), one ray per pixel, no margin. Defaults: reach rule out to 120 m, 2 m
// allowance; unscanned-top rule with a 15 deg top beam (1 m tolerance, 10 deg profiled); the
// unobserved rule beyond 30 m, up to 30 m above the tallest wall.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fusion/geometry_test_scenes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_labels.hpp"

namespace skydome {
namespace {

constexpr double kF = 100.0;
constexpr int kW = 200, kH = 150;
constexpr double kCx = (kW - 1) / 2.0, kCy = (kH - 1) / 2.0;
const Eigen::Vector3d kCamera(0, 0, 1.5);

GeometryLabelOptions Exact() {
  GeometryLabelOptions o;
  o.rays_per_pixel = 1;
  o.margin_deg = 0;
  o.lidar_margin_m = 0;
  return o;
}

/// The lidar alone before these rules: the reach rule at 30 m, far walls extruded, every empty
/// cell beyond 30 m unobserved.
GeometryLabelOptions Before() {
  GeometryLabelOptions o = Exact();
  o.lidar_alone_trust_reach_m = 30.0;
  o.lidar_alone_extrude_far_walls = true;
  o.lidar_alone_unobserved_shadow_only = false;
  return o;
}

/// The world direction of pixel (u, v)'s centre, and its tan(elevation).
Eigen::Vector3d Ray(int u, int v) { return Eigen::Vector3d(u - kCx, kF, kCy - v).normalized(); }
double TanElevation(const Eigen::Vector3d& d) { return d.z() / std::hypot(d.x(), d.y()); }

GeometryLabel LabelAt(const PointCloud& cloud, int u, int v, const GeometryLabelOptions& o) {
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kLidar;
  const SegmentGeometry g = MakeSegmentGeometry({}, {cloud}, so);
  return ComputeGeometryLabels(g, test::Pinhole(kW, kH, kF), test::LookingNorth(kCamera), o).At(u, v);
}

PointCloud Join(PointCloud a, const PointCloud& b) {
  a.xyz.insert(a.xyz.end(), b.xyz.begin(), b.xyz.end());
  a.las_class.insert(a.las_class.end(), b.las_class.begin(), b.las_class.end());
  return a;
}

/// Ground points every 2 m over x in [x0, x1], y in [y0, y1] (every 5 m cell holds some).
PointCloud Ground(double x0, double x1, double y0, double y1) {
  PointCloud c;
  for (double y = y0; y <= y1; y += 2) {
    for (double x = x0; x <= x1; x += 2) {
      c.xyz.emplace_back(x, y, 0);
      c.las_class.push_back(2);
    }
  }
  return c;
}

// A scanned wall 10 m tall at y = 15, x in [-10, 10]. The ray of pixel (199, 53) heads 44.8 deg
// east of north, so it crosses y = 15 at x = 14.9, past the wall's end, and rises at tan(e) =
// 21.5 / 141.07 = 0.152 (8.7 deg). It never passes over the wall: the scanner had it in sight
// all the way, and the rotating head's beams near the horizontal would have met any building
// along it within 120 m. Beyond 120 m a building could stand; the tallest the scanner knows is
// 10 m, so the ray must be above 10 + 2 m there: 1.5 + 120 x 0.152 = 19.8 m. The reach rule at
// 30 m asked for 12 m at 30 m: 1.5 + 30 x 0.152 = 6.1 m, not open sky.
TEST(GeometryLabelsLidarAlone, AMissInTheScannersSightThatClearsTheTallestPointAtItsRangeIsOpenSky) {
  const PointCloud wall = test::WallGrid(-10, 10, 0, 10, 15, 0.1);
  const Eigen::Vector3d d = Ray(199, 53);
  ASSERT_GT(d.x() / d.y() * 15.0, 10.5);  // past the wall's end, and its 1 m cells
  const double tan_e = TanElevation(d);
  ASSERT_NEAR(tan_e, 0.1524, 1e-4);
  ASSERT_GE(kCamera.z() + 120.0 * tan_e, 12.0);
  ASSERT_LT(kCamera.z() + 30.0 * tan_e, 12.0);
  EXPECT_EQ(LabelAt(wall, 199, 53, Exact()), GeometryLabel::kOpenSky);
  EXPECT_EQ(LabelAt(wall, 199, 53, Before()), GeometryLabel::kUnknown);
  // With the reach rule alone at 30 m (the shadow rule as now) it is still unknown: the reach.
  GeometryLabelOptions reach_30 = Exact();
  reach_30.lidar_alone_trust_reach_m = 30.0;
  EXPECT_EQ(LabelAt(wall, 199, 53, reach_30), GeometryLabel::kUnknown);
}

TEST(GeometryLabelsLidarAlone, BelowTheTallestPointAtTheScannersRangeAMissIsUnknown) {
  // The same azimuth at tan(e) = 7.5 / 141.07 = 0.053 (3.0 deg): 1.5 + 120 x 0.053 = 7.9 m at the
  // range, below 10 + 2 m; a building beyond the range may be there.
  const PointCloud wall = test::WallGrid(-10, 10, 0, 10, 15, 0.1);
  const double tan_e = TanElevation(Ray(199, 67));
  ASSERT_GT(tan_e, 0.0);
  ASSERT_LT(kCamera.z() + 120.0 * tan_e, 12.0);
  EXPECT_EQ(LabelAt(wall, 199, 67, Exact()), GeometryLabel::kUnknown);
}

// The centre column's pixel at row 12 rises at tan(e) = 62.5 / 100.00125 = 0.625 (32 deg) due
// north: over a front row at y = 15 at 1.5 + 15 x 0.625 = 10.9 m. Nothing is scanned behind it.
// A row taller than the camera (10 m) hides the ground behind from the scanner (the camera sees
// over it): a building standing there would leave no point, and the ray is below 10 + 30 m out
// to t = 61.6 m, beyond the 30 m reach: unknown. A garden wall 1 m tall, lower than the scanner,
// hides nothing: the empty ground behind it was in the scanner's sight and is empty.
TEST(GeometryLabelsLidarAlone, EmptyGroundIsUnobservedOnlyInTheShadowOfAWallTallerThanTheCamera) {
  const double tan_e = TanElevation(Ray(100, 12));
  ASSERT_NEAR(tan_e, 0.625, 1e-4);
  ASSERT_GT(kCamera.z() + 15 * tan_e, 10.0);
  ASSERT_LT(kCamera.z() + 31 * tan_e, 10.0 + 30.0);
  const PointCloud row = Join(test::WallGrid(-10, 10, 0, 10, 15, 0.1), Ground(-4, 4, -10, 14));
  EXPECT_EQ(LabelAt(row, 100, 12, Exact()), GeometryLabel::kUnknown);
  const PointCloud garden = Join(test::WallGrid(-10, 10, 0, 1, 15, 0.1), Ground(-4, 4, -10, 14));
  EXPECT_EQ(LabelAt(garden, 100, 12, Exact()), GeometryLabel::kOpenSky);
  EXPECT_EQ(LabelAt(garden, 100, 12, Before()), GeometryLabel::kUnknown);  // every empty cell
  // Ground scanned behind the tall row (every 5 m cell along the ray): observed, open sky.
  const PointCloud seen = Join(row, Ground(-4, 4, 16, 130));
  EXPECT_EQ(LabelAt(seen, 100, 12, Exact()), GeometryLabel::kOpenSky);
}

// A far wall at y = 40, beyond the 30 m full reach, x in [-10, 10], with scanned ground behind it
// out to 130 m, and a tower wall 30 m tall at y = -20 behind the camera (the tallest wall, off
// every ray north). The centre column's pixel at row 48 rises at tan(e) = 26.5 / 100.00125 =
// 0.265: at the far wall 1.5 + 40 x 0.265 = 12.1 m, and at 120 m 33.3 m, above the tower's 30 + 2
// m (the reach rule vouches). The top beam fired from the camera meets the far wall at 1.5 + 40
// tan(15 deg) = 12.2 m.
struct FarWall {
  PointCloud cloud;
  explicit FarWall(double top_m) {
    cloud = Join(test::WallGrid(-10, 10, 0, top_m, 40, 0.2), Ground(-4, 4, 42, 130));
    cloud = Join(cloud, test::WallGrid(-10, 10, 0, 30, -20, 0.2));
  }
};

TEST(GeometryLabelsLidarAlone, AFarWallWhoseTopTheScannerSawIsAsTallAsItIs) {
  const double tan_e = TanElevation(Ray(100, 48));
  ASSERT_NEAR(tan_e, 0.265, 1e-3);
  const double z_at_wall = kCamera.z() + 40 * tan_e;
  ASSERT_GT(z_at_wall, 10.0);
  ASSERT_LT(z_at_wall, 30.0);
  ASSERT_GE(kCamera.z() + 120 * tan_e, 32.0);
  // A 10 m top lies more than 1 m below the beam's 12.2 m: the beam passed over it, it is the top.
  ASSERT_LT(10.0, kCamera.z() + 40 * std::tan(15.0 * std::numbers::pi / 180.0) - 1.0);
  const FarWall wall(10.0);
  EXPECT_EQ(LabelAt(wall.cloud, 100, 48, Exact()), GeometryLabel::kOpenSky);
  // Extruded to the tallest wall (30 m), the ray at 12.1 m would be inside it.
  GeometryLabelOptions extrude = Exact();
  extrude.lidar_alone_extrude_far_walls = true;
  EXPECT_EQ(LabelAt(wall.cloud, 100, 48, extrude), GeometryLabel::kBuilding);
}

TEST(GeometryLabelsLidarAlone, AFarWallWhoseTopIsAtTheTopBeamLeavesUnknownAboveIt) {
  // A 12 m top: within 1 m of the beam's 12.2 m and seen from the camera at atan(10.5 / 40) =
  // 14.7 deg, not 10 deg above the beam: the wall may go on above. The ray of row 44 (tan(e) =
  // 30.5 / 100.00125 = 0.305) passes it at 13.7 m, less than 30 m above its top.
  const double tan_e = TanElevation(Ray(100, 44));
  ASSERT_GT(kCamera.z() + 40 * tan_e, 12.0);
  ASSERT_LT(kCamera.z() + 40 * tan_e, 12.0 + 30.0);
  const FarWall wall(12.0);
  EXPECT_EQ(LabelAt(wall.cloud, 100, 44, Exact()), GeometryLabel::kUnknown);
}

TEST(GeometryLabelsLidarAlone, TheReachAloneIsChecked) {
  GeometryLabelOptions o;
  o.lidar_alone_trust_reach_m = 0.0;
  EXPECT_THROW(o.Check(), InputError);
  o.lidar_alone_trust_reach_m = std::nan("");
  EXPECT_THROW(o.Check(), InputError);
}

}  // namespace
}  // namespace skydome
