// A user's city model in the synthetic world.
#include "synth_city.hpp"

#include <set>

#include "skydome/core/error.hpp"
#include "skydome/lidar/mesh_reader.hpp"
#include "skydome/lidar/source_to_enu.hpp"

namespace skydome::synth {
namespace {

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

bool IsBuildingKind(MaterialKind k) {
  return k == MaterialKind::kWall || k == MaterialKind::kWindow || k == MaterialKind::kRoof;
}

}  // namespace

UserCity LoadUserCity(const std::filesystem::path& file, const EnuFrame& frame, const StreetScene& scene,
                      double half_length_m, double radius_m) {
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError("--city " + file.string() + ": no such file");
  }
  const TriangleMesh raw = ReadMesh(file.string());
  UserCity city;
  if (raw.crs_epsg != 0) {
    const auto crs = CrsFromEpsg(raw.crs_epsg);
    if (!crs) {
      throw InputError("--city " + file.string() + ": EPSG:" + std::to_string(raw.crs_epsg) +
                       " is not a CRS of the contract (enu, ecef, wgs84, utm, lambert93)");
    }
    city.crs = *crs;
  }
  city.mesh_enu = LoadMeshEnu(file.string(), city.crs, 0.0, frame);
  const Eigen::Vector2d a = scene.along_enu * -half_length_m, b = scene.along_enu * half_length_m;
  std::set<std::uint32_t> near;
  for (std::size_t t = 0; t < city.mesh_enu.triangle_count(); ++t) {
    if (!city.mesh_enu.geometry_class.empty() && city.mesh_enu.geometry_class[t] != GeometryClass::kBuilding) {
      continue;
    }
    for (const auto v : city.mesh_enu.triangles[t]) {
      if (DistanceToSegment(city.mesh_enu.vertices[v].head<2>(), a, b) <= radius_m) {
        near.insert(city.mesh_enu.object_index.empty() ? 0u : city.mesh_enu.object_index[t]);
        break;
      }
    }
  }
  city.buildings_near = near.size();
  if (near.empty()) {
    throw InputError("--city " + file.string() + ": no building lies within " +
                     std::to_string(static_cast<int>(radius_m)) + " m of the trajectory (origin lat " +
                     std::to_string(frame.origin().lat_deg) + ", lon " + std::to_string(frame.origin().lon_deg) +
                     "): wrong --lat/--lon or wrong CRS?");
  }
  return city;
}

void ReplaceBuildings(StreetScene& scene, const TriangleMesh& city) {
  TriangleMesh& m = scene.mesh;
  std::vector<std::size_t> keep;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    if (!IsBuildingKind(scene.KindOfTriangle(t))) keep.push_back(t);
  }
  auto filter = [&keep](auto& per_triangle) {
    if (per_triangle.empty()) return;
    std::decay_t<decltype(per_triangle)> out;
    out.reserve(keep.size());
    for (const auto t : keep) out.push_back(per_triangle[t]);
    per_triangle = std::move(out);
  };
  filter(m.triangles);
  filter(m.object_index);
  filter(m.surface);
  filter(m.geometry_class);
  filter(scene.triangle_material);

  const auto wall = static_cast<std::uint16_t>(scene.materials.size());
  scene.materials.push_back({"city_wall", MaterialKind::kWall, Eigen::Vector3f(0.45f, 0.42f, 0.38f), false});
  const auto roof = static_cast<std::uint16_t>(scene.materials.size());
  scene.materials.push_back({"city_roof", MaterialKind::kRoof, Eigen::Vector3f(0.2f, 0.18f, 0.17f), false});

  const auto vertex_base = static_cast<std::uint32_t>(m.vertices.size());
  const auto object_base = static_cast<std::uint32_t>(m.object_ids.size());
  m.vertices.insert(m.vertices.end(), city.vertices.begin(), city.vertices.end());
  for (const auto& id : city.object_ids) m.object_ids.push_back("city_" + id);
  if (city.object_ids.empty()) m.object_ids.push_back("city");
  for (std::size_t t = 0; t < city.triangle_count(); ++t) {
    const auto& tri = city.triangles[t];
    m.triangles.push_back({tri[0] + vertex_base, tri[1] + vertex_base, tri[2] + vertex_base});
    m.object_index.push_back(object_base + (city.object_index.empty() ? 0u : city.object_index[t]));
    const SurfaceKind s = city.surface.empty() ? SurfaceKind::kWall : city.surface[t];
    m.surface.push_back(s == SurfaceKind::kRoof ? SurfaceKind::kRoof : SurfaceKind::kWall);
    m.geometry_class.push_back(GeometryClass::kBuilding);
    scene.triangle_material.push_back(s == SurfaceKind::kRoof ? roof : wall);
  }
  scene.buildings.clear();
}

}  // namespace skydome::synth
