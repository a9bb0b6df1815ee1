#pragma once
// Cameras, poses and scenes with closed forms for the geometry-label tests, written here
// independently of the code under test.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "skydome/core/camera.hpp"
#include "skydome/core/pose.hpp"
#include "skydome/lidar/point_cloud.hpp"

namespace skydome::test {

/// A pinhole camera of w x h, focal f, centred principal point.
inline Camera Pinhole(int w, int h, double f) {
  CameraIntrinsics k;
  k.model = CameraModel::kPinhole;
  k.width_px = w;
  k.height_px = h;
  k.fx_px = k.fy_px = f;
  k.cx_px = (w - 1) / 2.0;
  k.cy_px = (h - 1) / 2.0;
  return Camera::Create(k, "test camera");
}

/// A level camera at `c` looking north: camera x east, y down (-up), z north.
inline Pose LookingNorth(const Eigen::Vector3d& c) {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitX();
  r.col(1) = -Eigen::Vector3d::UnitZ();
  r.col(2) = Eigen::Vector3d::UnitY();
  Pose p;
  p.R_world_from_camera = Eigen::Quaterniond(r);
  p.C_world = c;
  return p;
}

/// Elevation in degrees of pixel (u, v) of a level pinhole camera looking north.
inline double PinholeElevationDeg(double v, double cy, double f) {
  return std::atan2(cy - v, f) * 180.0 / std::numbers::pi;
}

/// A vertical wall of points facing the camera: x in [x0, x1], z in [z0, z1] at y, on a square
/// grid of step s (the corner at (x0, y, z0)), optionally without the points inside a hole.
inline PointCloud WallGrid(double x0, double x1, double z0, double z1, double y, double s,
                           const Eigen::AlignedBox2d& hole = Eigen::AlignedBox2d(), std::uint8_t las_code = 6) {
  PointCloud c;
  for (int i = 0; x0 + i * s <= x1 + 1e-9; ++i) {
    for (int j = 0; z0 + j * s <= z1 + 1e-9; ++j) {
      const Eigen::Vector2d xz(x0 + i * s, z0 + j * s);
      if (!hole.isEmpty() && hole.contains(xz)) continue;
      c.xyz.emplace_back(xz.x(), y, xz.y());
      c.las_class.push_back(las_code);
    }
  }
  return c;
}

/// n points uniform in a ball (a crown), LAS class 5 unless `classes` is false.
inline PointCloud Crown(const Eigen::Vector3d& centre, double radius, int n, unsigned seed, bool classes = true) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PointCloud c;
  while (static_cast<int>(c.xyz.size()) < n) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    if (p.squaredNorm() > 1.0) continue;
    c.xyz.push_back(centre + radius * p);
    if (classes) c.las_class.push_back(5);
  }
  return c;
}

/// A scanned wall 15 m north (20 x 10 m, 0.1 m grid) with a 2 x 2 m glass hole, and a tree crown
/// beside it: solid edges, a hole and foliage in one cloud.
inline PointCloud WallWithHoleAndCrown() {
  PointCloud wall = WallGrid(-10, 10, 0, 10, 15, 0.1, Eigen::AlignedBox2d(Eigen::Vector2d(-1, 3), Eigen::Vector2d(1, 5)));
  const PointCloud crown = Crown({12, 14, 6}, 2.0, 400, 5);
  wall.xyz.insert(wall.xyz.end(), crown.xyz.begin(), crown.xyz.end());
  wall.las_class.insert(wall.las_class.end(), crown.las_class.begin(), crown.las_class.end());
  return wall;
}

}  // namespace skydome::test
