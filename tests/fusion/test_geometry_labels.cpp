// Geometry labels against closed forms: a box building in front of a pinhole camera, the margin
// in pixels, the lidar's reach, a hole in a scanned facade, a camera inside a building.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fusion/geometry_test_scenes.hpp"
#include "lidar/ray_test_shapes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_labels.hpp"

namespace skydome {
namespace {

using test::LookingNorth;
using test::Pinhole;

constexpr double kF = 100.0;
constexpr int kW = 200, kH = 150;
constexpr double kCx = (kW - 1) / 2.0, kCy = (kH - 1) / 2.0;

TriangleMesh Ground(double half, double z) {
  TriangleMesh g;
  g.vertices = {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
  g.triangles = {{0, 1, 2}, {0, 2, 3}};
  g.geometry_class = {GeometryClass::kGround, GeometryClass::kGround};
  return g;
}

// The city: a box [-5, 5] x [20, 30] x [-10, 8] north of the camera, on a ground plane 300 m
// each way at z = -2.
SegmentGeometry BoxCity() {
  SegmentGeometryOptions o;
  o.sources = GeometrySources::kCity;
  return MakeSegmentGeometry({test::MakeBox({-5, 20, -10}, {5, 30, 8}), Ground(300, -2)}, {}, o);
}

GeometryLabelOptions Exact() {
  GeometryLabelOptions o;
  o.rays_per_pixel = 1;
  o.margin_deg = 0;
  o.city_margin_m = 0;
  o.lidar_margin_m = 0;
  return o;
}

// The world direction of pixel (u, v) of the level camera looking north: east, north, up.
Eigen::Vector3d Direction(double u, double v) { return Eigen::Vector3d(u - kCx, kF, kCy - v).normalized(); }

bool HitsFrontFace(double u, double v) {
  // The centre ray meets the plane y = 20 at x = 20 (u - cx) / f, z = 20 (cy - v) / f.
  const double x = 20.0 * (u - kCx) / kF, z = 20.0 * (kCy - v) / kF;
  return std::abs(x) <= 5.0 && z <= 8.0 && z >= -10.0;
}

// The city is trusted where the ray is above its top (8 m) when it leaves its 600 m square.
bool CityTrusted(const Eigen::Vector3d& d) {
  const double t = std::min(std::abs(d.x()) > 0 ? 300.0 / std::abs(d.x()) : 1e300,
                            std::abs(d.y()) > 0 ? 300.0 / std::abs(d.y()) : 1e300);
  return t * d.z() >= 8.0;
}

TEST(GeometryLabels, BoxBuildingPixelsAreTheProjectedBox) {
  const SegmentGeometry city = BoxCity();
  const GeometryLabels g = ComputeGeometryLabels(city, Pinhole(kW, kH, kF), LookingNorth({0, 0, 0}), Exact());
  ASSERT_EQ(g.width_px, kW);
  std::size_t building = 0;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const GeometryLabel l = g.At(u, v);
      if (v > kCy) {
        EXPECT_EQ(l, GeometryLabel::kNotCast) << u << "," << v;  // below the horizon
      } else if (HitsFrontFace(u, v)) {
        EXPECT_EQ(l, GeometryLabel::kBuilding) << u << "," << v;
        ++building;
      } else {
        EXPECT_EQ(l, CityTrusted(Direction(u, v)) ? GeometryLabel::kOpenSky : GeometryLabel::kUnknown)
            << u << "," << v;
      }
    }
  }
  // Columns 75..124 (|u - 99.5| <= 25), rows 35..74 (74.5 - v <= 40).
  EXPECT_EQ(building, 50u * 40u);
  EXPECT_EQ(g.rays_cast, static_cast<std::size_t>(kW) * 75);
  EXPECT_FALSE(g.camera_inside);
}

TEST(GeometryLabels, FourSubRaysPerPixelKeepTheBoxWithinAPixel) {
  GeometryLabelOptions o = Exact();
  o.rays_per_pixel = 4;
  const GeometryLabels g = ComputeGeometryLabels(BoxCity(), Pinhole(kW, kH, kF), LookingNorth({0, 0, 0}), o);
  EXPECT_EQ(g.rays_cast, 4u * kW * 75);
  for (int v = 0; v <= 74; ++v) {
    for (int u = 0; u < kW; ++u) {
      const bool solid = IsSolid(g.At(u, v));
      // A pixel is building when any of its sub-rays (within 0.375 px) hits.
      bool any = false, all = true;
      for (double du : {-0.375, 0.375}) {
        for (double dv : {-0.375, 0.375}) {
          any = any || HitsFrontFace(u + du, v + dv);
          all = all && HitsFrontFace(u + du, v + dv);
        }
      }
      if (all) EXPECT_TRUE(solid) << u << "," << v;
      if (!any) EXPECT_FALSE(solid) << u << "," << v;
      const float cov = g.sky_coverage[static_cast<std::size_t>(v) * kW + u];
      EXPECT_TRUE(cov == 0.0f || cov == 0.25f || cov == 0.5f || cov == 0.75f || cov == 1.0f);
    }
  }
}

TEST(GeometryLabels, AngularMarginGrowsTheSolidByMarginTimesFocal) {
  GeometryLabelOptions o = Exact();
  o.margin_deg = 2.0;
  const GeometryLabels g = ComputeGeometryLabels(BoxCity(), Pinhole(kW, kH, kF), LookingNorth({0, 0, 0}), o);
  const double r = 2.0 * kF / (180.0 / std::numbers::pi);  // 3.49 px
  EXPECT_NEAR(g.margin_px_at_centre, r, 1e-9);
  const int n = static_cast<int>(std::floor(r));
  ASSERT_EQ(n, 3);
  // Left edge (first building column 75) and right edge (last 124) on row 60; top edge (first
  // building row 35) on column 100.
  for (int k = 1; k <= n; ++k) {
    EXPECT_EQ(g.At(75 - k, 60), GeometryLabel::kMargin) << k;
    EXPECT_EQ(g.At(124 + k, 60), GeometryLabel::kMargin) << k;
    EXPECT_EQ(g.At(100, 35 - k), GeometryLabel::kMargin) << k;
  }
  EXPECT_EQ(g.At(75 - n - 1, 60), GeometryLabel::kOpenSky);
  EXPECT_EQ(g.At(124 + n + 1, 60), GeometryLabel::kOpenSky);
  EXPECT_EQ(g.At(100, 35 - n - 1), GeometryLabel::kOpenSky);
  EXPECT_EQ(g.At(75, 60), GeometryLabel::kBuilding);
}

TEST(GeometryLabels, DistanceMarginAddsAtanOfMetresOverRange) {
  GeometryLabelOptions o = Exact();
  o.city_margin_m = 1.0;
  const GeometryLabels g = ComputeGeometryLabels(BoxCity(), Pinhole(kW, kH, kF), LookingNorth({0, 0, 0}), o);
  // The edge pixel (75, 60) sees the face at distance 20 |d| / d_north.
  const Eigen::Vector3d d(75 - kCx, kF, kCy - 60);
  const double range = 20.0 * d.norm() / kF;
  const double r = std::atan(1.0 / range) * kF;  // 4.8 px
  const int n = static_cast<int>(std::floor(r));
  ASSERT_EQ(n, 4);
  for (int k = 1; k <= n; ++k) EXPECT_EQ(g.At(75 - k, 60), GeometryLabel::kMargin) << k;
  EXPECT_EQ(g.At(75 - n - 1, 60), GeometryLabel::kOpenSky);
}

TEST(GeometryLabels, AngularAndDistanceMarginsAddLinearly) {
  // The margin is a + atan(m / d), bounds summed: 2 deg (3.49 px) and 1 m at the edge's range
  // (4.8 px) give 8.3 px: 8 pixels, where the quadrature sum (5.9 px) would give 5.
  GeometryLabelOptions o = Exact();
  o.margin_deg = 2.0;
  o.city_margin_m = 1.0;
  const GeometryLabels g = ComputeGeometryLabels(BoxCity(), Pinhole(kW, kH, kF), LookingNorth({0, 0, 0}), o);
  const Eigen::Vector3d d(75 - kCx, kF, kCy - 60);
  const double range = 20.0 * d.norm() / kF;
  const double a = 2.0 * std::numbers::pi / 180.0, b = std::atan(1.0 / range);
  const int n = static_cast<int>(std::floor((a + b) * kF));
  ASSERT_EQ(n, 8);
  ASSERT_EQ(static_cast<int>(std::floor(std::sqrt(a * a + b * b) * kF)), 5);
  for (int k = 1; k <= n; ++k) EXPECT_EQ(g.At(75 - k, 60), GeometryLabel::kMargin) << k;
  EXPECT_EQ(g.At(75 - n - 1, 60), GeometryLabel::kOpenSky);
}

// A lidar wall x in [-10, 10], z in [0, 10] at y = 15, 0.1 m grid; camera 1.5 m up.
SegmentGeometry LidarWall(const Eigen::AlignedBox2d& hole = Eigen::AlignedBox2d()) {
  SegmentGeometryOptions o;
  o.sources = GeometrySources::kLidar;
  return MakeSegmentGeometry({}, {test::WallGrid(-10, 10, 0, 10, 15, 0.1, hole)}, o);
}

TEST(GeometryLabels, LidarMissIsUnknownBeyondTheScannersReach) {
  const SegmentGeometry wall = LidarWall();
  GeometryLabelOptions o = Exact();
  o.lidar_alone_trust_reach_m = 10.0;  // lidar alone; with a city model lidar_full_reach_m
  o.close_lidar_holes = false;
  o.lidar_volume = false;  // the reach rule alone
  const int w = 200, h = 300;
  const double cy = (h - 1) / 2.0;
  const GeometryLabels g = ComputeGeometryLabels(wall, Pinhole(w, h, kF), LookingNorth({0, 0, 1.5}), o);
  // Open sky needs z_cam + reach tan(e) >= top + allowance: tan(e) >= (12 - 1.5) / 10.
  const double e_min = std::atan(10.5 / 10.0) * 180.0 / std::numbers::pi;  // 46.4 deg
  std::size_t open = 0, unknown = 0;
  for (int v = 0; v <= 149; ++v) {
    const double e = test::PinholeElevationDeg(v, cy, kF);
    for (int u = 0; u < w; ++u) {
      const GeometryLabel l = g.At(u, v);
      if (IsSolid(l)) continue;
      if (std::abs(e - e_min) < 0.5) continue;  // the pixel's rows around the threshold
      // Only the pixel's centre decides; elevations off the centre column are a little lower
      // than the row's, so test with the centre ray's own elevation.
      const Eigen::Vector3d d(u - (w - 1) / 2.0, kF, cy - v);
      const double e_ray = std::asin(d.z() / d.norm()) * 180.0 / std::numbers::pi;
      if (std::abs(e_ray - e_min) < 0.05) continue;
      EXPECT_EQ(l, e_ray >= e_min ? GeometryLabel::kOpenSky : GeometryLabel::kUnknown) << u << "," << v;
      (l == GeometryLabel::kOpenSky ? open : unknown) += 1;
    }
  }
  EXPECT_GT(open, 1000u);
  EXPECT_GT(unknown, 1000u);
  // Far from every scanned point (beyond lidar_max_range_m), nothing is open sky.
  const GeometryLabels far = ComputeGeometryLabels(wall, Pinhole(w, h, kF), LookingNorth({0, -200, 1.5}), o);
  EXPECT_EQ(far.counts[static_cast<int>(GeometryLabel::kOpenSky)], 0u);
  EXPECT_GT(far.counts[static_cast<int>(GeometryLabel::kUnknown)], 10000u);
}

TEST(GeometryLabels, AHoleInAScannedFacadeIsBuilding) {
  // A 2 m x 2 m window (no returns from glass) centred at (0, 15, 4).
  const SegmentGeometry wall = LidarWall(Eigen::AlignedBox2d(Eigen::Vector2d(-1, 3), Eigen::Vector2d(1, 5)));
  GeometryLabelOptions o = Exact();
  const Pose pose = LookingNorth({0, 0, 1.5});
  // The window's centre pixel: direction (0, 15, 2.5).
  const int u = 100, v = static_cast<int>(std::lround(kCy - kF * 2.5 / 15.0));
  // Either rule closes it: the vertical probes (solid above and below at one depth) ...
  o.lidar_volume = false;
  o.close_lidar_holes = true;
  const GeometryLabels closed = ComputeGeometryLabels(wall, Pinhole(kW, kH, kF), pose, o);
  EXPECT_EQ(closed.At(u, v), GeometryLabel::kBuilding);
  EXPECT_GT(closed.probe_rays, 0u);
  EXPECT_EQ(closed.volume_blocked, 0u);
  // ... and the volume rule (the ray passes the wall's cells below the scanned top, 10 m).
  o.lidar_volume = true;
  o.close_lidar_holes = false;
  const GeometryLabels by_volume = ComputeGeometryLabels(wall, Pinhole(kW, kH, kF), pose, o);
  EXPECT_EQ(by_volume.At(u, v), GeometryLabel::kBuilding);
  EXPECT_GT(by_volume.volume_blocked, 0u);
  EXPECT_EQ(by_volume.probe_rays, 0u);
  o.lidar_volume = false;
  const GeometryLabels open = ComputeGeometryLabels(wall, Pinhole(kW, kH, kF), pose, o);
  EXPECT_FALSE(IsSolid(open.At(u, v)));
  // The sky above the wall's top stays what the reach rule says, not a hole.
  EXPECT_FALSE(IsSolid(closed.At(u, 5)));
}

// The unscanned-top rule on a lidar wall at y = 15 m (0.1 m grid, x in [-10, 10]) and a camera
// 1.5 m up looking north. A 15 deg top beam fired from the camera meets the wall at
// 1.5 + 15 tan(15 deg) = 5.52 m; a column whose top is within 1 m of that (or above it, but seen
// from the camera less than 25 deg up: below 1.5 + 15 tan(25 deg) = 8.49 m) is not known to end
// there. The test pixel is the centre column's ray over the wall at 7 m: elevation
// atan(5.5 / 15) = 20.1 deg, which the reach rule trusts (tan e >= (top + 2 - 1.5) / 30 for every
// top below 10.5 m).
struct OverTheWall {
  GeometryLabel label;
  std::size_t unscanned = 0;
};

// The unobserved rule (lidar alone) is off here: nothing was scanned beyond the wall.
OverTheWall LabelOverWall(double wall_top_m, bool rule, const std::vector<TriangleMesh>& city = {}) {
  SegmentGeometryOptions so;
  so.sources = city.empty() ? GeometrySources::kLidar : GeometrySources::kBoth;
  const SegmentGeometry g = MakeSegmentGeometry(city, {test::WallGrid(-10, 10, 0, wall_top_m, 15, 0.1)}, so);
  GeometryLabelOptions o = Exact();
  o.lidar_unobserved_unknown = false;
  o.lidar_unscanned_tops = rule;
  const int u = 100, v = static_cast<int>(std::lround(kCy - kF * 5.5 / 15.0));
  const GeometryLabels labels = ComputeGeometryLabels(g, Pinhole(kW, kH, kF), LookingNorth({0, 0, 1.5}), o);
  return {labels.At(u, v), labels.unscanned_top};
}

TEST(GeometryLabels, AWallWhoseTopTheScannerDidNotSeeLeavesUnknownAboveIt) {
  // Scanned up to 5.5 m: where the top beam ran out. The wall may go on: unknown above it.
  const OverTheWall cut = LabelOverWall(5.5, true);
  EXPECT_EQ(cut.label, GeometryLabel::kUnknown);
  EXPECT_GT(cut.unscanned, 0u);
  // Without the rule the same ray was open sky (the reach rule alone).
  EXPECT_EQ(LabelOverWall(5.5, false).label, GeometryLabel::kOpenSky);
  // Scanned up to 6 m, above the beam's 5.52 m but seen from the camera at 16.7 deg (< 25): still
  // a top the head's beam may have cut (fired from farther along the path).
  EXPECT_EQ(LabelOverWall(6.0, true).label, GeometryLabel::kUnknown);
  // Scanned up to 8 m (22.8 deg): the ray at 7 m is inside the scanned wall (the volume rule).
  EXPECT_EQ(LabelOverWall(8.0, true).label, GeometryLabel::kBuilding);
}

TEST(GeometryLabels, AWallWhoseTopTheScannerSawGivesOpenSkyAboveIt) {
  // Top at 4 m, more than 1 m below the top beam's 5.52 m: the beam passed above it, it ends there.
  const OverTheWall low = LabelOverWall(4.0, true);
  EXPECT_EQ(low.label, GeometryLabel::kOpenSky);
  EXPECT_EQ(low.unscanned, 0u);
  // Inside the tolerance (4.8 m > 5.52 - 1, and > 5.65 - 1 at the far side of the 1 m cell, where
  // the height field is sampled): not known to end there.
  EXPECT_EQ(LabelOverWall(4.8, true).label, GeometryLabel::kUnknown);
}

TEST(GeometryLabels, AProfiledWallsTopIsItsTop) {
  // Scanned up to 9 m: seen from the camera at atan(7.5 / 15) = 26.6 deg, more than 10 deg above
  // the top beam: something steeper swept it, its top is known. A ray over it at 10 m
  // (elevation atan(8.5 / 15) = 29.5 deg; reach rule: tan e >= 9.5 / 30) is open sky.
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kLidar;
  const SegmentGeometry g = MakeSegmentGeometry({}, {test::WallGrid(-10, 10, 0, 9.0, 15, 0.1)}, so);
  const int u = 100, v = static_cast<int>(std::lround(kCy - kF * 8.5 / 15.0));
  GeometryLabelOptions o = Exact();
  o.lidar_unobserved_unknown = false;
  const GeometryLabels labels = ComputeGeometryLabels(g, Pinhole(kW, kH, kF), LookingNorth({0, 0, 1.5}), o);
  EXPECT_EQ(labels.At(u, v), GeometryLabel::kOpenSky);
}

TEST(GeometryLabels, LidarAloneLeavesUnknownOverGroundItNeverSaw) {
  // The wall with its top seen (4 m) and the ray over it at 7 m (20.1 deg). Beyond the 30 m
  // reach the ray passes 5 m cells with no lidar point until it is 30 m above the tallest wall
  // (z = 34 m at 88.6 m): unknown. With scanned ground along the ray (x in [-3, 3], y up to
  // 100 m, 2 m spacing) every cell it passes holds a point: open sky.
  PointCloud wall = test::WallGrid(-10, 10, 0, 4.0, 15, 0.1);
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kLidar;
  const int u = 100, v = static_cast<int>(std::lround(kCy - kF * 5.5 / 15.0));
  const GeometryLabels bare =
      ComputeGeometryLabels(MakeSegmentGeometry({}, {wall}, so), Pinhole(kW, kH, kF), LookingNorth({0, 0, 1.5}), Exact());
  EXPECT_EQ(bare.At(u, v), GeometryLabel::kUnknown);
  for (double x = -3; x <= 3; x += 2) {
    for (double y = 0; y <= 100; y += 2) {
      wall.xyz.emplace_back(x, y, -0.5);
      wall.las_class.push_back(2);
    }
  }
  const GeometryLabels seen =
      ComputeGeometryLabels(MakeSegmentGeometry({}, {wall}, so), Pinhole(kW, kH, kF), LookingNorth({0, 0, 1.5}), Exact());
  EXPECT_EQ(seen.At(u, v), GeometryLabel::kOpenSky);
}

TEST(GeometryLabels, ACityModelBuildingExplainsAnUnscannedTop) {
  // The same cut wall, now inside a modelled building 8 m tall ([-10, 10] x [15, 25]) on a ground
  // of 300 m each way: the model knows the height. The ray at 7 m over the wall hits the model;
  // a ray over the model (at 9.5 m at y = 15: elevation 28.1 deg) is open sky, not unknown.
  const std::vector<TriangleMesh> city = {test::MakeBox({-10, 15, 0}, {10, 25, 8}), Ground(300, -2)};
  EXPECT_EQ(LabelOverWall(5.5, true, city).label, GeometryLabel::kBuilding);
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kBoth;
  const SegmentGeometry g = MakeSegmentGeometry(city, {test::WallGrid(-10, 10, 0, 5.5, 15, 0.1)}, so);
  const int u = 100, v = static_cast<int>(std::lround(kCy - kF * 8.0 / 15.0));
  // The unobserved rule, which the same counter counts, is off as in LabelOverWall: nothing was
  // scanned beyond the wall (rays grazing the model's sides pass over that ground).
  GeometryLabelOptions o = Exact();
  o.lidar_unobserved_unknown = false;
  const GeometryLabels labels = ComputeGeometryLabels(g, Pinhole(kW, kH, kF), LookingNorth({0, 0, 1.5}), o);
  EXPECT_EQ(labels.At(u, v), GeometryLabel::kOpenSky);
  EXPECT_EQ(labels.unscanned_top, 0u);
}

TEST(GeometryLabels, OnlyACityModelWithoutLidarMakesItsOpenSkyCityOnly) {
  // The fusion's city-only checks (FusionOptions::CityOnly) key on this flag: set for the city
  // model alone, never where lidar is in the scene.
  const Camera camera = Pinhole(kW, kH, kF);
  const Pose pose = LookingNorth({0, 0, 1.5});
  EXPECT_TRUE(ComputeGeometryLabels(BoxCity(), camera, pose, Exact()).open_sky_city_only);
  EXPECT_FALSE(ComputeGeometryLabels(LidarWall(), camera, pose, Exact()).open_sky_city_only);
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kBoth;
  const SegmentGeometry both = MakeSegmentGeometry({test::MakeBox({-5, 20, -10}, {5, 30, 8}), Ground(300, -2)},
                                                   {test::WallGrid(-10, 10, 0, 5.5, 15, 0.1)}, so);
  EXPECT_FALSE(ComputeGeometryLabels(both, camera, pose, Exact()).open_sky_city_only);
}

TEST(GeometryLabels, CameraInsideABuildingWarnsAndLeavesTheColour) {
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kCity;
  const SegmentGeometry city = MakeSegmentGeometry({test::MakeBox({-5, -5, -5}, {5, 5, 5})}, {}, so);
  const GeometryLabels g = ComputeGeometryLabels(city, Pinhole(kW, kH, kF), LookingNorth({0, 0, 0}), Exact(), "img7");
  EXPECT_TRUE(g.camera_inside);
  ASSERT_FALSE(g.warnings.empty());
  EXPECT_NE(g.warnings[0].find("img7"), std::string::npos);
  EXPECT_EQ(g.counts[static_cast<int>(GeometryLabel::kUnknown)], static_cast<std::size_t>(kW) * 75);
  for (GeometryLabel l : {GeometryLabel::kBuilding, GeometryLabel::kMargin, GeometryLabel::kOpenSky}) {
    EXPECT_EQ(g.counts[static_cast<int>(l)], 0u);
  }
}

TEST(GeometryLabels, EmptySceneClaimsNoOpenSky) {
  SegmentGeometryOptions so;
  const SegmentGeometry none = MakeSegmentGeometry({}, {}, so);
  EXPECT_TRUE(none.empty());
  const GeometryLabels g = ComputeGeometryLabels(none, Pinhole(kW, kH, kF), LookingNorth({0, 0, 0}), Exact());
  EXPECT_EQ(g.counts[static_cast<int>(GeometryLabel::kUnknown)], static_cast<std::size_t>(kW) * 75);
}

TEST(GeometryLabels, SameLabelsWhateverTheThreadCount) {
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kBoth;
  const SegmentGeometry g =
      MakeSegmentGeometry({test::MakeBox({-30, 25, 0}, {-15, 35, 20})}, {test::WallWithHoleAndCrown()}, so);
  GeometryLabelOptions o;
  o.threads = 1;
  const GeometryLabels one = ComputeGeometryLabels(g, Pinhole(kW, kH, kF), LookingNorth({0, 0, 1.5}), o);
  o.threads = 2;
  const GeometryLabels two = ComputeGeometryLabels(g, Pinhole(kW, kH, kF), LookingNorth({0, 0, 1.5}), o);
  EXPECT_EQ(one.labels, two.labels);
  ASSERT_EQ(one.sky_coverage.size(), two.sky_coverage.size());
  for (std::size_t i = 0; i < one.sky_coverage.size(); ++i) {
    const float a = one.sky_coverage[i], b = two.sky_coverage[i];
    EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << i;
  }
  EXPECT_GT(one.counts[static_cast<int>(GeometryLabel::kBuilding)], 1000u);
}

void ExpectSameLabels(const GeometryLabels& a, const GeometryLabels& b) {
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.counts, b.counts);
  EXPECT_EQ(a.volume_blocked, b.volume_blocked);
  EXPECT_EQ(a.unscanned_top, b.unscanned_top);
  EXPECT_EQ(a.rays_cast, b.rays_cast);
  ASSERT_EQ(a.sky_coverage.size(), b.sky_coverage.size());
  for (std::size_t i = 0; i < a.sky_coverage.size(); ++i) {
    const float x = a.sky_coverage[i], y = b.sky_coverage[i];
    EXPECT_TRUE((std::isnan(x) && std::isnan(y)) || x == y) << i;
  }
}

