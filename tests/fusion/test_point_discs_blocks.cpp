// MakePointDiscs classifies the points in fixed blocks in parallel and joins the blocks' disc
// lists in block order, and fits the thin-structure lines of the candidates only, during the
// main tree's build (issue 7, docs/performance.md, "The geometry load, session 9"). Against the
// contract of lidar/point_discs.hpp: the lists hold the reached points in cloud order, each
// reached point in exactly one of them (oriented, facing, or a thin chain), the unreached in none;
// a cable among the clutter becomes a chain; and every output is the same bytes whatever the
// threads, with LAS classes and without.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include "skydome/lidar/point_discs.hpp"

namespace skydome {
namespace {

// A street of ~150 000 points (over four classification blocks): ground (2) and a facade (6)
// on 5 cm grids, a crown (5), clutter (1) and a 40 m cable (14) at 6 m, 2 cm between points.
PointCloud Street() {
  PointCloud c;
  auto add = [&](const Eigen::Vector3d& p, std::uint8_t code) {
    c.xyz.push_back(p);
    c.las_class.push_back(code);
  };
  for (int i = 0; i < 400; ++i) {
    for (int j = 0; j < 200; ++j) add({-10 + 0.05 * i, -5 + 0.05 * j, 0.0}, 2);
  }
  for (int i = 0; i < 400; ++i) {
    for (int k = 0; k < 150; ++k) add({-10 + 0.05 * i, 5.0, 0.05 * k}, 6);
  }
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < 8000; ++i) add(Eigen::Vector3d(3, -2, 5) + 1.5 * Eigen::Vector3d(g(rng), g(rng), g(rng)), 5);
  std::uniform_real_distribution<double> u(-8.0, 8.0);
  for (int i = 0; i < 2000; ++i) add({u(rng), 0.2 * u(rng), 0.1 + std::abs(0.2 * u(rng))}, 1);
  for (int i = 0; i < 2000; ++i) add({-20 + 0.02 * i, 1.0, 6.0}, 14);
  return c;
}

template <class T>
bool SameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void ExpectSame(const PointDiscs& a, const PointDiscs& b) {
  EXPECT_TRUE(SameBytes(a.oriented_centres_enu, b.oriented_centres_enu));
  EXPECT_TRUE(SameBytes(a.oriented_radii_m, b.oriented_radii_m));
  EXPECT_TRUE(SameBytes(a.oriented_normals, b.oriented_normals));
  EXPECT_TRUE(SameBytes(a.oriented_classes, b.oriented_classes));
  EXPECT_TRUE(SameBytes(a.facing_centres_enu, b.facing_centres_enu));
  EXPECT_TRUE(SameBytes(a.facing_radii_m, b.facing_radii_m));
  EXPECT_TRUE(SameBytes(a.facing_classes, b.facing_classes));
  EXPECT_TRUE(SameBytes(a.thin_centres_enu, b.thin_centres_enu));
  EXPECT_TRUE(SameBytes(a.thin_radii_m, b.thin_radii_m));
  EXPECT_TRUE(SameBytes(a.thin_classes, b.thin_classes));
  EXPECT_TRUE(SameBytes(a.spacing_m, b.spacing_m));
  EXPECT_TRUE(SameBytes(a.radius_m, b.radius_m));
  EXPECT_TRUE(SameBytes(a.curvature, b.curvature));
  EXPECT_TRUE(SameBytes(a.classes, b.classes));
  EXPECT_TRUE(SameBytes(a.thin, b.thin));
  EXPECT_EQ(a.vegetation_from_shape, b.vegetation_from_shape);
  EXPECT_EQ(a.thin_points, b.thin_points);
  EXPECT_EQ(a.thin_discs, b.thin_discs);
  EXPECT_EQ(a.unreached_points, b.unreached_points);
  EXPECT_EQ(a.median_spacing_m, b.median_spacing_m);
}

/// Walks the cloud in order and each list along with it: every reached point that is not thin
/// is the next entry of the oriented or the facing list, with its own radius and class.
void ExpectListsInCloudOrder(const PointCloud& c, const PointDiscs& d, const std::vector<bool>& reached) {
  std::size_t o = 0, f = 0, thin = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!reached[i]) continue;
    if (d.thin[i]) {
      ++thin;
      continue;
    }
    if (o < d.oriented_centres_enu.size() && d.oriented_centres_enu[o] == c.xyz[i]) {
      EXPECT_EQ(d.oriented_radii_m[o], d.radius_m[i]) << i;
      EXPECT_EQ(d.oriented_classes[o], d.classes[i]) << i;
      ++o;
    } else {
      ASSERT_LT(f, d.facing_centres_enu.size()) << i;
      ASSERT_EQ(d.facing_centres_enu[f], c.xyz[i]) << "point " << i << " is in no list at its place";
      EXPECT_EQ(d.facing_radii_m[f], d.radius_m[i]) << i;
      EXPECT_EQ(d.facing_classes[f], d.classes[i]) << i;
      ++f;
    }
  }
  EXPECT_EQ(o, d.oriented_centres_enu.size());
  EXPECT_EQ(f, d.facing_centres_enu.size());
  EXPECT_EQ(thin, d.thin_points);
}

