// Thinning to one point per voxel against closed forms: a plane of points on a known grid thinned
// to a known voxel keeps a known count, on a known grid (whose spacing and disc radius then follow
// in tests/fusion/test_geometry_point_discs.cpp); ties, duplicates, empty and degenerate clouds,
// and the bad values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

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

}  // namespace
}  // namespace skydome