// Walls near (y = 15, top 5.5 m: unscanned) and far (y = 60, beyond the 30 m reach), with
// scanned ground along part of the view: the volume, unscanned-top and unobserved rules all
// decide some misses, and the march crosses long stretches of empty 1 m cells.
TEST(GeometryLabels, TheWallMarchsLeapsOverEmptyCellsChangeNoLabel) {
  PointCloud lidar = test::WallGrid(-10, 10, 0, 5.5, 15, 0.1);
  const PointCloud far = test::WallGrid(-40, -15, 0, 14, 60, 0.25);
  lidar.xyz.insert(lidar.xyz.end(), far.xyz.begin(), far.xyz.end());
  lidar.las_class.insert(lidar.las_class.end(), far.las_class.begin(), far.las_class.end());
  for (double x = 5; x <= 25; x += 2) {
    for (double y = 20; y <= 110; y += 2) {
      lidar.xyz.emplace_back(x, y, -0.5);
      lidar.las_class.push_back(2);
    }
  }
  for (const bool with_city : {false, true}) {
    SegmentGeometryOptions so;
    so.sources = with_city ? GeometrySources::kBoth : GeometrySources::kLidar;
    const std::vector<TriangleMesh> city = {test::MakeBox({-40, 70, 0}, {-20, 80, 25}), Ground(300, -2)};
    SegmentGeometry g = MakeSegmentGeometry(with_city ? city : std::vector<TriangleMesh>{}, {lidar}, so);
    ASSERT_EQ(g.building_heights.empty_reach_cells.size(), g.building_heights.max_z.size());
    EXPECT_GT(g.building_heights.EmptyRadiusAt(Eigen::Vector2d(0, 40)), 5.0);
    GeometryLabelOptions o;
    o.rays_per_pixel = 4;
    const Camera camera = Pinhole(kW, kH, kF);
    const GeometryLabels leaping = ComputeGeometryLabels(g, camera, LookingNorth({0, 0, 1.5}), o);
    g.building_heights.empty_reach_cells.clear();  // the plain march, sample by sample
    const GeometryLabels plain = ComputeGeometryLabels(g, camera, LookingNorth({0, 0, 1.5}), o);
    ExpectSameLabels(leaping, plain);
    EXPECT_GT(plain.volume_blocked, 100u) << with_city;
    // Lidar alone, every miss crosses unobserved ground or the cut wall's unknown top.
    if (with_city) EXPECT_GT(plain.counts[static_cast<int>(GeometryLabel::kOpenSky)], 100u);
    if (!with_city) EXPECT_GT(plain.unscanned_top, 100u);
  }
}

