// Ground, trees, cars, lamp posts, cables and the crane of the true world (street frame).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "street_parts.hpp"

namespace skydome {
namespace {

using Eigen::Vector3d;

double RoadHalf(const StreetSceneOptions& o) { return 0.5 * o.street_width_m - o.sidewalk_width_m; }

std::string Numbered(const std::string& stem, int i) {
  std::string n = std::to_string(i);
  return stem + "_" + std::string(n.size() < 2 ? 2 - n.size() : 0, '0') + n;
}

void GroundRect(StreetMeshBuilder& bld, double x0, double x1, double y0, double y1, std::uint16_t m,
                std::uint32_t obj) {
  bld.Quad({x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}, m, obj);
}

/// A leaf: a small square with a random orientation.
void Leaf(StreetMeshBuilder& bld, const Vector3d& c, double size_m, std::uint16_t m, std::uint32_t obj,
          street_random::Rng& rng) {
  Vector3d n(rng.Normal(), rng.Normal(), rng.Normal());
  n.normalize();
  const Vector3d helper = std::abs(n.z()) < 0.9 ? Vector3d::UnitZ() : Vector3d::UnitX();
  const Vector3d e1 = n.cross(helper).normalized() * (0.5 * size_m), e2 = n.cross(e1);
  bld.Quad(c - e1 - e2, c + e1 - e2, c + e1 + e2, c - e1 + e2, m, obj);
}

}  // namespace

bool InCrossStreet(const StreetSceneOptions& o, double y, double margin_m) {
  return o.crossroads && std::abs(y) < 0.5 * o.cross_street_width_m + margin_m;
}

void AddGround(StreetMeshBuilder& bld, const StreetSceneOptions& o) {
  const std::uint32_t obj = bld.Object("ground");
  const std::uint16_t road = bld.Material("road", MaterialKind::kRoad, Eigen::Vector3f(0.09f, 0.09f, 0.1f));
  const std::uint16_t walk = bld.Material("sidewalk", MaterialKind::kSidewalk, Eigen::Vector3f(0.3f, 0.29f, 0.27f));
  const double r = RoadHalf(o), gx = 0.5 * o.street_width_m + o.max_building_depth_m + 90.0;
  const double gy = 0.5 * o.street_length_m + 90.0;
  GroundRect(bld, -r, r, -gy, gy, road, obj);
  if (!o.crossroads) {
    GroundRect(bld, -gx, -r, -gy, gy, walk, obj);
    GroundRect(bld, r, gx, -gy, gy, walk, obj);
    return;
  }
  const double c = 0.5 * o.cross_street_width_m - o.sidewalk_width_m;
  for (const double sign : {-1.0, 1.0}) {
    const double xa = sign < 0 ? -gx : r, xb = sign < 0 ? -r : gx;
    GroundRect(bld, xa, xb, -gy, -c, walk, obj);
    GroundRect(bld, xa, xb, -c, c, road, obj);
    GroundRect(bld, xa, xb, c, gy, walk, obj);
  }
}

void AddTrees(StreetMeshBuilder& bld, StreetScene& scene, street_random::Rng& rng) {
  const StreetSceneOptions& o = scene.options;
  const std::uint16_t bark = bld.Material("trunk", MaterialKind::kTrunk, Eigen::Vector3f(0.12f, 0.09f, 0.07f));
  const std::uint16_t leaf = bld.Material("leaf", MaterialKind::kLeaf, Eigen::Vector3f(0.06f, 0.14f, 0.04f));
  const double trunk_x = RoadHalf(o) + 0.9;
  const double radius = std::min(o.crown_radius_m, 0.5 * o.street_width_m - trunk_x - 0.5);
  if (o.trees <= 0 || radius < 1.0) return;
  const double spacing = o.street_length_m / o.trees;
  for (int i = 0; i < o.trees; ++i) {
    const double y = -0.5 * o.street_length_m + (i + 0.5) * spacing + rng.Uniform(-0.2, 0.2) * spacing;
    if (InCrossStreet(o, y, radius + 1.0)) continue;
    const double side = i % 2 ? 1.0 : -1.0;
    Tree t;
    t.crown_radius_m = radius * rng.Uniform(0.85, 1.0);
    t.trunk_height_m = 2.6 + 0.4 * t.crown_radius_m;
    t.trunk_enu = Eigen::Vector2d(side * trunk_x, y);
    t.crown_centre_enu = Vector3d(side * trunk_x, y, t.trunk_height_m + 0.85 * t.crown_radius_m);
    const std::uint32_t obj = bld.Object(Numbered("tree", i));
    bld.Prism(t.trunk_enu, 0.17, 0.0, t.crown_centre_enu.z(), 7, bark, obj);
    const int leaves =
        static_cast<int>(std::lround(o.leaves_per_m3 * 4.0 / 3.0 * std::numbers::pi * std::pow(t.crown_radius_m, 3)));
    for (int k = 0; k < leaves;) {
      const Vector3d d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
      if (d.squaredNorm() > 1.0) continue;
      Leaf(bld, t.crown_centre_enu + t.crown_radius_m * d, o.leaf_size_m, leaf, obj, rng);
      ++k;
    }
    scene.trees.push_back(t);
  }
}

void AddCars(StreetMeshBuilder& bld, const StreetSceneOptions& o, street_random::Rng& rng) {
  const double r = RoadHalf(o);
  std::vector<double> sides;
  if (r >= 4.5)
    sides = {-1.0, 1.0};
  else if (r >= 3.0)
    sides = {-1.0};
  if (sides.empty() || o.cars <= 0) return;
  const Eigen::Vector3f palette[] = {{0.6f, 0.05f, 0.04f},  {0.05f, 0.08f, 0.3f}, {0.7f, 0.7f, 0.72f},
                                     {0.03f, 0.03f, 0.03f}, {0.4f, 0.4f, 0.42f},  {0.8f, 0.8f, 0.78f}};
  std::vector<std::uint16_t> paint;
  for (int p = 0; p < 6; ++p) paint.push_back(bld.Material(Numbered("car_paint", p), MaterialKind::kCar, palette[p]));
  const std::uint16_t tyre = bld.Material("car_tyre", MaterialKind::kCar, Eigen::Vector3f::Constant(0.04f));
  std::vector<Eigen::Vector2d> placed;  // (x, y) of parked cars
  for (int i = 0, tries = 0; i < o.cars && tries < 50 * o.cars; ++tries) {
    const double side = sides[rng.UniformInt(0, static_cast<int>(sides.size()) - 1)];
    const double y = rng.Uniform(-0.5 * o.street_length_m + 4, 0.5 * o.street_length_m - 4);
    const double x = side * (r - 1.15);
    if (InCrossStreet(o, y, 6.0)) continue;
    bool clash = false;
    for (const auto& p : placed) clash = clash || (p.x() == x && std::abs(p.y() - y) < 5.6);
    if (clash) continue;
    placed.emplace_back(x, y);
    const std::uint32_t obj = bld.Object(Numbered("car", i));
    const std::uint16_t m = paint[rng.UniformInt(0, 5)];
    bld.Box({x - 0.9, y - 2.2, 0.32}, {x + 0.9, y + 2.2, 1.0}, m, obj);
    bld.Box({x - 0.8, y - 1.3, 1.0}, {x + 0.8, y + 0.9, 1.48}, m, obj);
    for (const double wx : {-0.8, 0.8})
      for (const double wy : {-1.4, 1.4})
        bld.Box({x + wx - 0.12, y + wy - 0.32, 0}, {x + wx + 0.12, y + wy + 0.32, 0.64}, tyre, obj, false);
    ++i;
  }
}

void AddLampPosts(StreetMeshBuilder& bld, const StreetSceneOptions& o) {
  if (o.lamp_posts <= 0) return;
  const std::uint16_t metal = bld.Material("lamp_post", MaterialKind::kPole, Eigen::Vector3f(0.15f, 0.16f, 0.15f));
  const double x = RoadHalf(o) + 0.45, spacing = o.street_length_m / o.lamp_posts;
  for (int i = 0; i < o.lamp_posts; ++i) {
    const double y = -0.5 * o.street_length_m + i * spacing + 0.1 * spacing;
    if (InCrossStreet(o, y, 1.0)) continue;
    const double side = i % 2 ? -1.0 : 1.0;
    const std::uint32_t obj = bld.Object(Numbered("lamp_post", i));
    bld.Prism({side * x, y}, 0.09, 0.0, 7.0, 8, metal, obj);
    bld.Beam({side * x, y, 6.9}, {side * (x - 1.6), y, 7.15}, 0.08, metal, obj);
    bld.Box({side * (x - 1.75) - 0.25, y - 0.15, 6.95}, {side * (x - 1.75) + 0.25, y + 0.15, 7.2}, metal, obj);
  }
}

void AddCables(StreetMeshBuilder& bld, const StreetSceneOptions& o, street_random::Rng& rng) {
  if (o.cables <= 0) return;
  const std::uint16_t m = bld.Material("cable", MaterialKind::kCable, Eigen::Vector3f::Constant(0.03f));
  const double half = 0.5 * o.street_width_m, sag = 0.35;
  for (int i = 0; i < o.cables; ++i) {
    double y = 0;
    do y = rng.Uniform(-0.4, 0.4) * o.street_length_m;
    while (InCrossStreet(o, y, 2.0));
    const double z = rng.Uniform(6.5, 9.0);
    const std::uint32_t obj = bld.Object(Numbered("cable", i));
    const int segments = 6;
    for (int s = 0; s < segments; ++s) {
      const double a = -1.0 + 2.0 * s / segments, b = -1.0 + 2.0 * (s + 1) / segments;
      bld.Beam({a * half, y, z - sag * (1 - a * a)}, {b * half, y, z - sag * (1 - b * b)}, 0.03, m, obj);
    }
  }
}

void AddCrane(StreetMeshBuilder& bld, const StreetSceneOptions& o) {
  if (!o.crane) return;
  const std::uint16_t m = bld.Material("crane", MaterialKind::kCrane, Eigen::Vector3f(0.75f, 0.6f, 0.08f));
  const std::uint32_t obj = bld.Object("crane");
  const double x = -(0.5 * o.street_width_m + o.max_building_depth_m + 9.0), y = 0.22 * o.street_length_m;
  const double top = std::max(45.0, o.max_building_height_m + 10.0);
  bld.Beam({x, y, 0}, {x, y, top}, 1.6, m, obj);
  bld.Beam({x - 12.0, y, top - 1.0}, {2.0, y, top - 1.0}, 1.2, m, obj);
  bld.Box({x - 12.0, y - 1.2, top - 3.5}, {x - 8.0, y + 1.2, top - 1.6}, m, obj);
  const double hook_x = 0.5 * (x + 2.0);  // the hook rope halfway along the jib
  bld.Beam({hook_x, y, top - 1.6}, {hook_x, y, top - 14.0}, 0.05, m, obj);
}

}  // namespace skydome