TEST(PointDiscBlocks, ListsInCloudOrderAndTheSameBytesWhateverTheThreads) {
  const PointCloud street = Street();
  ASSERT_GT(street.size(), 4u * 32768u);
  // Level rays from 2.5 m: the ground and the facade's rows below 1.85 m are out of reach.
  CastRays cast;
  cast.origins_enu = {{0, 0, 2.5}, {6, 0, 2.5}};
  cast.min_elevation_rad = 0.0;
  PointDiscs one;
  tbb::task_arena(1).execute([&] { one = MakePointDiscs(street, {}, "street", &cast); });
  std::vector<bool> reached(street.size());
  std::size_t unreached = 0;
  for (std::size_t i = 0; i < street.size(); ++i) {
    reached[i] = cast.CanReach(street.xyz[i], PointDiscOptions{}.max_radius_m) || street.las_class[i] == 1 ||
                 street.las_class[i] == 14;  // thin candidates always count as reached
    unreached += reached[i] ? 0 : 1;
  }
  EXPECT_EQ(one.unreached_points, unreached);
  EXPECT_GT(unreached, 80000u);
  ExpectListsInCloudOrder(street, one, reached);
  // The cable is a chain (each of its points a thin one), the facade and the ground are not.
  std::size_t cable = 0;
  for (std::size_t i = 0; i < street.size(); ++i) {
    if (street.las_class[i] == 14) cable += one.thin[i];
    if (street.las_class[i] == 2 || street.las_class[i] == 6) EXPECT_EQ(one.thin[i], 0) << i;
  }
  EXPECT_GT(cable, 1900u);
  EXPECT_GE(one.thin_discs, 2 * one.thin_points);
  for (int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    PointDiscs other;
    tbb::task_arena(threads).execute([&] { other = MakePointDiscs(street, {}, "street", &cast); });
    ExpectSame(one, other);
  }
}

TEST(PointDiscBlocks, WithoutClassesEveryPointsLineIsItsOwnWhateverTheThreads) {
  PointCloud street = Street();
  street.las_class.clear();
  PointDiscs one, two;
  tbb::task_arena(1).execute([&] { one = MakePointDiscs(street); });
  tbb::task_arena(2).execute([&] { two = MakePointDiscs(street); });
  ExpectSame(one, two);
  ExpectListsInCloudOrder(street, one, std::vector<bool>(street.size(), true));
  EXPECT_GT(one.vegetation_from_shape, 1000u);  // the crown, by its shape
  EXPECT_GT(one.thin_points, 1000u);            // the cable, a line among all points
}

}  // namespace
}  // namespace skydome
