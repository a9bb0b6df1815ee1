#pragma once
// Shapes with known closed forms for the ray-casting tests: an axis-aligned box of 12 triangles
// and an icosphere. Written here, independently of the code under test.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "skydome/lidar/triangle_mesh.hpp"

namespace skydome::test {

// Faces in this order, two triangles each: triangle 2f is (a,b,c), 2f+1 is (a,c,d).
enum BoxFace { kMinusX = 0, kPlusX, kMinusY, kPlusY, kMinusZ, kPlusZ };

// Quad corners (a, b, c, d), counter-clockwise seen from outside; corner i has x from bit 0,
// y from bit 1, z from bit 2 (0 = min, 1 = max).
inline const std::array<std::array<std::uint32_t, 4>, 6>& BoxQuads() {
  static const std::array<std::array<std::uint32_t, 4>, 6> quads{{
      {0, 4, 6, 2},  // -x: b-a = +z, d-a = +y
      {1, 3, 7, 5},  // +x: b-a = +y, d-a = +z
      {0, 1, 5, 4},  // -y: b-a = +x, d-a = +z
      {2, 6, 7, 3},  // +y: b-a = +z, d-a = +x
      {0, 2, 3, 1},  // -z: b-a = +y, d-a = +x
      {4, 5, 7, 6},  // +z: b-a = +x, d-a = +y
  }};
  return quads;
}

inline Eigen::Vector3d BoxCorner(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int i) {
  return {(i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z()};
}

inline TriangleMesh MakeBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) mesh.vertices.push_back(BoxCorner(lo, hi, i));
  for (const auto& q : BoxQuads()) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

inline Eigen::Vector3f FaceNormal(BoxFace face) {
  static const Eigen::Vector3f normals[6] = {-Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitX(),
                                             -Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitY(),
                                             -Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitZ()};
  return normals[face];
}

// Which of a face's two triangles holds the point at fractions (s along b-a, w along d-a):
// (a,b,c) below the diagonal a-c (s > w), (a,c,d) above it.
inline std::uint32_t BoxTriangle(BoxFace face, double s, double w) {
  return 2u * static_cast<std::uint32_t>(face) + (s > w ? 0u : 1u);
}

// Icosahedron subdivided `levels` times, vertices pushed onto the sphere, faces outward.
inline TriangleMesh MakeIcosphere(const Eigen::Vector3d& centre, double radius, int levels) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                    {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                    {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<std::array<std::uint32_t, 3>> f = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const auto index = static_cast<std::uint32_t>(v.size() - 1);
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    for (const auto& t : f) {
      const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]),
                          ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({t[1], bc, ab});
      next.push_back({t[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  TriangleMesh mesh;
  for (const auto& p : v) mesh.vertices.push_back(centre + radius * p);
  for (auto t : f) {
    const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    if (n.dot(v[t[0]] + v[t[1]] + v[t[2]]) < 0.0) std::swap(t[1], t[2]);  // make it outward
    mesh.triangles.push_back(t);
  }
  return mesh;
}

// Circumradius of a triangle: |ab| |bc| |ca| / (4 area).
inline double Circumradius(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c) {
  const double area2 = (b - a).cross(c - a).norm();
  return (b - a).norm() * (c - b).norm() * (a - c).norm() / (2.0 * area2);
}

}  // namespace skydome::test
