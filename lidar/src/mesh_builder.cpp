#include "mesh_builder.hpp"

#include <Eigen/Geometry>

namespace skydome {

bool IsDegenerateTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a;
  const Eigen::Vector3d e2 = c - a;
  const double scale = e1.norm() * e2.norm();
  return scale == 0.0 || e1.cross(e2).norm() <= 1e-12 * scale;
}

std::uint32_t MeshBuilder::Object(const std::string& id) {
  const auto [it, added] = object_lookup_.try_emplace(id, static_cast<std::uint32_t>(mesh_.object_ids.size()));
  if (added) mesh_.object_ids.push_back(id);
  return it->second;
}

std::uint32_t MeshBuilder::AddVertex(const Eigen::Vector3d& v) {
  mesh_.vertices.push_back(v);
  return static_cast<std::uint32_t>(mesh_.vertices.size() - 1);
}

bool MeshBuilder::AddTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t object,
                              SurfaceKind surface, GeometryClass geometry_class) {
  const auto& v = mesh_.vertices;
  if (a == b || b == c || a == c || IsDegenerateTriangle(v[a], v[b], v[c])) {
    ++mesh_.dropped_degenerate;
    return false;
  }
  mesh_.triangles.push_back({a, b, c});
  mesh_.object_index.push_back(object);
  mesh_.surface.push_back(surface);
  mesh_.geometry_class.push_back(geometry_class);
  return true;
}

void MeshBuilder::AddPolygon(const std::vector<std::uint32_t>& polygon, std::uint32_t object, SurfaceKind surface,
                             GeometryClass geometry_class) {
  if (polygon.size() < 3) {
    ++mesh_.dropped_degenerate;
    return;
  }
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
    AddTriangle(polygon[0], polygon[k], polygon[k + 1], object, surface, geometry_class);
  }
}

}  // namespace skydome
