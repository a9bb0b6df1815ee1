// Thinning to one point per voxel against closed forms: a plane of points on a known grid thinned
// to a known voxel keeps a known count, on a known grid (whose spacing and disc radius then follow
// in tests/fusion/test_geometry_point_discs.cpp); ties, duplicates, empty and degenerate clouds,
// and the bad values.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <tuple>

#include "skydome/core/error.hpp"
#include "skydome/lidar/point_thinning.hpp"

namespace skydome {
namespace {

// A horizontal plane: nx x ny points of step `step`, the first at (x0, y0), at height z, each with
// its own class (index % 7) and intensity (index), so that what is kept can be traced.
PointCloud PlaneGrid(int nx, int ny, double step, double x0, double y0, double z) {
  PointCloud c;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      c.xyz.emplace_back(x0 + i * step, y0 + j * step, z);
      c.las_class.push_back(static_cast<std::uint8_t>(c.xyz.size() % 7));
      c.intensity.push_back(static_cast<std::uint16_t>(c.xyz.size() - 1));
    }
  }
  return c;
}

std::string MessageOf(const PointCloud& c, double voxel_m) {
  try {
    ThinToVoxels(c, voxel_m, "scan.las");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ThinToVoxels, APlaneGridKeepsOnePointPerVoxelOnTheCoarserGrid) {
  // Step 2 cm from 0.005 m: 5 x 5 points per 10 cm voxel, none on a voxel face. The points at
  // 0.005, 0.025, 0.045, 0.065, 0.085 within a voxel: 0.045 is the nearest to the centre 0.05.
  const PointCloud plane = PlaneGrid(100, 50, 0.02, 0.005, 0.005, 0.001);
  const PointCloud thin = ThinToVoxels(plane, 0.1);
  ASSERT_EQ(thin.size(), 20u * 10u);
  std::set<std::pair<long, long>> cells;
  for (std::size_t r = 0; r < thin.size(); ++r) {
    const Eigen::Vector3d& p = thin.xyz[r];
    const double fx = p.x() / 0.1 - std::floor(p.x() / 0.1), fy = p.y() / 0.1 - std::floor(p.y() / 0.1);
    EXPECT_NEAR(fx, 0.45, 1e-9) << r;
    EXPECT_NEAR(fy, 0.45, 1e-9) << r;
    EXPECT_EQ(p.z(), 0.001);
    cells.insert({std::lround(std::floor(p.x() / 0.1)), std::lround(std::floor(p.y() / 0.1))});
    // The attributes are the kept point's own, and the points keep the cloud's order.
    const std::uint16_t index = thin.intensity[r];
    EXPECT_EQ(plane.xyz[index], p);
    EXPECT_EQ(thin.las_class[r], plane.las_class[index]);
    if (r > 0) EXPECT_GT(index, thin.intensity[r - 1]);
  }
  EXPECT_EQ(cells.size(), 200u);
  EXPECT_TRUE(thin.normals.empty());  // absent stays absent
  // A voxel the size of the step keeps every point.
  EXPECT_EQ(ThinToVoxels(plane, 0.02).size(), plane.size());
}

TEST(ThinToVoxels, VoxelsAreAlignedToTheFrameNotToTheCloud) {
  // The same grid from 0.055 m: it ends at 2.035 m and 1.035 m, so 21 x 11 voxels are hit (the
  // voxels start at multiples of 0.1 m, not at the cloud's first point).
  const PointCloud plane = PlaneGrid(100, 50, 0.02, 0.055, 0.055, -3.0);
  EXPECT_EQ(ThinToVoxels(plane, 0.1).size(), 21u * 11u);
}

TEST(ThinToVoxels, TiesAndDuplicatesKeepTheLowerIndex) {
  PointCloud c;
  // Two points at the same distance (exactly, in binary) from the centre (0.25, 0.25, 0.25) of
  // voxel (0, 0, 0) of 0.5 m.
  c.xyz = {{0.375, 0.25, 0.25}, {0.125, 0.25, 0.25}, {0.125, 0.25, 0.25}};
  c.intensity = {0, 1, 2};
  PointCloud thin = ThinToVoxels(c, 0.5);
  ASSERT_EQ(thin.size(), 1u);
  EXPECT_EQ(thin.intensity[0], 0);
  // Duplicates of one point: one is kept, the first.
  c.xyz = {{5, 5, 5}, {5, 5, 5}, {5, 5, 5}};
  thin = ThinToVoxels(c, 0.5);
  ASSERT_EQ(thin.size(), 1u);
  EXPECT_EQ(thin.intensity[0], 0);
}

TEST(ThinToVoxels, EmptyAndDegenerateClouds) {
  EXPECT_EQ(ThinToVoxels(PointCloud{}, 0.1).size(), 0u);
  PointCloud one;
  one.xyz = {{-1e5, 2e5, -7.5}};  // negative and far coordinates: floor, not truncation
  EXPECT_EQ(ThinToVoxels(one, 0.05).xyz, one.xyz);
  // 0 keeps the cloud as it is, attributes and all.
  const PointCloud plane = PlaneGrid(10, 10, 0.02, 0, 0, 0);
  const PointCloud same = ThinToVoxels(plane, 0);
  EXPECT_EQ(same.xyz, plane.xyz);
  EXPECT_EQ(same.las_class, plane.las_class);
  // A line of points along x (degenerate in y and z): one per voxel along it, 1 m / 0.25 m = 4.
  PointCloud line;
  for (int i = 0; i < 100; ++i) line.xyz.emplace_back(0.005 + 0.01 * i, 0.1, 0.1);
  EXPECT_EQ(ThinToVoxels(line, 0.25).size(), 4u);
}

TEST(ThinToVoxels, BadValuesAreRefusedNamingTheSource) {
  const PointCloud plane = PlaneGrid(10, 10, 0.02, 0, 0, 0);
  for (double bad : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const std::string m = MessageOf(plane, bad);
    EXPECT_NE(m.find("scan.las"), std::string::npos) << bad << ": " << m;
    EXPECT_NE(m.find("outside 0..1"), std::string::npos) << bad << ": " << m;
  }
  EXPECT_EQ(MessageOf(plane, kMaxThinVoxelM), "");
  PointCloud nan = plane;
  nan.xyz[3].z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(MessageOf(nan, 0.1).find("point 3"), std::string::npos);
  // 30 km at 1 cm: 3 million voxels along x, more than 2^21.
  PointCloud far;
  far.xyz = {{0, 0, 0}, {30000, 0, 0}};
  EXPECT_NE(MessageOf(far, 0.01).find("2^21"), std::string::npos);
  EXPECT_EQ(ThinToVoxels(far, 0.1).size(), 2u);
}

// The rule itself, one point at a time: per voxel (floor of x / v per axis) the lowest squared
// distance to the voxel's centre, the first such point on a tie; kept indices ascending.
std::vector<std::size_t> ThinByDefinition(const PointCloud& c, double v) {
  std::map<std::tuple<double, double, double>, std::pair<double, std::size_t>> best;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector3d cell = (c.xyz[i] / v).array().floor().matrix();
    const double d2 = (c.xyz[i] - (cell.array() + 0.5).matrix() * v).squaredNorm();
    const auto key = std::make_tuple(cell.x(), cell.y(), cell.z());
    const auto it = best.find(key);
    if (it == best.end() || d2 < it->second.first) best[key] = {d2, i};
  }
  std::vector<std::size_t> kept;
  for (const auto& [key, value] : best) kept.push_back(value.second);
  std::sort(kept.begin(), kept.end());
  return kept;
}

