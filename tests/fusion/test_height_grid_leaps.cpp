// The wall grid's empty-space index against brute force: the chessboard distance of every cell to
// the nearest filled one, and the radius around a point within which MaxZAt sees only empty cells
// (or the outside), checked on points scattered within it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include "skydome/fusion/geometry_scene.hpp"

namespace skydome {
namespace {

LidarHeightGrid RandomGrid(int nx, int ny, double fill, unsigned seed) {
  LidarHeightGrid g;
  g.cell_m = 1.0;
  g.min_xy = Eigen::Vector2d(-12.25, 3.5);
  g.nx = nx;
  g.ny = ny;
  g.max_z.assign(static_cast<std::size_t>(nx) * ny, -std::numeric_limits<float>::infinity());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (float& z : g.max_z) {
    if (u(rng) < fill) z = static_cast<float>(10.0 * u(rng));
  }
  return g;
}

int BruteReach(const LidarHeightGrid& g, int x, int y) {
  int best = std::numeric_limits<std::uint16_t>::max();
  for (int qy = 0; qy < g.ny; ++qy) {
    for (int qx = 0; qx < g.nx; ++qx) {
      if (std::isfinite(g.max_z[static_cast<std::size_t>(qy) * g.nx + qx])) {
        best = std::min(best, std::max(std::abs(qx - x), std::abs(qy - y)));
      }
    }
  }
  return best;
}

TEST(HeightGridLeaps, EmptyReachIsTheChessboardDistanceToTheNearestFilledCell) {
  for (const double fill : {0.0, 0.002, 0.02, 0.3}) {
    LidarHeightGrid g = RandomGrid(37, 23, fill, 7);
    g.IndexEmptyCells();
    ASSERT_EQ(g.empty_reach_cells.size(), g.max_z.size());
    for (int y = 0; y < g.ny; ++y) {
      for (int x = 0; x < g.nx; ++x) {
        EXPECT_EQ(g.empty_reach_cells[static_cast<std::size_t>(y) * g.nx + x], BruteReach(g, x, y))
            << "fill " << fill << " cell " << x << "," << y;
      }
    }
  }
}

TEST(HeightGridLeaps, EveryPointWithinTheEmptyRadiusFallsInAnEmptyCell) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const double fill : {0.0, 0.01, 0.05}) {
    LidarHeightGrid g = RandomGrid(60, 40, fill, 3);
    g.IndexEmptyCells();
    int leaps = 0;
    for (int p = 0; p < 2000; ++p) {
      // Inside the grid and up to 30 m around it.
      const Eigen::Vector2d xy = g.min_xy + Eigen::Vector2d(-30 + 120 * u(rng), -30 + 100 * u(rng));
      const double r = g.EmptyRadiusAt(xy);
      ASSERT_GE(r, 0.0);
      if (std::isfinite(g.MaxZAt(xy))) {
        EXPECT_EQ(r, 0.0);
        continue;
      }
      if (r == 0.0) continue;
      ++leaps;
      // Random points strictly within r, and the extremes along the axes and diagonals.
      for (int q = 0; q < 40; ++q) {
        const double a = 2 * 3.14159265358979 * u(rng);
        const double s = q < 8 ? 0.999999 : u(rng);
        const Eigen::Vector2d off = q < 8 ? Eigen::Vector2d(std::cos(q * 0.785398163), std::sin(q * 0.785398163))
                                          : Eigen::Vector2d(std::cos(a), std::sin(a));
        const Eigen::Vector2d at = xy + s * r * off;
        EXPECT_FALSE(std::isfinite(g.MaxZAt(at))) << "from " << xy.transpose() << " r " << r << " to " << at.transpose();
      }
    }
    EXPECT_GT(leaps, 100) << fill;
  }
  // Not indexed: no leap anywhere.
  const LidarHeightGrid bare = RandomGrid(10, 10, 0.0, 1);
  EXPECT_EQ(bare.EmptyRadiusAt(Eigen::Vector2d(-100, -100)), 0.0);
}

TEST(HeightGridLeaps, FloorIsStdFloor) {
  for (const double v : {0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 2.999999999, -2.999999999, 1e15 + 0.5, -1e15 - 0.5,
                         4503599627370496.0, -4503599627370497.0, 1e300, -1e300}) {
    EXPECT_EQ(LidarHeightGrid::Floor(v), std::floor(v)) << v;
  }
  EXPECT_TRUE(std::isnan(LidarHeightGrid::Floor(std::nan(""))));
  EXPECT_EQ(LidarHeightGrid::Floor(std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace skydome
