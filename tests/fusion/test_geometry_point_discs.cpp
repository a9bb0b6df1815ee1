// Points as discs against closed forms: the radius on a square grid, gaps when discs are too
// small (uncovered share 1 - pi r^2 / s^2), a crown's transmission (Beer-Lambert over a ball),
// vegetation from the shape where classes are absent, thin structures as wide as they are.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "fusion/geometry_test_scenes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/lidar/point_discs.hpp"
#include "skydome/lidar/point_thinning.hpp"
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
  EXPECT_EQ(plane.thin_points, 0u);  // every point a thin candidate without classes; a plane is no line
  // With classes present and used, the class wins over the shape.
  PointCloud mixed = test::Crown({0, 15, 5}, 2.0, 500, 11, false);
  mixed.las_class.assign(mixed.size(), 6);
  const PointDiscs as_building = MakePointDiscs(mixed);
  EXPECT_EQ(as_building.vegetation_from_shape, 0u);
  for (auto c : as_building.classes) EXPECT_EQ(c, GeometryClass::kBuilding);
}

// A sparse scan of a vertical post of radius a (a lamp post): rings every `dz` up the axis, one
// point per ring, the angle turning by 2 pi / 8 from ring to ring. Any 16 consecutive points make
// two whole turns, so their spread across the axis is exactly a^2 / 2 in every direction.
PointCloud SparsePost(double a, double dz, double x, double y, double z0, double z1, std::uint8_t las_code = 1) {
  PointCloud c;
  for (int j = 0; z0 + j * dz <= z1 + 1e-9; ++j) {
    const double t = 2.0 * std::numbers::pi * (j % 8) / 8.0;
    c.xyz.emplace_back(x + a * std::cos(t), y + a * std::sin(t), z0 + j * dz);
    c.las_class.push_back(las_code);
  }
  return c;
}

TEST(PointDiscs, ASparsePostGetsDiscsAsWideAsThePost) {
  const double a = 0.09, dz = 0.35;  // the synthetic lamp post; rings 0.35 m apart
  const PointCloud post = SparsePost(a, dz, 0, 10, 0, 7);
  const PointDiscs discs = MakePointDiscs(post);
  std::size_t interior = 0;
  for (std::size_t i = 0; i < post.size(); ++i) {
    if (post.xyz[i].z() < 3.0 || post.xyz[i].z() > 4.5) continue;  // 16 consecutive neighbours
    ++interior;
    EXPECT_EQ(discs.thin[i], 1u) << i;
    // sqrt 2 x the spread across, sqrt(a^2 / 2): the post's own radius.
    EXPECT_NEAR(discs.radius_m[i], a, 1e-4) << i;
  }
  EXPECT_GE(interior, 4u);
  EXPECT_EQ(discs.thin_points, post.size());
  EXPECT_GT(discs.thin_discs, post.size());
  // Without the rule the same points make discs of the spacing's radius, the 0.6 m ceiling here
  // (8 nearest on a line: mean 2.5 dz, x 0.85 = 0.74 m): 13 times the post.
  PointDiscOptions off;
  off.thin_structures = false;
  const PointDiscs blobs = MakePointDiscs(post, off);
  for (std::size_t i = 0; i < post.size(); ++i) {
    if (post.xyz[i].z() >= 3.0 && post.xyz[i].z() <= 4.5) EXPECT_NEAR(blobs.radius_m[i], 0.6, 1e-6);
  }
  EXPECT_EQ(blobs.thin_points, 0u);
  // Classed as a building, the same line is a wall's scan line: no chain.
  const PointDiscs wall_line = MakePointDiscs(SparsePost(a, dz, 0, 10, 0, 7, 6));
  EXPECT_EQ(wall_line.thin_points, 0u);
}

