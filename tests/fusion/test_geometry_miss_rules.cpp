// The all-miss pixels' label rules (the lidar wall march, the trust rules): run on any number of
// threads they give the same labels; the horizon test without asin cuts where asin does; the
// per-cell bounds on MaxZWithin hold; and deciding them coarse-to-fine (coarse_miss_rules)
// agrees with deciding every pixel, and with the closed form of a scanned wall's top, except
// within a step of the boundary.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "../../fusion/src/height_within_bounds.hpp"
#include "fusion/geometry_test_scenes.hpp"
#include "lidar/ray_test_shapes.hpp"
#include "skydome/fusion/geometry_labels.hpp"

namespace skydome {
namespace {

using test::LookingNorth;
using test::Pinhole;

constexpr int kW = 240, kH = 180;
constexpr double kF = 120.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

Pose Pitched(const Eigen::Vector3d& c, double pitch_deg) {
  Pose p = LookingNorth(c);
  const double a = pitch_deg / kRadToDeg;
  p.R_world_from_camera = Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX())) * p.R_world_from_camera;
  return p;
}

// Posts of points every metre along x at y = 30.5, 12 m tall (0.1 m apart up each): the 1 m
// wall grid sees one continuous wall 12 m high, but most rays pass between the posts, so the
// wall's pixels are decided by the volume rule: building below its top, not above (beyond
// the full reach it is extruded to the tallest wall, itself). Above it the unscanned-top and
// unobserved rules, or with a city model behind it the model's trust, decide.
SegmentGeometry PostWall(bool with_city) {
  PointCloud lidar;
  for (double x = -60; x <= 60; x += 1.0) {
    const PointCloud post = test::WallGrid(x, x, 0, 12, 30.5, 0.1);
    lidar.xyz.insert(lidar.xyz.end(), post.xyz.begin(), post.xyz.end());
    lidar.las_class.insert(lidar.las_class.end(), post.las_class.begin(), post.las_class.end());
  }
  SegmentGeometryOptions so;
  so.sources = with_city ? GeometrySources::kBoth : GeometrySources::kLidar;
  std::vector<TriangleMesh> city;
  if (with_city) city = {test::MakeBox({25, 70, 0}, {45, 80, 25})};
  return MakeSegmentGeometry(city, {lidar}, so);
}

GeometryLabelOptions NoMargins() {
  GeometryLabelOptions o;
  o.rays_per_pixel = 1;
  o.margin_deg = 0;
  o.lidar_margin_m = 0;
  o.city_margin_m = 0;
  return o;
}

void ExpectSame(const GeometryLabels& a, const GeometryLabels& b) {
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.counts, b.counts);
  EXPECT_EQ(a.volume_blocked, b.volume_blocked);
  EXPECT_EQ(a.unscanned_top, b.unscanned_top);
  EXPECT_EQ(a.misses_decided, b.misses_decided);
}

TEST(GeometryMissRules, OneThreadOrTwoGiveTheSameLabels) {
  for (const bool with_city : {false, true}) {
    const SegmentGeometry g = PostWall(with_city);
    const Camera camera = Pinhole(kW, kH, kF);
    const Pose pose = Pitched({0, 0, 1.5}, 12);
    for (const bool coarse : {false, true}) {
      GeometryLabelOptions o;  // the defaults: 4 sub-rays, margins
      o.coarse_step_px = 4;
      o.coarse_miss_rules = coarse;
      GeometryLabels one, two;
      tbb::task_arena(1).execute([&] { one = ComputeGeometryLabels(g, camera, pose, o); });
      tbb::task_arena(2).execute([&] { two = ComputeGeometryLabels(g, camera, pose, o); });
      ExpectSame(one, two);
      EXPECT_GT(one.volume_blocked, 1000u) << with_city;
      EXPECT_GT(one.misses_decided, 1000u) << with_city;
    }
  }
}

