#pragma once
// The benchmark city shared by the ray-casting benchmarks: a 1M-triangle city (a 2 km terrain of
// 524,288 triangles and 40,000 box buildings of 12 triangles) at Lambert-93-like coordinates, a
// lidar-like 1M-disc neighbourhood, and the coherent primary rays of a street-level pinhole.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "skydome/lidar/ray_caster.hpp"
#include "skydome/lidar/triangle_mesh.hpp"

namespace skydome_bench {

using skydome::Ray;
using skydome::TriangleMesh;

constexpr int kTerrainCells = 512;  // 512^2 cells x 2 = 524,288 triangles
constexpr int kBlocks = 200;        // 200^2 boxes x 12 = 480,000 triangles
constexpr double kBlockPitch_m = 10.0;
constexpr double kCityExtent_m = kBlocks * kBlockPitch_m;  // 2 km
// A georeferenced place (Lambert-93-like magnitudes), so the local-origin path is exercised.
inline const Eigen::Vector3d kCityCorner_enu(6.5e5, 6.86e6, 35.0);

inline double TerrainHeight_m(double x, double y) { return 0.5 * std::sin(x / 37.0) * std::cos(y / 23.0); }

inline double BuildingHeight_m(int i, int j) { return 6.0 + 3.0 * ((i * 7 + j * 13) % 9); }

inline void AppendBox(TriangleMesh& mesh, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int c = 0; c < 8; ++c) {
    mesh.vertices.emplace_back((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                               (c & 4) ? hi.z() : lo.z());
  }
  static const std::uint32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                            {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({base + q[0], base + q[1], base + q[2]});
    mesh.triangles.push_back({base + q[0], base + q[2], base + q[3]});
  }
}

inline TriangleMesh MakeTerrain() {
  TriangleMesh mesh;
  const double step = kCityExtent_m / kTerrainCells;
  for (int i = 0; i <= kTerrainCells; ++i) {
    for (int j = 0; j <= kTerrainCells; ++j) {
      const double x = i * step, y = j * step;
      mesh.vertices.push_back(kCityCorner_enu + Eigen::Vector3d(x, y, TerrainHeight_m(x, y)));
    }
  }
  const auto row = static_cast<std::uint32_t>(kTerrainCells + 1);
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(kTerrainCells); ++i) {
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(kTerrainCells); ++j) {
      const std::uint32_t v = i * row + j;
      mesh.triangles.push_back({v, v + row, v + row + 1});
      mesh.triangles.push_back({v, v + row + 1, v + 1});
    }
  }
  return mesh;
}

// 6 m x 6 m footprints on a 10 m pitch: 4 m streets along x and y.
inline TriangleMesh MakeBuildings() {
  TriangleMesh mesh;
  for (int i = 0; i < kBlocks; ++i) {
    for (int j = 0; j < kBlocks; ++j) {
      const Eigen::Vector3d lo =
          kCityCorner_enu + Eigen::Vector3d(i * kBlockPitch_m + 2.0, j * kBlockPitch_m + 2.0, -1.0);
      AppendBox(mesh, lo, lo + Eigen::Vector3d(6.0, 6.0, 1.0 + BuildingHeight_m(i, j)));
    }
  }
  return mesh;
}

// Lidar-like: a mobile-mapping neighbourhood, 200 m x 200 m around the camera, sampled on a
// jittered grid: ground at 0.5 m spacing (160,000 discs, r = 0.35 m) and every facade of the
// 400 buildings there at the spacing that brings the total to about 1,000,000 discs (r = 0.7 x
// spacing, so the walls are closed). Normals point out of the surfaces (for the oriented case).
struct Discs {
  std::vector<Eigen::Vector3d> centres;
  std::vector<float> radii;
  std::vector<Eigen::Vector3f> normals;
};

constexpr int kDiscBlock0 = 90, kDiscBlocks = 20;  // blocks 90..109 in x and y
constexpr std::size_t kTargetDiscs = 1000000;

