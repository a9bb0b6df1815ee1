#include "skydome/simulation/given_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "skydome/core/error.hpp"
#include "street_random.hpp"

namespace skydome {
namespace {

using Eigen::Vector3d;

Vector3d At(const Eigen::Vector2d& p, double z) { return {p.x(), p.y(), z}; }

/// The footprint corners are c0..c3 counter-clockwise from above; for a gabled roof the ridge
/// runs parallel to the edges c0-c3 and c1-c2 (along the street), halfway across.
Lod2Building Prism(const Building& b, double dz) {
  Lod2Building out;
  out.id = b.id;
  out.height_error_m = dz;
  const auto& c = b.footprint_enu;
  const double h = b.eave_height_m + dz, r = b.ridge_height_m + dz;
  out.polygons.push_back({SurfaceKind::kGround, {At(c[0], 0), At(c[3], 0), At(c[2], 0), At(c[1], 0)}});
  if (!b.gabled) {
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) % 4;
      out.polygons.push_back({SurfaceKind::kWall, {At(c[i], 0), At(c[j], 0), At(c[j], h), At(c[i], h)}});
    }
    out.polygons.push_back({SurfaceKind::kRoof, {At(c[0], h), At(c[1], h), At(c[2], h), At(c[3], h)}});
    return out;
  }
  const Vector3d m01 = At(0.5 * (c[0] + c[1]), r), m23 = At(0.5 * (c[2] + c[3]), r);
  out.polygons.push_back({SurfaceKind::kWall, {At(c[0], 0), At(c[1], 0), At(c[1], h), m01, At(c[0], h)}});
  out.polygons.push_back({SurfaceKind::kWall, {At(c[1], 0), At(c[2], 0), At(c[2], h), At(c[1], h)}});
  out.polygons.push_back({SurfaceKind::kWall, {At(c[2], 0), At(c[3], 0), At(c[3], h), m23, At(c[2], h)}});
  out.polygons.push_back({SurfaceKind::kWall, {At(c[3], 0), At(c[0], 0), At(c[0], h), At(c[3], h)}});
  out.polygons.push_back({SurfaceKind::kRoof, {At(c[0], h), m01, m23, At(c[3], h)}});
  out.polygons.push_back({SurfaceKind::kRoof, {At(c[1], h), At(c[2], h), m23, m01}});
  return out;
}

}  // namespace

void GivenGeometryOptions::Check() const {
  if (!std::isfinite(max_height_error_m) || max_height_error_m < 0)
    throw InputError("given geometry option 'max_height_error_m': must be finite and >= 0");
  if (dropped_buildings < 0) throw InputError("given geometry option 'dropped_buildings': must be >= 0");
}

GivenCityModel DeriveCityModel(const StreetScene& scene, const GivenGeometryOptions& options) {
  options.Check();
  street_random::Rng rng(options.seed);
  const int n = static_cast<int>(scene.buildings.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng.UniformInt(0, i)]);  // Fisher-Yates
  const int dropped = std::min(options.dropped_buildings, std::max(0, n - 1));
  std::vector<bool> drop(n, false);
  for (int i = 0; i < dropped; ++i) drop[order[i]] = true;
  GivenCityModel model;
  for (int i = 0; i < n; ++i) {
    const double dz = rng.Uniform(-options.max_height_error_m, options.max_height_error_m);
    if (drop[i]) {
      model.dropped_ids.push_back(scene.buildings[i].id);
      continue;
    }
    model.buildings.push_back(Prism(scene.buildings[i], dz));
  }
  return model;
}

TriangleMesh TriangulateCityModel(const GivenCityModel& model) {
  TriangleMesh mesh;
  for (const Lod2Building& b : model.buildings) {
    const auto object = static_cast<std::uint32_t>(mesh.object_ids.size());
    mesh.object_ids.push_back(b.id);
    for (const Lod2Polygon& p : b.polygons) {
      const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
      mesh.vertices.insert(mesh.vertices.end(), p.ring_enu.begin(), p.ring_enu.end());
      for (std::uint32_t k = 1; k + 1 < p.ring_enu.size(); ++k) {
        mesh.triangles.push_back({first, first + k, first + k + 1});
        mesh.object_index.push_back(object);
        mesh.surface.push_back(p.kind);
        mesh.geometry_class.push_back(GeometryClass::kBuilding);
      }
    }
  }
  return mesh;
}

}  // namespace skydome
