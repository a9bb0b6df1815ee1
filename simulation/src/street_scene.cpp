#include "skydome/simulation/street_scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "skydome/core/error.hpp"
#include "street_parts.hpp"

namespace skydome {
namespace {

void Require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw InputError("street scene option '" + field + "': " + what);
}

void Finite(double v, const std::string& field) { Require(std::isfinite(v), field, "is not finite"); }

std::string Numbered(int i) {
  std::string n = std::to_string(i);
  return "building_" + std::string(n.size() < 3 ? 3 - n.size() : 0, '0') + n;
}

/// One row of buildings on a side of the street, left to right along +y.
void LayOutSide(StreetScene& scene, int side, street_random::Rng& rng) {
  const StreetSceneOptions& o = scene.options;
  const double half_length = 0.5 * o.street_length_m, cross = 0.5 * o.cross_street_width_m;
  double y = -half_length;
  while (y < half_length - 0.6 * o.min_building_width_m) {
    double width = rng.Uniform(o.min_building_width_m, o.max_building_width_m);
    if (o.crossroads && y < cross && y + width > -cross) {  // stop at the cross street's edge
      if (y >= -cross) {
        y = cross;
        continue;
      }
      width = -cross - y;
      if (width < 0.6 * o.min_building_width_m) {
        y = cross;
        continue;
      }
    }
    width = std::min(width, half_length - y);
    Building b;
    b.side = side;
    b.face_across_m =
        0.5 * o.street_width_m + (rng.Bernoulli(o.setback_probability) ? rng.Uniform(0.5, o.max_setback_m) : 0.0);
    b.along_min_m = y;
    b.along_max_m = y + width;
    b.depth_m = rng.Uniform(o.min_building_depth_m, o.max_building_depth_m);
    b.eave_height_m = rng.Uniform(o.min_building_height_m, o.max_building_height_m);
    b.gabled = rng.Bernoulli(o.gabled_roof_probability);
    const double pitch_rad = rng.Uniform(30.0, 42.0) * std::numbers::pi / 180.0;
    b.ridge_height_m = b.gabled ? b.eave_height_m + 0.5 * b.depth_m * std::tan(pitch_rad) : b.eave_height_m;
    b.balconies = b.eave_height_m > 2.5 * o.floor_height_m && rng.Bernoulli(o.balcony_probability);
    b.chimneys = rng.Bernoulli(o.chimney_probability) ? rng.UniformInt(1, 3) : 0;
    b.roof_boxes = b.gabled ? 0 : rng.UniformInt(0, 3);
    b.id = Numbered(static_cast<int>(scene.buildings.size()));
    scene.buildings.push_back(b);
    y += width + (rng.Bernoulli(o.alley_probability) ? rng.Uniform(3.0, 7.0) : 0.0);
  }
}

void ToEnu(StreetScene& scene) {
  for (auto& v : scene.mesh.vertices) v = scene.EnuFromStreet(v.x(), v.y(), v.z());
  for (auto& b : scene.buildings) {
    const BuildingBox x = StreetBox(b);
    const Eigen::Vector2d c[4] = {{x.x0, x.y0}, {x.x1, x.y0}, {x.x1, x.y1}, {x.x0, x.y1}};
    for (int i = 0; i < 4; ++i) b.footprint_enu[i] = scene.EnuFromStreet(c[i].x(), c[i].y(), 0).head<2>();
  }
  for (auto& t : scene.trees) {
    t.crown_centre_enu = scene.EnuFromStreet(t.crown_centre_enu.x(), t.crown_centre_enu.y(), t.crown_centre_enu.z());
    t.trunk_enu = scene.EnuFromStreet(t.trunk_enu.x(), t.trunk_enu.y(), 0).head<2>();
  }
}

}  // namespace