inline Discs MakeDiscs() {
  Discs d;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  const double x0 = kDiscBlock0 * kBlockPitch_m, side = kDiscBlocks * kBlockPitch_m;
  const double ground_step = 0.5;
  const int ground_n = static_cast<int>(side / ground_step);
  for (int i = 0; i < ground_n; ++i) {
    for (int j = 0; j < ground_n; ++j) {
      const double x = x0 + (i + 0.5 + jitter(rng)) * ground_step;
      const double y = x0 + (j + 0.5 + jitter(rng)) * ground_step;
      d.centres.push_back(kCityCorner_enu + Eigen::Vector3d(x, y, TerrainHeight_m(x, y)));
      d.radii.push_back(static_cast<float>(0.7 * ground_step));
      d.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
  }
  double wall_area = 0.0;
  for (int i = kDiscBlock0; i < kDiscBlock0 + kDiscBlocks; ++i) {
    for (int j = kDiscBlock0; j < kDiscBlock0 + kDiscBlocks; ++j) {
      wall_area += 4.0 * 6.0 * BuildingHeight_m(i, j);
    }
  }
  // The spacing from the area, then made finer until the rounded grids reach the target.
  double step = std::sqrt(wall_area / static_cast<double>(kTargetDiscs - d.centres.size()));
  auto wall_discs = [&](double st) {
    std::size_t n = 0;
    const auto across_n = static_cast<std::size_t>(std::round(6.0 / st));
    for (int i = kDiscBlock0; i < kDiscBlock0 + kDiscBlocks; ++i) {
      for (int j = kDiscBlock0; j < kDiscBlock0 + kDiscBlocks; ++j) {
        n += 4 * across_n * static_cast<std::size_t>(std::round(BuildingHeight_m(i, j) / st));
      }
    }
    return n;
  };
  while (d.centres.size() + wall_discs(step) < kTargetDiscs) step *= 0.999;
  const int across = static_cast<int>(std::round(6.0 / step));
  const double du = 6.0 / across;
  for (int i = kDiscBlock0; i < kDiscBlock0 + kDiscBlocks; ++i) {
    for (int j = kDiscBlock0; j < kDiscBlock0 + kDiscBlocks; ++j) {
      const Eigen::Vector3d lo(i * kBlockPitch_m + 2.0, j * kBlockPitch_m + 2.0, 0.0);
      const int up = static_cast<int>(std::round(BuildingHeight_m(i, j) / step));
      const double dz = BuildingHeight_m(i, j) / up;
      for (int wall = 0; wall < 4; ++wall) {
        for (int a = 0; a < across; ++a) {
          for (int b = 0; b < up; ++b) {
            const double s = (a + 0.5 + 0.5 * jitter(rng)) * du,
                         z = (b + 0.5 + 0.5 * jitter(rng)) * dz;
            Eigen::Vector3d p;
            Eigen::Vector3f n;
            switch (wall) {
              case 0:
                p = lo + Eigen::Vector3d(0, s, z), n = -Eigen::Vector3f::UnitX();
                break;
              case 1:
                p = lo + Eigen::Vector3d(6, s, z), n = Eigen::Vector3f::UnitX();
                break;
              case 2:
                p = lo + Eigen::Vector3d(s, 0, z), n = -Eigen::Vector3f::UnitY();
                break;
              default:
                p = lo + Eigen::Vector3d(s, 6, z), n = Eigen::Vector3f::UnitY();
                break;
            }
            d.centres.push_back(kCityCorner_enu + p);
            d.radii.push_back(static_cast<float>(0.7 * std::max(du, dz)));
            d.normals.push_back(n);
          }
        }
      }
    }
  }
  return d;
}

// A 1920x1080 pinhole, 90 degrees across, 1.7 m above a street crossing, looking along a
// street yawed 20 degrees and pitched up 25: some rays go to the sky, most to facades and ground,
// the rest to the sky. Pixels in row-major order: neighbouring rays are neighbours in a packet.
inline std::vector<Ray> CameraRays(int width = 1920, int height = 1080) {
  const Eigen::Vector3d centre =
      kCityCorner_enu + Eigen::Vector3d(100 * kBlockPitch_m + 1.0, 100 * kBlockPitch_m + 1.0, 1.7);
  const double yaw = 20.0 * M_PI / 180.0, pitch = 25.0 * M_PI / 180.0;
  const Eigen::Vector3d forward(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                std::sin(pitch));
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  const double f_px = (width / 2.0) / std::tan(45.0 * M_PI / 180.0);
  std::vector<Ray> rays;
  rays.reserve(static_cast<std::size_t>(width) * height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3d d =
          f_px * forward + (u - (width - 1) / 2.0) * right + (v - (height - 1) / 2.0) * down;
      Ray r;
      r.origin_enu = centre;
      r.direction = d.normalized().cast<float>();
      rays.push_back(r);
    }
  }
  return rays;
}

}  // namespace skydome_bench