TEST(PointDiscs, RaysPastASparsePostHitOnlyWithinItsRadius) {
  const double a = 0.09;
  const SegmentGeometry g = Lidar(SparsePost(a, 0.35, 0, 10, 0, 7));
  // Horizontal rays north at offset b from the axis, heights between the rings: a chain of discs
  // of radius r = a, one every r at most, blocks every ray within r sqrt(3) / 2 and none beyond r.
  std::vector<Ray> rays;
  std::vector<double> offsets;
  for (int i = 0; i <= 400; ++i) {
    const double b = -0.3 + 0.6 * i / 400.0;
    for (int k = 0; k < 25; ++k) {
      Ray r;
      r.origin_enu = Eigen::Vector3d(b, 0, 2.0 + 3.0 * k / 25.0 + 0.0137);
      r.direction = Eigen::Vector3f::UnitY();
      rays.push_back(r);
      offsets.push_back(b);
    }
  }
  std::vector<Hit> hits(rays.size());
  RayCaster(g.scene).Intersect(rays, hits);
  std::size_t hit = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const double b = std::abs(offsets[i]);
    // Less the chains' wander (here the ring angle and the height correlate over 16 neighbours,
    // which tilts the fitted line and moves the chains up to 11 mm off the axis).
    if (b < a * std::sqrt(3.0) / 2.0 - 0.015) EXPECT_TRUE(hits[i].hit()) << offsets[i];
    if (b > a + 0.012) EXPECT_FALSE(hits[i].hit()) << offsets[i];
    hit += hits[i].hit() ? 1 : 0;
  }
  // The blocked share of the 0.6 m window lies between the two bounds: sqrt 3 a / 0.6 and 2 a / 0.6.
  const double share = static_cast<double>(hit) / rays.size();
  EXPECT_GE(share, std::sqrt(3.0) * a / 0.6 - 0.01);
  EXPECT_LE(share, 2.0 * a / 0.6 + 0.01);
}

TEST(PointDiscs, ACameraSeesASparsePostAsWideAsItIs) {
  const double a = 0.09, d = 10.0, f = 400.0;
  const SegmentGeometry g = Lidar(SparsePost(a, 0.35, 0, d, 0, 7));
  GeometryLabelOptions o;
  o.rays_per_pixel = 1;
  o.margin_deg = 0;
  o.lidar_margin_m = 0;
  const GeometryLabels labels = ComputeGeometryLabels(g, test::Pinhole(101, 400, f), test::LookingNorth({0, 0, 1}), o);
  // Rows seeing the post between 2 and 5 m up (1 to 4 m above the camera): its image is
  // 2 a f / d = 7.2 px wide (the chain blocks between sqrt 3 a and 2 a of it; a pixel is solid
  // when its centre ray is blocked). Without the rule: 2 x 0.6 m, 48 px.
  const double cy = 199.5;
  for (int v = static_cast<int>(cy - 4.0 / d * f); v <= static_cast<int>(cy - 1.0 / d * f); ++v) {
    int solid = 0;
    for (int u = 0; u < 101; ++u) solid += IsSolid(labels.At(u, v)) ? 1 : 0;
    EXPECT_GE(solid, std::floor(std::sqrt(3.0) * a * f / d)) << v;
    EXPECT_LE(solid, std::ceil(2.0 * a * f / d)) << v;
  }
}

TEST(PointDiscs, AThinWireGetsTheFloorRadius) {
  // A 3 cm cable (a = 1.5 cm) scanned every 0.3 m across a street: thinner than the disc floor.
  PointCloud wire;
  for (int j = 0; j <= 40; ++j) {
    const double t = 2.0 * std::numbers::pi * (j % 8) / 8.0;
    wire.xyz.emplace_back(-6.0 + 0.3 * j, 12.0 + 0.015 * std::cos(t), 8.0 + 0.015 * std::sin(t));
    wire.las_class.push_back(1);
  }
  const PointDiscs discs = MakePointDiscs(wire);
  for (std::size_t i = 10; i <= 30; ++i) {
    EXPECT_EQ(discs.thin[i], 1u);
    EXPECT_NEAR(discs.radius_m[i], 0.02, 1e-6);  // min_radius_m, above a = 0.015
  }
}


// A cloud without distance ties (random points on a noisy wall and in a crown), so that every
// point's neighbours are one set in one order however the search visits them.
PointCloud TieFreeCloud() {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.003);
  PointCloud c;
  for (int i = 0; i < 6000; ++i) {
    c.xyz.emplace_back(-3 + 6 * u(rng), 15 + noise(rng), 6 * u(rng));
    c.las_class.push_back(6);
  }
  const PointCloud crown = test::Crown({0, 12, 4}, 1.5, 1500, 23, /*classes=*/false);
  c.xyz.insert(c.xyz.end(), crown.xyz.begin(), crown.xyz.end());
  c.las_class.clear();  // the shape decides: the features are exercised too
  return c;
}

template <class T>
void ExpectPermuted(const std::vector<T>& a, const std::vector<T>& b, const std::vector<std::size_t>& perm,
                    const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  std::size_t differ = 0;
  for (std::size_t r = 0; r < perm.size(); ++r) differ += !(b[r] == a[perm[r]]);
  EXPECT_EQ(differ, 0u) << what;
}