TEST(GeometryLabels, CentreRaysMadeBeforehandGiveTheSameLabels) {
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kBoth;
  const SegmentGeometry g =
      MakeSegmentGeometry({test::MakeBox({-30, 25, 0}, {-15, 35, 20})}, {test::WallWithHoleAndCrown()}, so);
  const Camera camera = Pinhole(kW, kH, kF);
  std::vector<Eigen::Vector3d> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  const GeometryLabels own = ComputeGeometryLabels(g, camera, LookingNorth({0, 0, 1.5}));
  const GeometryLabels given = ComputeGeometryLabels(g, camera, {rays, valid}, LookingNorth({0, 0, 1.5}));
  ExpectSameLabels(own, given);
  EXPECT_GT(own.counts[static_cast<int>(GeometryLabel::kBuilding)], 1000u);
  rays.pop_back();
  valid.pop_back();
  EXPECT_THROW(ComputeGeometryLabels(g, camera, {rays, valid}, LookingNorth({0, 0, 1.5})), InputError);
}

TEST(GeometryLabels, OptionsOutOfRangeAreRefused) {
  const SegmentGeometry city = BoxCity();
  auto bad = [&](auto change) {
    GeometryLabelOptions o;
    change(o);
    EXPECT_THROW(ComputeGeometryLabels(city, Pinhole(kW, kH, kF), LookingNorth({0, 0, 0}), o), InputError);
  };
  bad([](auto& o) { o.rays_per_pixel = 3; });
  bad([](auto& o) { o.margin_deg = -1; });
  bad([](auto& o) { o.margin_deg = std::nan(""); });
  bad([](auto& o) { o.foliage_min_sky = 1.5; });
  bad([](auto& o) { o.lidar_full_reach_m = 0; });
  bad([](auto& o) { o.hole_max_angle_deg = 0; });
  bad([](auto& o) { o.threads = -2; });
  bad([](auto& o) { o.lidar_beam_top_deg = 90; });
  bad([](auto& o) { o.lidar_beam_tolerance_m = -1; });
  bad([](auto& o) { o.lidar_profiled_above_deg = std::nan(""); });
}

}  // namespace
}  // namespace skydome
