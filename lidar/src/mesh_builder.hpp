#pragma once
// Assembles a TriangleMesh from polygons, as every mesh reader needs: fan triangulation, object
// ids interned once, degenerate triangles dropped and counted.
#include <string>
#include <unordered_map>
#include <vector>

#include "skydome/lidar/triangle_mesh.hpp"

namespace skydome {

class MeshBuilder {
 public:
  /// Index of `id` in object_ids, added on first use.
  std::uint32_t Object(const std::string& id);

  std::uint32_t AddVertex(const Eigen::Vector3d& v);
  std::size_t vertex_count() const { return mesh_.vertices.size(); }

  /// Adds one triangle (indices into the vertices added so far; the caller checks the range).
  /// Returns false and counts it when it is degenerate: a repeated index or zero area.
  bool AddTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t object, SurfaceKind surface,
                   GeometryClass geometry_class);

  /// Fan-triangulates a convex (or star-shaped from its first vertex) polygon.
  void AddPolygon(const std::vector<std::uint32_t>& polygon, std::uint32_t object, SurfaceKind surface,
                  GeometryClass geometry_class);

  TriangleMesh& mesh() { return mesh_; }
  TriangleMesh Take() { return std::move(mesh_); }

 private:
  TriangleMesh mesh_;
  std::unordered_map<std::string, std::uint32_t> object_lookup_;
};

/// True when the triangle has zero area relative to its edges (sine of the angle at `a` below 1e-12),
/// computed on edge vectors so large georeferenced coordinates keep their precision.
bool IsDegenerateTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace skydome