TEST(PointDiscs, SpacingIsTheMeanDistanceToTheEightNearestByBruteForce) {
  const PointCloud c = TieFreeCloud();
  const PointDiscs d = MakePointDiscs(c);
  // Every 37th point against all others, in double.
  for (std::size_t i = 0; i < c.size(); i += 37) {
    std::vector<double> dist;
    for (std::size_t j = 0; j < c.size(); ++j) {
      if (j != i) dist.push_back((c.xyz[j] - c.xyz[i]).norm());
    }
    std::partial_sort(dist.begin(), dist.begin() + 8, dist.end());
    double mean = 0;
    for (int k = 0; k < 8; ++k) mean += dist[k] / 8;
    EXPECT_NEAR(d.spacing_m[i], mean, 2e-6 + 1e-5 * mean) << i;
  }
}

TEST(PointDiscs, TheSameDiscsWhateverTheThreadsAndTheInputOrder) {
  const PointCloud c = TieFreeCloud();
  PointDiscs one, two;
  tbb::task_arena(1).execute([&] { one = MakePointDiscs(c); });
  tbb::task_arena(2).execute([&] { two = MakePointDiscs(c); });
  std::vector<std::size_t> identity(c.size());
  for (std::size_t i = 0; i < identity.size(); ++i) identity[i] = i;
  ExpectPermuted(one.spacing_m, two.spacing_m, identity, "spacing, 1 and 2 threads");
  ExpectPermuted(one.curvature, two.curvature, identity, "curvature, 1 and 2 threads");
  EXPECT_EQ(one.oriented_normals, two.oriented_normals);
  EXPECT_EQ(one.facing_centres_enu, two.facing_centres_enu);
  // Shuffled and sorted (by x) input: each point's disc is the one it had in cloud order.
  std::vector<std::size_t> shuffled = identity, by_x = identity;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(5));
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) { return c.xyz[a].x() < c.xyz[b].x(); });
  for (const auto* perm : {&shuffled, &by_x}) {
    PointCloud p;
    for (std::size_t i : *perm) p.xyz.push_back(c.xyz[i]);
    const PointDiscs d = MakePointDiscs(p);
    ExpectPermuted(one.spacing_m, d.spacing_m, *perm, "spacing");
    ExpectPermuted(one.radius_m, d.radius_m, *perm, "radius");
    ExpectPermuted(one.curvature, d.curvature, *perm, "curvature");
    ExpectPermuted(one.classes, d.classes, *perm, "class");
    EXPECT_EQ(one.oriented_centres_enu.size(), d.oriented_centres_enu.size());
    EXPECT_EQ(one.vegetation_from_shape, d.vegetation_from_shape);
  }
}

TEST(PointDiscs, AThinnedPlaneGetsTheSpacingAndRadiusOfTheVoxel) {
  // A 2 cm grid on a 6 x 6 m wall thinned to 10 cm voxels keeps the point nearest each voxel's
  // centre: a 10 cm grid again, so spacing (4 + 4 sqrt 2) / 8 x 0.1 m and radius 0.85 x that.
  const PointCloud fine = test::WallGrid(-2.995, 2.995, 0.005, 5.995, 15.005, 0.02);
  SegmentGeometryOptions o;
  o.sources = GeometrySources::kLidar;
  o.lidar_voxel_m = 0.1;
  const SegmentGeometry g = MakeSegmentGeometry({}, {fine}, o);
  EXPECT_EQ(g.points_read, 300u * 300u);
  EXPECT_EQ(g.points, 60u * 60u);
  const double spacing = (4.0 + 4.0 * kSqrt2) / 8.0 * 0.1;
  EXPECT_NEAR(g.median_spacing_m, spacing, 1e-5);
  EXPECT_GT(g.discs_oriented, g.points * 9 / 10);
  // The thinned wall still stops every ray (discs of 1.03 x the 10 cm step).
  EXPECT_EQ(MissShare(g, -2.5, 2.5, 0.5, 5.5, 20000, 4), 0.0);
  // The radius: the discs of the thinned cloud directly.
  const PointDiscs d = MakePointDiscs(ThinToVoxels(fine, 0.1));
  std::vector<float> r = d.radius_m;
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  EXPECT_NEAR(r[r.size() / 2], 0.85 * spacing, 1e-5);
  o.lidar_voxel_m = -1;
  EXPECT_THROW(MakeSegmentGeometry({}, {fine}, o), InputError);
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
  bad = {};
  bad.thin_radius_factor = std::nan("");
  EXPECT_THROW(bad.Check(), InputError);
  bad = {};
  bad.thin_max_spread = -0.1;
  EXPECT_THROW(bad.Check(), InputError);
  // Two points: spacing from the one neighbour, facing discs.
  PointCloud two;
  two.xyz = {{0, 0, 0}, {0.2, 0, 0}};
  const PointDiscs d = MakePointDiscs(two);
  EXPECT_EQ(d.facing_centres_enu.size(), 2u);
}

}  // namespace
}  // namespace skydome