void StreetSceneOptions::Check() const {
  const std::pair<const char*, double> numbers[] = {
      {"street_width_m", street_width_m},
      {"sidewalk_width_m", sidewalk_width_m},
      {"street_length_m", street_length_m},
      {"street_heading_deg", street_heading_deg},
      {"min_building_height_m", min_building_height_m},
      {"max_building_height_m", max_building_height_m},
      {"min_building_width_m", min_building_width_m},
      {"max_building_width_m", max_building_width_m},
      {"min_building_depth_m", min_building_depth_m},
      {"max_building_depth_m", max_building_depth_m},
      {"setback_probability", setback_probability},
      {"max_setback_m", max_setback_m},
      {"alley_probability", alley_probability},
      {"cross_street_width_m", cross_street_width_m},
      {"floor_height_m", floor_height_m},
      {"bay_width_m", bay_width_m},
      {"window_fraction", window_fraction},
      {"window_recess_m", window_recess_m},
      {"curtain_wall_probability", curtain_wall_probability},
      {"curtain_mullion_m", curtain_mullion_m},
      {"curtain_spandrel_m", curtain_spandrel_m},
      {"curtain_recess_m", curtain_recess_m},
      {"min_wall_albedo", min_wall_albedo},
      {"max_wall_albedo", max_wall_albedo},
      {"bright_wall_probability", bright_wall_probability},
      {"gabled_roof_probability", gabled_roof_probability},
      {"balcony_probability", balcony_probability},
      {"chimney_probability", chimney_probability},
      {"crown_radius_m", crown_radius_m},
      {"leaf_size_m", leaf_size_m},
      {"leaves_per_m3", leaves_per_m3},
  };
  for (const auto& [name, value] : numbers) Finite(value, name);
  Require(street_width_m > 0, "street_width_m", "must be > 0 (got " + std::to_string(street_width_m) + ")");
  Require(sidewalk_width_m >= 0 && street_width_m - 2 * sidewalk_width_m >= 3.0, "sidewalk_width_m",
          "must leave a road of at least 3 m between the sidewalks");
  Require(street_length_m >= 20, "street_length_m", "must be >= 20 m");
  Require(min_building_height_m > 0, "min_building_height_m",
          "must be > 0 (got " + std::to_string(min_building_height_m) + ")");
  Require(max_building_height_m >= min_building_height_m, "max_building_height_m", "must be >= min_building_height_m");
  Require(max_building_height_m <= 300, "max_building_height_m", "must be <= 300 m");
  Require(min_building_width_m >= 4 && max_building_width_m >= min_building_width_m, "min/max_building_width_m",
          "need 4 <= min <= max");
  Require(min_building_depth_m >= 5 && max_building_depth_m >= min_building_depth_m, "min/max_building_depth_m",
          "need 5 <= min <= max");
  Require(max_setback_m >= 0.5, "max_setback_m", "must be >= 0.5 m");
  Require(cross_street_width_m > 2 * sidewalk_width_m + 3.0 || !crossroads, "cross_street_width_m",
          "must leave a road of at least 3 m");
  Require(floor_height_m >= 2.2 && bay_width_m >= 1.0, "floor_height_m/bay_width_m",
          "need floors >= 2.2 m, bays >= 1 m");
  Require(window_recess_m >= 0 && window_recess_m < 1, "window_recess_m", "must be in [0, 1) m");
  Require(curtain_mullion_m >= 0 && 2 * curtain_mullion_m < 0.5 * bay_width_m, "curtain_mullion_m",
          "must be >= 0 and leave at least half of a bay glass");
  Require(curtain_spandrel_m >= 0 && 2 * curtain_spandrel_m < 0.5 * floor_height_m, "curtain_spandrel_m",
          "must be >= 0 and leave at least half of a floor glass");
  Require(curtain_recess_m >= 0 && curtain_recess_m < 1, "curtain_recess_m", "must be in [0, 1) m");
  Require(min_wall_albedo >= 0 && max_wall_albedo <= 1 && min_wall_albedo <= max_wall_albedo, "min/max_wall_albedo",
          "need 0 <= min <= max <= 1");
  const std::pair<const char*, double> shares[] = {{"setback_probability", setback_probability},
                                                   {"alley_probability", alley_probability},
                                                   {"window_fraction", window_fraction},
                                                   {"curtain_wall_probability", curtain_wall_probability},
                                                   {"bright_wall_probability", bright_wall_probability},
                                                   {"gabled_roof_probability", gabled_roof_probability},
                                                   {"balcony_probability", balcony_probability},
                                                   {"chimney_probability", chimney_probability}};
  for (const auto& [name, p] : shares) Require(p >= 0 && p <= 1, name, "must be in [0, 1]");
  Require(trees >= 0 && cars >= 0 && lamp_posts >= 0 && cables >= 0 && leaves_per_m3 >= 0,
          "trees/cars/lamp_posts/cables", "counts must be >= 0");
  Require(crown_radius_m > 0 && leaf_size_m > 0, "crown_radius_m/leaf_size_m", "must be > 0");
}