// Not cast exactly where asin of the ray's sine elevation is below the horizon, for horizons
// through the image, at its edges and at the extremes.
TEST(GeometryMissRules, TheHorizonCutIsAsinsOwn) {
  const SegmentGeometry g = PostWall(false);
  const Camera camera = Pinhole(kW, kH, kF);
  const Pose pose = Pitched({0, 0, 1.5}, 12);
  std::vector<Eigen::Vector3d> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  for (const double horizon_deg : {-90.0, -25.0, 0.0, 3.7, 12.0, 48.9, 90.0}) {
    GeometryLabelOptions o = NoMargins();
    o.horizon_deg = horizon_deg;
    const GeometryLabels labels = ComputeGeometryLabels(g, camera, {rays, valid}, pose, o);
    std::size_t below = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Eigen::Vector3d d = pose.WorldFromCameraDirection(rays[i]).normalized();
      const bool expect_below = std::asin(std::clamp(d.z() / d.norm(), -1.0, 1.0)) < horizon_deg / kRadToDeg;
      below += expect_below;
      ASSERT_EQ(static_cast<GeometryLabel>(labels.labels[i]) == GeometryLabel::kNotCast, expect_below)
          << "horizon " << horizon_deg << " deg, pixel " << i;
    }
    if (horizon_deg == 3.7) EXPECT_GT(below, rays.size() / 10);
  }
}

// MaxZWithin between the highest cell of the squares around the point's cell, at random points
// in and around random grids of 1 m and 5 m cells, for radii below, at and above a cell.
TEST(HeightWithinBounds, BoundMaxZWithinEverywhere) {
  std::mt19937 rng(11);
  for (const double cell_m : {1.0, 5.0}) {
    LidarHeightGrid grid;
    grid.cell_m = cell_m;
    grid.min_xy = {-13.25, 7.5};
    grid.nx = 37;
    grid.ny = 23;
    grid.max_z.assign(static_cast<std::size_t>(grid.nx) * grid.ny, -std::numeric_limits<float>::infinity());
    std::uniform_real_distribution<double> z(0.0, 30.0), coin(0.0, 1.0);
    for (float& v : grid.max_z) {
      if (coin(rng) < 0.3) v = static_cast<float>(z(rng));
    }
    for (const double radius_m : {0.4 * cell_m, 1.0 * cell_m, 1.5, 1.5 * cell_m, 2.9 * cell_m}) {
      const fusion_internal::HeightWithinBounds bounds(grid, radius_m);
      std::uniform_real_distribution<double> x(grid.min_xy.x() - 3 * cell_m, grid.min_xy.x() + (grid.nx + 3) * cell_m);
      std::uniform_real_distribution<double> y(grid.min_xy.y() - 3 * cell_m, grid.min_xy.y() + (grid.ny + 3) * cell_m);
      int inside = 0, decided = 0;
      for (int k = 0; k < 20000; ++k) {
        // Half the points on cell edges and corners, where rounding decides.
        Eigen::Vector2d p(x(rng), y(rng));
        if (k % 2 == 0) p = grid.min_xy + (((p - grid.min_xy) / cell_m).array().round() * cell_m).matrix();
        double lower = 0, upper = 0;
        if (!bounds.At(p, lower, upper)) continue;
        ++inside;
        const double exact = grid.MaxZWithin(p, radius_m);
        ASSERT_LE(lower, exact) << "cell " << cell_m << " radius " << radius_m << " at " << p.transpose();
        ASSERT_GE(upper, exact) << "cell " << cell_m << " radius " << radius_m << " at " << p.transpose();
        decided += lower == upper;
      }
      EXPECT_GT(inside, 10000) << cell_m << " " << radius_m;
      if (radius_m == 1.5 && cell_m == 1.0) {
        EXPECT_EQ(bounds.inner_cells(), 1);
        EXPECT_EQ(bounds.outer_cells(), 2);
        EXPECT_GT(decided, inside / 3);
      }
    }
  }
}

// The wall's top from the camera: the ray along pixel i reaches the wall's cells (y >= 30.5)
// at horizontal distance 30.5 / cos(azimuth) and is blocked there below 12 m; the march's
// 0.5 m samples blur it by one sample.
struct WallTop {
  bool surely_building = false, surely_not = false, at_wall = false;
};

WallTop ClosedFormAt(const Eigen::Vector3d& d, double zc) {
  WallTop w;
  const double h = std::hypot(d.x(), d.y());
  if (!(d.y() > 0.2 * h)) return w;
  const double t = 30.5 * h / d.y();
  const double x_at_wall = t * d.x() / h;
  if (std::abs(x_at_wall) > 50) return w;
  w.at_wall = true;
  const double tan_e = d.z() / h;
  w.surely_building = zc + (t + 1.0) * tan_e < 12.0 - 0.05;
  w.surely_not = zc + t * tan_e > 12.0 + 0.05;
  return w;
}

