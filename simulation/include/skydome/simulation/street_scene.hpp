#pragma once
// The TRUE world of a synthetic segment: a procedural street canyon in local ENU metres, ground at
// z = 0. Buildings with window grids (recessed glass that mirrors the sky), balconies, chimneys and
// roof furniture; trees whose crowns are many small leaf quads (the sky shows through); parked cars,
// lamp posts, overhead cables, a crane; road and pavement. What the pipeline is *given* is derived
// from it in given_geometry.hpp. docs/synthetic_world.md describes the world.
//
// The street frame: `along` the street axis (unit, azimuth `street_heading_deg` clockwise from
// north), `across` to its right, the street's centre line through the ENU origin.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "skydome/lidar/ray_scene.hpp"
#include "skydome/lidar/triangle_mesh.hpp"
#include "skydome/simulation/materials.hpp"

namespace skydome {

struct StreetSceneOptions {
  double street_width_m = 18.0;        ///< facade to facade (road plus both sidewalks), > 0
  double sidewalk_width_m = 4.0;       ///< each side; the road is what remains, >= 3 m
  double street_length_m = 140.0;      ///< built length along the street
  double street_heading_deg = 0.0;     ///< azimuth of the street's `along` axis (0 = north)
  double min_building_height_m = 5.0;  ///< eave heights are uniform in [min, max]
  double max_building_height_m = 40.0;
  double min_building_width_m = 9.0;  ///< along the street
  double max_building_width_m = 24.0;
  double min_building_depth_m = 10.0;  ///< across the street
  double max_building_depth_m = 16.0;
  double setback_probability = 0.3;  ///< share of buildings set back from the building line
  double max_setback_m = 3.0;
  double alley_probability = 0.12;  ///< chance of a 3-7 m gap after a building
  bool crossroads = false;          ///< a cross street at along = 0
  double cross_street_width_m = 16.0;
  double floor_height_m = 3.1;
  double bay_width_m = 2.7;       ///< window spacing along a facade
  double window_fraction = 0.65;  ///< mean share of facade cells with a window
  double window_recess_m = 0.18;  ///< glass set back into the wall (a recess LoD2 lacks)
  /// Curtain walls (the glass-facades preset; 0 in the others): the share of buildings glazed
  /// from mullion to mullion and slab to slab on every facade, with no balconies. Their cells
  /// are all glass but for a mullion each side and an opaque spandrel above and below.
  double curtain_wall_probability = 0.0;
  double curtain_mullion_m = 0.06;   ///< frame each side of a bay's glass (0.12 m between two panes)
  double curtain_spandrel_m = 0.4;   ///< opaque band above and below a floor's glass (0.8 m at a slab)
  double curtain_recess_m = 0.08;    ///< glass set behind the mullions' face
  double min_wall_albedo = 0.2;   ///< grey-ish walls: albedo uniform in [min, max]
  double max_wall_albedo = 0.6;
  double bright_wall_probability = 0.2;  ///< share of bright walls (albedo 0.8-0.9, white render)
  double gabled_roof_probability = 0.4;
  double balcony_probability = 0.35;  ///< share of buildings with balconies on the street facade
  double chimney_probability = 0.6;
  int trees = 12;               ///< street trees along the sidewalks
  double crown_radius_m = 2.8;  ///< clipped to leave 0.5 m to the facades
  double leaves_per_m3 = 5.0;   ///< leaf quads per cubic metre of crown (optical depth ~1)
  double leaf_size_m = 0.28;
  int cars = 10;  ///< parked along the curbs
  int lamp_posts = 8;
  int cables = 3;  ///< overhead cables across the street
  bool crane = true;
  std::uint64_t seed = 1;

  /// Throws InputError naming the field when a value is out of range or not finite.
  void Check() const;

  /// A narrow, tall street: 11 m facade to facade, buildings 18-40 m, few trees.
  static StreetSceneOptions Canyon();

  /// A modern street: most buildings curtain-walled (curtain_wall_probability 0.8), light walls
  /// (albedo 0.55-0.8, half of them white, 0.8-0.9); everything else the default street's.
  static StreetSceneOptions GlassFacades();
};

/// One building as a simple solid: what the LoD2 model is derived from (the true mesh adds the
/// window recesses, balconies, chimneys and roof furniture).
struct Building {
  std::string id;
  /// Footprint corners, ENU metres, counter-clockwise seen from above.
  std::array<Eigen::Vector2d, 4> footprint_enu;
  double eave_height_m = 0;   ///< top of the walls above the ground (z = 0)
  double ridge_height_m = 0;  ///< equals eave_height_m for a flat roof
  bool gabled = false;        ///< ridge along the street, over the footprint's middle
  int side = 1;               ///< +1 right of the street (across > 0), -1 left
  double face_across_m = 0;   ///< |across| of the street facade
  double along_min_m = 0, along_max_m = 0;
  double depth_m = 0;
  bool balconies = false;
  int chimneys = 0;
  int roof_boxes = 0;  ///< roof furniture on a flat roof
};

struct Tree {
  Eigen::Vector3d crown_centre_enu = Eigen::Vector3d::Zero();
  double crown_radius_m = 0;
  double trunk_height_m = 0;
  Eigen::Vector2d trunk_enu = Eigen::Vector2d::Zero();
};

struct StreetScene {
  StreetSceneOptions options;
  /// Everything, ENU metres; per-triangle geometry_class and object ids (building_003, tree_02,
  /// car_05, ground, ...). Triangles wind counter-clockwise seen from outside.
  TriangleMesh mesh;
  std::vector<std::uint16_t> triangle_material;  ///< per triangle: index into `materials`
  std::vector<MaterialInfo> materials;
  std::vector<Building> buildings;
  std::vector<Tree> trees;
  Eigen::Vector2d along_enu = Eigen::Vector2d::UnitY();
  Eigen::Vector2d across_enu = Eigen::Vector2d::UnitX();

  double road_half_width_m() const { return 0.5 * options.street_width_m - options.sidewalk_width_m; }
  /// ENU of a street-frame point (across, along, height).
  Eigen::Vector3d EnuFromStreet(double across_m, double along_m, double z_m) const;
  /// (across, along) of an ENU point.
  Eigen::Vector2d StreetFromEnu(const Eigen::Vector3d& p_enu) const;
  /// Index of the building whose solid (footprint, z in [0, roof]) contains p, or -1.
  int BuildingContaining(const Eigen::Vector3d& p_enu) const;
  MaterialKind KindOfTriangle(std::size_t triangle) const { return materials[triangle_material[triangle]].kind; }
};

/// Builds the world. Deterministic: the same options (seed included) give the same scene, bit for
/// bit. Throws InputError from options.Check().
StreetScene BuildStreetScene(const StreetSceneOptions& options);

/// The world as one Embree mesh: geometry id 0, primitive id = triangle index of scene.mesh.
RayScene MakeRayScene(const StreetScene& scene);

}  // namespace skydome
