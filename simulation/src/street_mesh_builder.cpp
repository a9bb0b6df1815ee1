#include "street_mesh_builder.hpp"

#include <cmath>
#include <numbers>

namespace skydome {

std::uint16_t StreetMeshBuilder::Material(const std::string& name, MaterialKind kind, const Eigen::Vector3f& albedo_rgb,
                                          bool specular) {
  scene_.materials.push_back(MaterialInfo{name, kind, albedo_rgb, specular});
  return static_cast<std::uint16_t>(scene_.materials.size() - 1);
}

std::uint32_t StreetMeshBuilder::Object(const std::string& id) {
  scene_.mesh.object_ids.push_back(id);
  return static_cast<std::uint32_t>(scene_.mesh.object_ids.size() - 1);
}

std::uint32_t StreetMeshBuilder::Vertex(const Eigen::Vector3d& p) {
  scene_.mesh.vertices.push_back(p);
  return static_cast<std::uint32_t>(scene_.mesh.vertices.size() - 1);
}

void StreetMeshBuilder::AddTriangle(std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, std::uint16_t material,
                                    std::uint32_t object) {
  TriangleMesh& m = scene_.mesh;
  m.triangles.push_back({i0, i1, i2});
  m.object_index.push_back(object);
  const MaterialKind kind = scene_.materials[material].kind;
  const GeometryClass cls = ClassOf(kind);
  m.geometry_class.push_back(cls);
  m.surface.push_back(kind == MaterialKind::kRoof       ? SurfaceKind::kRoof
                      : cls == GeometryClass::kBuilding ? SurfaceKind::kWall
                      : cls == GeometryClass::kGround   ? SurfaceKind::kGround
                                                        : SurfaceKind::kOther);
  scene_.triangle_material.push_back(material);
}

void StreetMeshBuilder::Triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                 std::uint16_t material, std::uint32_t object) {
  AddTriangle(Vertex(a), Vertex(b), Vertex(c), material, object);
}

void StreetMeshBuilder::Quad(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                             const Eigen::Vector3d& p3, std::uint16_t material, std::uint32_t object) {
  const std::uint32_t i0 = Vertex(p0), i1 = Vertex(p1), i2 = Vertex(p2), i3 = Vertex(p3);
  AddTriangle(i0, i1, i2, material, object);
  AddTriangle(i0, i2, i3, material, object);
}

void StreetMeshBuilder::Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::uint16_t material,
                            std::uint32_t object, bool bottom) {
  const auto P = [&](int x, int y, int z) {
    return Eigen::Vector3d(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), z ? hi.z() : lo.z());
  };
  Quad(P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), P(0, 1, 1), material, object);  // top (+z)
  if (bottom) Quad(P(0, 0, 0), P(0, 1, 0), P(1, 1, 0), P(1, 0, 0), material, object);
  Quad(P(0, 0, 0), P(1, 0, 0), P(1, 0, 1), P(0, 0, 1), material, object);  // -y
  Quad(P(1, 1, 0), P(0, 1, 0), P(0, 1, 1), P(1, 1, 1), material, object);  // +y
  Quad(P(0, 1, 0), P(0, 0, 0), P(0, 0, 1), P(0, 1, 1), material, object);  // -x
  Quad(P(1, 0, 0), P(1, 1, 0), P(1, 1, 1), P(1, 0, 1), material, object);  // +x
}

void StreetMeshBuilder::Beam(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double width_m, std::uint16_t material,
                             std::uint32_t object) {
  const Eigen::Vector3d axis = (b - a).normalized();
  const Eigen::Vector3d helper = std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d s = axis.cross(helper).normalized() * (0.5 * width_m);
  const Eigen::Vector3d t = axis.cross(s).normalized() * (0.5 * width_m);
  const Eigen::Vector3d c[4] = {s + t, -s + t, -s - t, s - t};
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    Quad(a + c[i], a + c[j], b + c[j], b + c[i], material, object);
  }
  Quad(b + c[0], b + c[1], b + c[2], b + c[3], material, object);
  Quad(a + c[3], a + c[2], a + c[1], a + c[0], material, object);
}

void StreetMeshBuilder::Prism(const Eigen::Vector2d& centre, double radius_m, double z0, double z1, int sides,
                              std::uint16_t material, std::uint32_t object) {
  const Eigen::Vector3d top(centre.x(), centre.y(), z1);
  for (int i = 0; i < sides; ++i) {
    const double a0 = 2 * std::numbers::pi * i / sides, a1 = 2 * std::numbers::pi * (i + 1) / sides;
    const Eigen::Vector3d p0(centre.x() + radius_m * std::cos(a0), centre.y() + radius_m * std::sin(a0), z0);
    const Eigen::Vector3d p1(centre.x() + radius_m * std::cos(a1), centre.y() + radius_m * std::sin(a1), z0);
    Quad(p0, p1, {p1.x(), p1.y(), z1}, {p0.x(), p0.y(), z1}, material, object);
    Triangle({p0.x(), p0.y(), z1}, {p1.x(), p1.y(), z1}, top, material, object);
  }
}

}  // namespace skydome
