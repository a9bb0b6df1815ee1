#pragma once
// What the pipeline is GIVEN as a city model, derived from the true StreetScene the way a real
// LoD2 model differs from a real street: boxes with flat or gabled roofs only (no window recesses,
// balconies, chimneys or roof furniture), heights off by up to max_height_error_m, a building or
// two missing, and nothing of the trees, cars, posts, cables or the crane.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "skydome/lidar/triangle_mesh.hpp"
#include "skydome/simulation/street_scene.hpp"

namespace skydome {

/// One planar polygon: its exterior ring (not closed: the first point is not repeated),
/// counter-clockwise seen from outside the building, ENU metres.
struct Lod2Polygon {
  SurfaceKind kind = SurfaceKind::kWall;
  std::vector<Eigen::Vector3d> ring_enu;
};

struct Lod2Building {
  std::string id;  ///< the true building's id
  std::vector<Lod2Polygon> polygons;
  double height_error_m = 0;  ///< given minus true eave (and ridge) height
};

struct GivenGeometryOptions {
  double max_height_error_m = 0.5;  ///< heights are off by a uniform draw in [-max, max]
  int dropped_buildings = 2;        ///< buildings left out of the model (at most all but one)
  std::uint64_t seed = 11;
  /// Throws InputError naming the field when a value is out of range or not finite.
  void Check() const;
};

struct GivenCityModel {
  std::vector<Lod2Building> buildings;
  std::vector<std::string> dropped_ids;  ///< true buildings the model lacks
};

/// The LoD2 model of the scene's buildings. Deterministic in options.seed.
GivenCityModel DeriveCityModel(const StreetScene& scene, const GivenGeometryOptions& options = {});

/// The model as triangles (a fan per convex polygon): object ids = building ids, surfaces
/// wall / roof / ground, class kBuilding, ENU.
TriangleMesh TriangulateCityModel(const GivenCityModel& model);

}  // namespace skydome
