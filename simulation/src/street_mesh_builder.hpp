#pragma once
// Appends quads, boxes and prisms to the street scene's mesh, in the street frame (x = across,
// y = along, z = up); BuildStreetScene turns the vertices into ENU at the end.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "skydome/simulation/street_scene.hpp"

namespace skydome {

class StreetMeshBuilder {
 public:
  explicit StreetMeshBuilder(StreetScene& scene) : scene_(scene) {}

  /// A new material (returns its index).
  std::uint16_t Material(const std::string& name, MaterialKind kind, const Eigen::Vector3f& albedo_rgb,
                         bool specular = false);
  /// Index of a new object id.
  std::uint32_t Object(const std::string& id);

  void Triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, std::uint16_t material,
                std::uint32_t object);
  /// p0..p3 counter-clockwise seen from the side the normal points to.
  void Quad(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3,
            std::uint16_t material, std::uint32_t object);
  /// An axis-aligned box (street frame), outward-facing; without its bottom face when on the ground.
  void Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::uint16_t material, std::uint32_t object,
           bool bottom = true);
  /// A box from `a` to `b` (its axis) with a square section of side `width_m` (cables, jibs).
  void Beam(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double width_m, std::uint16_t material,
            std::uint32_t object);
  /// An upright n-sided prism (trunks, poles).
  void Prism(const Eigen::Vector2d& centre, double radius_m, double z0, double z1, int sides, std::uint16_t material,
             std::uint32_t object);

 private:
  std::uint32_t Vertex(const Eigen::Vector3d& p);
  void AddTriangle(std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, std::uint16_t material, std::uint32_t object);
  StreetScene& scene_;
};

}  // namespace skydome