TEST(ThinToVoxels, ABigCloudKeepsWhatTheRuleKeepsWhateverTheThreads) {
  // 200 000 random points in a 4 x 4 x 2 m box, 1/8 m voxels (16 384 of them, ~12 points each,
  // over every bucket of the grouping), and on purpose: exact duplicates of earlier points and
  // pairs mirrored about a voxel centre (1/8 m and 1/32 m are exact in binary), both ties that
  // keep the lower index. The index rides in gps_time_s.
  constexpr double kVoxel = 0.125;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  PointCloud c;
  for (int i = 0; i < 200000; ++i) c.xyz.emplace_back(u(rng), u(rng), 0.5 * u(rng));
  for (int i = 0; i < 3000; ++i) c.xyz.push_back(c.xyz[static_cast<std::size_t>(i * 61)]);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d centre = ((Eigen::Vector3d(u(rng), u(rng), 0.5 * u(rng)) / kVoxel).array().floor() + 0.5).matrix() * kVoxel;
    c.xyz.push_back(centre + Eigen::Vector3d(1.0 / 32, 0, 0));
    c.xyz.push_back(centre - Eigen::Vector3d(1.0 / 32, 0, 0));
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    c.gps_time_s.push_back(static_cast<double>(i));
    c.las_class.push_back(static_cast<std::uint8_t>(i % 23));
  }
  const std::vector<std::size_t> want = ThinByDefinition(c, kVoxel);
  ASSERT_GT(want.size(), 10000u);
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    tbb::task_arena arena(threads);
    PointCloud thin;
    arena.execute([&] { thin = ThinToVoxels(c, kVoxel); });
    ASSERT_EQ(thin.size(), want.size());
    for (std::size_t r = 0; r < want.size(); ++r) {
      ASSERT_EQ(thin.gps_time_s[r], static_cast<double>(want[r])) << r;
      ASSERT_EQ(thin.xyz[r], c.xyz[want[r]]) << r;
      ASSERT_EQ(thin.las_class[r], c.las_class[want[r]]) << r;
    }
  }
}

TEST(ThinToVoxels, TheFirstNonFiniteCoordinateIsNamed) {
  PointCloud c = PlaneGrid(500, 400, 0.01, 0, 0, 0);  // 200 000 points: many blocks
  c.xyz[150000].x() = std::numeric_limits<double>::infinity();
  c.xyz[70001].y() = std::numeric_limits<double>::quiet_NaN();
  c.xyz[199999].z() = -std::numeric_limits<double>::infinity();
  for (int threads : {1, 2}) {
    tbb::task_arena arena(threads);
    std::string m;
    arena.execute([&] { m = MessageOf(c, 0.1); });
    EXPECT_NE(m.find("non-finite coordinate at point 70001"), std::string::npos) << threads << ": " << m;
  }
}

}  // namespace
}  // namespace skydome