StreetSceneOptions StreetSceneOptions::Canyon() {
  StreetSceneOptions o;
  o.street_width_m = 11.0;
  o.sidewalk_width_m = 2.0;
  o.min_building_height_m = 18.0;
  o.max_building_height_m = 40.0;
  o.setback_probability = 0.1;
  o.alley_probability = 0.05;
  o.trees = 0;
  o.cars = 6;
  o.cables = 4;
  return o;
}

StreetSceneOptions StreetSceneOptions::GlassFacades() {
  StreetSceneOptions o;
  o.curtain_wall_probability = 0.8;
  // Curtain walls are framed in light aluminium or stone; the older buildings left are rendered
  // light too: the sunlit walls that the paper says pass the colour tests.
  o.min_wall_albedo = 0.55;
  o.max_wall_albedo = 0.8;
  o.bright_wall_probability = 0.5;
  return o;
}

Eigen::Vector3d StreetScene::EnuFromStreet(double across_m, double along_m, double z_m) const {
  const Eigen::Vector2d p = across_m * across_enu + along_m * along_enu;
  return {p.x(), p.y(), z_m};
}

Eigen::Vector2d StreetScene::StreetFromEnu(const Eigen::Vector3d& p_enu) const {
  const Eigen::Vector2d p = p_enu.head<2>();
  return {p.dot(across_enu), p.dot(along_enu)};
}

int StreetScene::BuildingContaining(const Eigen::Vector3d& p_enu) const {
  const Eigen::Vector2d s = StreetFromEnu(p_enu);
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    const Building& b = buildings[i];
    const BuildingBox x = StreetBox(b);
    if (s.x() < x.x0 || s.x() > x.x1 || s.y() < x.y0 || s.y() > x.y1 || p_enu.z() < 0) continue;
    double roof = b.eave_height_m;
    if (b.gabled) {
      const double xm = 0.5 * (x.x0 + x.x1), half = 0.5 * (x.x1 - x.x0);
      roof += (b.ridge_height_m - b.eave_height_m) * (1.0 - std::abs(s.x() - xm) / half);
    }
    if (p_enu.z() <= roof) return static_cast<int>(i);
  }
  return -1;
}

StreetScene BuildStreetScene(const StreetSceneOptions& options) {
  options.Check();
  StreetScene scene;
  scene.options = options;
  const double heading_rad = options.street_heading_deg * std::numbers::pi / 180.0;
  scene.along_enu = Eigen::Vector2d(std::sin(heading_rad), std::cos(heading_rad));
  scene.across_enu = Eigen::Vector2d(std::cos(heading_rad), -std::sin(heading_rad));
  street_random::Rng rng(options.seed);
  street_random::Rng layout = rng.Fork(1), detail = rng.Fork(2), trees = rng.Fork(3), furniture = rng.Fork(4);
  LayOutSide(scene, -1, layout);
  LayOutSide(scene, 1, layout);
  StreetMeshBuilder builder(scene);
  AddGround(builder, options);
  for (const Building& b : scene.buildings) AddBuildingMesh(builder, b, options, detail);
  AddTrees(builder, scene, trees);
  AddCars(builder, options, furniture);
  AddLampPosts(builder, options);
  AddCables(builder, options, furniture);
  AddCrane(builder, options);
  ToEnu(scene);
  return scene;
}

RayScene MakeRayScene(const StreetScene& scene) {
  RayScene rays;
  rays.AddMesh(scene.mesh, GeometryClass::kUnknown, "street scene");
  rays.Commit();
  return rays;
}

}  // namespace skydome