TEST(GeometryMissRules, CoarseToFineAgreesWithEveryPixelAndTheWallsTop) {
  const SegmentGeometry g = PostWall(false);
  const Camera camera = Pinhole(kW, kH, kF);
  const Pose pose = Pitched({0, 0, 1.5}, 12);
  std::vector<Eigen::Vector3d> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  GeometryLabelOptions o = NoMargins();
  o.coarse_step_px = 1;
  const GeometryLabels exact = ComputeGeometryLabels(g, camera, pose, o);
  ASSERT_GT(exact.volume_blocked, 2000u);
  for (const int step : {2, 4, 8}) {
    o.coarse_step_px = step;
    o.coarse_miss_rules = false;
    const GeometryLabels cast_coarse = ComputeGeometryLabels(g, camera, pose, o);
    o.coarse_miss_rules = true;
    const GeometryLabels coarse = ComputeGeometryLabels(g, camera, pose, o);
    EXPECT_LT(coarse.misses_decided, cast_coarse.misses_decided * (step == 2 ? 0.6 : 0.35)) << step;
    std::size_t checked = 0, differing = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const int x = static_cast<int>(i % kW), y = static_cast<int>(i / kW);
      const GeometryLabel l = static_cast<GeometryLabel>(coarse.labels[i]);
      differing += l != static_cast<GeometryLabel>(cast_coarse.labels[i]);
      // Away from the wall's top (one step up and down), the closed form decides.
      bool near_top = false;
      for (int dy = -step; dy <= step && !near_top; ++dy) {
        const int yy = y + dy;
        if (yy < 0 || yy >= kH) continue;
        const WallTop w = ClosedFormAt(pose.WorldFromCameraDirection(rays[static_cast<std::size_t>(yy) * kW + x]), 1.5);
        near_top = !w.at_wall || !(w.surely_building || w.surely_not);
      }
      const WallTop w = ClosedFormAt(pose.WorldFromCameraDirection(rays[i]), 1.5);
      if (near_top || !w.at_wall || l == GeometryLabel::kNotCast) continue;
      ++checked;
      EXPECT_EQ(l == GeometryLabel::kBuilding, w.surely_building) << "step " << step << " pixel " << x << ", " << y;
      EXPECT_EQ(static_cast<GeometryLabel>(exact.labels[i]) == GeometryLabel::kBuilding, w.surely_building)
          << "pixel " << x << ", " << y;
    }
    EXPECT_GT(checked, static_cast<std::size_t>(kW * kH) / 3) << step;
    EXPECT_LT(differing, rays.size() / 50) << step;
  }
}

TEST(GeometryMissRules, OffOrStepOneDecidesEveryMiss) {
  const SegmentGeometry g = PostWall(true);
  const Camera camera = Pinhole(kW, kH, kF);
  const Pose pose = Pitched({0, 0, 1.5}, 12);
  GeometryLabelOptions o = NoMargins();
  o.coarse_miss_rules = true;
  o.coarse_step_px = 1;
  const GeometryLabels every = ComputeGeometryLabels(g, camera, pose, o);
  std::size_t misses = 0;  // every cast pixel not hit (one ray each, no holes closed)
  for (std::size_t i = 0; i < every.labels.size(); ++i) {
    const auto l = static_cast<GeometryLabel>(every.labels[i]);
    misses += l != GeometryLabel::kNotCast && every.sky_coverage[i] == 1.0f;
  }
  EXPECT_EQ(every.misses_decided, misses);
  o.coarse_step_px = 4;
  o.coarse_miss_rules = false;
  const GeometryLabels off = ComputeGeometryLabels(g, camera, pose, o);
  std::size_t off_misses = 0;
  for (std::size_t i = 0; i < off.labels.size(); ++i) {
    off_misses += static_cast<GeometryLabel>(off.labels[i]) != GeometryLabel::kNotCast && off.sky_coverage[i] == 1.0f;
  }
  EXPECT_EQ(off.misses_decided, off_misses);
}

}  // namespace
}  // namespace skydome
