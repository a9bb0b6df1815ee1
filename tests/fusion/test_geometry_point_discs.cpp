// Points as discs against closed forms: the radius on a square grid, gaps when discs are too
// small (uncovered share 1 - pi r^2 / s^2), a crown's transmission (Beer-Lambert over a ball),
// vegetation from the shape where classes are absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "fusion/geometry_test_scenes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/lidar/point_discs.hpp"
#include "skydome/lidar/ray_caster.hpp"

namespace skydome {
namespace {

constexpr double kS = 0.1;  // grid step, m
const double kSqrt2 = std::sqrt(2.0);

// Parallel rays along +y through random points of the wall's inner region; share that misses.
double MissShare(const SegmentGeometry& g, double x0, double x1, double z0, double z1, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(x0, x1), uz(z0, z1);
  std::vector<Ray> rays(n);
  for (auto& r : rays) {
    r.origin_enu = Eigen::Vector3d(ux(rng), 0.0, uz(rng));
    r.direction = Eigen::Vector3f::UnitY();
  }
  std::vector<Hit> hits(n);
  RayCaster(g.scene).Intersect(rays, hits);
  return static_cast<double>(std::count_if(hits.begin(), hits.end(), [](const Hit& h) { return !h.hit(); })) / n;
}

SegmentGeometry Lidar(const PointCloud& c, const PointDiscOptions& d = {}) {
  SegmentGeometryOptions o;
  o.sources = GeometrySources::kLidar;
  o.discs = d;
  return MakeSegmentGeometry({}, {c}, o);
}

TEST(PointDiscs, GridOfStepSGetsRadiusAboutS) {
  const PointCloud wall = test::WallGrid(-3, 3, 0, 6, 15, kS);
  const PointDiscs discs = MakePointDiscs(wall);
  // Mean distance to the 8 nearest on a square grid: (4 s + 4 sqrt(2) s) / 8; radius 0.85 x.
  const double spacing = (4.0 + 4.0 * kSqrt2) / 8.0 * kS;
  std::size_t interior = 0;
  for (std::size_t i = 0; i < wall.size(); ++i) {
    const Eigen::Vector3d& p = wall.xyz[i];
    if (std::abs(p.x()) > 2.5 || p.z() < 0.5 || p.z() > 5.5) continue;
    ++interior;
    EXPECT_NEAR(discs.spacing_m[i], spacing, 1e-4);
    EXPECT_NEAR(discs.radius_m[i], 0.85 * spacing, 1e-4);
    EXPECT_LT(discs.curvature[i], 1e-6);
  }
  EXPECT_GT(interior, 2000u);
  EXPECT_NEAR(0.85 * spacing / kS, 1.026, 0.001);
  // Planar points get oriented discs with the wall's normal (+-y).
  EXPECT_GT(discs.oriented_centres_enu.size(), wall.size() * 9 / 10);
  for (const auto& n : discs.oriented_normals) EXPECT_NEAR(std::abs(n.y()), 1.0f, 1e-4f);
  EXPECT_EQ(discs.vegetation_from_shape, 0u);
}

TEST(PointDiscs, DiscsCloseTheWallAndBlockRays) {
  const SegmentGeometry g = Lidar(test::WallGrid(-3, 3, 0, 6, 15, kS));
  EXPECT_EQ(MissShare(g, -2.5, 2.5, 0.5, 5.5, 20000, 1), 0.0);
  // A camera in front sees building over the wall's whole projection.
  GeometryLabelOptions o;
  o.rays_per_pixel = 4;
  o.margin_deg = 0;
  o.lidar_margin_m = 0;
  const GeometryLabels labels =
      ComputeGeometryLabels(g, test::Pinhole(100, 100, 100), test::LookingNorth({0, 0, 0.25}), o);
  // Wall 6 m wide at 15 m: columns |u - 49.5| < 100 * 2.9 / 15 are building up to 5.5 m high.
  for (int v = 20; v <= 49; ++v) {
    for (int u = 35; u <= 64; ++u) EXPECT_EQ(labels.At(u, v), GeometryLabel::kBuilding) << u << "," << v;
  }
}

TEST(PointDiscs, DiscsSmallerThanHalfTheStepLeaveTheClosedFormGap) {
  PointDiscOptions d;
  d.radius_factor = 0.4;  // r = 0.4 x 1.207 s = 0.483 s < s / 2: discs do not touch
  const double r = 0.4 * (4.0 + 4.0 * kSqrt2) / 8.0 * kS;
  const double uncovered = 1.0 - std::numbers::pi * r * r / (kS * kS);  // 0.267
  const SegmentGeometry g = Lidar(test::WallGrid(-3, 3, 0, 6, 15, kS), d);
  EXPECT_NEAR(MissShare(g, -2.5, 2.5, 0.5, 5.5, 40000, 2), uncovered, 0.01);
}

TEST(PointDiscs, ASparseCrownTransmitsLikeBeerLambert) {
  const double radius = 2.0;
  const int n = 300;
  const PointCloud crown = test::Crown({0, 15, 5}, radius, n, 7);
  const PointDiscs discs = MakePointDiscs(crown);
  for (std::size_t i = 0; i < crown.size(); ++i) {
    EXPECT_EQ(discs.classes[i], GeometryClass::kVegetation);
    EXPECT_LE(discs.radius_m[i], 0.15f + 1e-6f);
  }
  std::vector<float> sorted = discs.radius_m;
  std::sort(sorted.begin(), sorted.end());
  const double r = sorted[sorted.size() / 2];
  EXPECT_NEAR(r, 0.15, 1e-6);  // leaf-sized: spacing x 0.85 is larger here
  // Discs facing the ray, density rho: transmission exp(-rho pi r^2 L) along a chord L; its
  // mean over the ball's projected disc is 2 (1 - (1 + K R) e^(-K R)) / (K R)^2, K = 2 rho pi r^2.
  const double rho = n / (4.0 / 3.0 * std::numbers::pi * radius * radius * radius);
  const double k = 2.0 * rho * std::numbers::pi * r * r;
  const double kr = k * radius;
  const double expected = 2.0 * (1.0 - (1.0 + kr) * std::exp(-kr)) / (kr * kr);  // 0.22
  // Parallel rays through the disc of the ball's projection.
  const SegmentGeometry g = Lidar(crown);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-radius, radius);
  std::vector<Ray> rays;
  while (rays.size() < 20000) {
    const double x = u(rng), z = u(rng);
    if (x * x + z * z > radius * radius) continue;
    Ray ray;
    ray.origin_enu = Eigen::Vector3d(x, 0, 5 + z);
    ray.direction = Eigen::Vector3f::UnitY();
    rays.push_back(ray);
  }
  std::vector<Hit> hits(rays.size());
  RayCaster(g.scene).Intersect(rays, hits);
  const double through =
      static_cast<double>(std::count_if(hits.begin(), hits.end(), [](const Hit& h) { return !h.hit(); })) /
      rays.size();
  EXPECT_NEAR(through, expected, 0.06);
  // Through a camera: fractional coverage per pixel, foliage where sky shows through.
  GeometryLabelOptions o;
  o.rays_per_pixel = 9;
  o.margin_deg = 0;
  o.lidar_margin_m = 0;
  o.close_lidar_holes = false;
  const GeometryLabels labels =
      ComputeGeometryLabels(g, test::Pinhole(200, 200, 400), test::LookingNorth({0, 0, 5}), o);
  std::size_t fractional = 0, foliage = 0;
  for (std::size_t i = 0; i < labels.labels.size(); ++i) {
    const float c = labels.sky_coverage[i];
    if (c > 0.0f && c < 1.0f) ++fractional;
    if (labels.labels[i] == static_cast<std::uint8_t>(GeometryLabel::kFoliage)) {
      ++foliage;
      EXPECT_GE(c, o.foliage_min_sky);
    }
  }
  EXPECT_GT(fractional, 300u);
  EXPECT_GT(foliage, 200u);
  EXPECT_GT(labels.counts[static_cast<int>(GeometryLabel::kVegetation)], 200u);
}

TEST(PointDiscs, VegetationFromTheShapeWhereClassesAreAbsent) {
  const PointDiscs crown = MakePointDiscs(test::Crown({0, 15, 5}, 2.0, 2000, 9, /*classes=*/false));
  EXPECT_GT(crown.vegetation_from_shape, 1800u);
  PointCloud wall = test::WallGrid(-3, 3, 0, 6, 15, kS);
  wall.las_class.clear();
  const PointDiscs plane = MakePointDiscs(wall);
  EXPECT_EQ(plane.vegetation_from_shape, 0u);
  // With classes present and used, the class wins over the shape.
  PointCloud mixed = test::Crown({0, 15, 5}, 2.0, 500, 11, false);
  mixed.las_class.assign(mixed.size(), 6);
  const PointDiscs as_building = MakePointDiscs(mixed);
  EXPECT_EQ(as_building.vegetation_from_shape, 0u);
  for (auto c : as_building.classes) EXPECT_EQ(c, GeometryClass::kBuilding);
}

TEST(PointDiscs, BadInputIsRefused) {
  PointCloud c = test::WallGrid(0, 1, 0, 1, 5, 0.1);
  c.xyz[7].y() = std::nan("");
  try {
    MakePointDiscs(c, {}, "scan.las");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scan.las"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("7"), std::string::npos);
  }
  c.xyz[7].y() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(MakePointDiscs(c), InputError);
  EXPECT_EQ(MakePointDiscs(PointCloud{}).size(), 0u);
  PointDiscOptions bad;
  bad.radius_factor = 0;
  EXPECT_THROW(MakePointDiscs(test::WallGrid(0, 1, 0, 1, 5, 0.1), bad), InputError);
  bad = {};
  bad.max_radius_m = 0.001;
  EXPECT_THROW(bad.Check(), InputError);
  // Two points: spacing from the one neighbour, facing discs.
  PointCloud two;
  two.xyz = {{0, 0, 0}, {0.2, 0, 0}};
  const PointDiscs d = MakePointDiscs(two);
  EXPECT_EQ(d.facing_centres_enu.size(), 2u);
}

}  // namespace
}  // namespace skydome
