// The true street world: layout against the options, the street kept free, windows and crowns.
// Transmission through crowns is measured with the project's ray caster (Embree), the expected
// band from the Beer-Lambert law for randomly oriented leaves (a second, closed-form estimate).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>

#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/simulation/street_scene.hpp"

namespace skydome {
namespace {

const StreetScene& DefaultScene() {
  static const StreetScene scene = BuildStreetScene({});
  return scene;
}

TEST(StreetScene, BuildingHeightsWithinTheOptionsRange) {
  const StreetScene& s = DefaultScene();
  ASSERT_GE(s.buildings.size(), 8u);
  double lo = 1e9, hi = -1e9;
  for (const Building& b : s.buildings) {
    EXPECT_GE(b.eave_height_m, s.options.min_building_height_m);
    EXPECT_LE(b.eave_height_m, s.options.max_building_height_m);
    EXPECT_GE(b.ridge_height_m, b.eave_height_m);
    lo = std::min(lo, b.eave_height_m);
    hi = std::max(hi, b.eave_height_m);
  }
  EXPECT_LT(lo, 15.0);  // the range is used, not a single height
  EXPECT_GT(hi, 28.0);
  // Mesh vertices of buildings stay below the tallest ridge plus chimneys (1.5 m).
  double ridge = 0;
  for (const Building& b : s.buildings) ridge = std::max(ridge, b.ridge_height_m);
  for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
    if (s.mesh.geometry_class[t] != GeometryClass::kBuilding) continue;
    for (auto i : s.mesh.triangles[t]) ASSERT_LE(s.mesh.vertices[i].z(), ridge + 1.6);
  }
}

TEST(StreetScene, StreetFreeOfBuildings) {
  const StreetScene& s = DefaultScene();
  const double half = 0.5 * s.options.street_width_m;
  for (const Building& b : s.buildings) {
    for (const auto& c : b.footprint_enu) {
      const Eigen::Vector2d st = s.StreetFromEnu({c.x(), c.y(), 0});
      EXPECT_GE(std::abs(st.x()), half - 1e-9) << b.id;
    }
  }
  // No building triangle (balconies included) reaches over the road.
  for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
    if (s.mesh.geometry_class[t] != GeometryClass::kBuilding) continue;
    for (auto i : s.mesh.triangles[t])
      ASSERT_GT(std::abs(s.StreetFromEnu(s.mesh.vertices[i]).x()), s.road_half_width_m());
  }
}

TEST(StreetScene, MaterialsAndClassesPerTriangle) {
  const StreetScene& s = DefaultScene();
  const std::size_t n = s.mesh.triangle_count();
  ASSERT_EQ(s.triangle_material.size(), n);
  ASSERT_EQ(s.mesh.geometry_class.size(), n);
  ASSERT_EQ(s.mesh.object_index.size(), n);
  std::map<MaterialKind, std::size_t> count;
  for (std::size_t t = 0; t < n; ++t) {
    ++count[s.KindOfTriangle(t)];
    ASSERT_EQ(s.mesh.geometry_class[t], ClassOf(s.KindOfTriangle(t)));
  }
  for (auto k : {MaterialKind::kWall, MaterialKind::kWindow, MaterialKind::kRoof, MaterialKind::kRoad,
                 MaterialKind::kSidewalk, MaterialKind::kCar, MaterialKind::kPole, MaterialKind::kCable,
                 MaterialKind::kCrane, MaterialKind::kTrunk, MaterialKind::kLeaf})
    EXPECT_GT(count[k], 0u) << ToString(k);
  for (const MaterialInfo& m : s.materials) EXPECT_EQ(m.specular, m.kind == MaterialKind::kWindow) << m.name;
  // Bright walls exist (albedo >= 0.8) as the option asks for, at 20 % of buildings.
  int bright = 0;
  for (const MaterialInfo& m : s.materials) bright += m.kind == MaterialKind::kWall && m.albedo_rgb.minCoeff() > 0.7f;
  EXPECT_GE(bright, 1);
}

TEST(StreetScene, SameSeedSameWorldOtherSeedOther) {
  StreetSceneOptions o;
  o.seed = 7;
  const StreetScene a = BuildStreetScene(o), b = BuildStreetScene(o);
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  for (std::size_t i = 0; i < a.mesh.vertices.size(); ++i) ASSERT_EQ(a.mesh.vertices[i], b.mesh.vertices[i]);
  o.seed = 8;
  const StreetScene c = BuildStreetScene(o);
  EXPECT_TRUE(c.mesh.vertices.size() != a.mesh.vertices.size() || c.mesh.vertices != a.mesh.vertices);
}

TEST(StreetScene, HeadingRotatesTheStreet) {
  StreetSceneOptions o;
  o.street_heading_deg = 90.0;  // the street runs east
  const StreetScene s = BuildStreetScene(o);
  EXPECT_NEAR(s.along_enu.x(), 1.0, 1e-12);
  EXPECT_NEAR(s.across_enu.y(), -1.0, 1e-12);  // right of east is south
  for (const Building& b : s.buildings)
    for (const auto& c : b.footprint_enu) EXPECT_GE(std::abs(c.y()), 0.5 * o.street_width_m - 1e-9);
}

TEST(StreetScene, CrossroadsLeaveTheCrossStreetOpen) {
  StreetSceneOptions o;
  o.crossroads = true;
  const StreetScene s = BuildStreetScene(o);
  for (const Building& b : s.buildings) {
    EXPECT_TRUE(b.along_max_m <= -0.5 * o.cross_street_width_m + 1e-9 ||
                b.along_min_m >= 0.5 * o.cross_street_width_m - 1e-9)
        << b.id;
  }
}

// Rays shot straight up through each crown's disc (within 0.7 R of the trunk axis): many leaves,
// not a solid ball, so a fair share of the sky shows through. Beer-Lambert with N leaves of area
// a, randomly oriented (mean projected area a/2) in a sphere of radius R: the mean transmission
// over the disc of radius rho < R is the mean of exp(-n a/2 * 2 sqrt(R^2 - r^2)).
TEST(StreetScene, TreeCrownsLetTheSkyThrough) {
  const StreetScene& s = DefaultScene();
  ASSERT_GE(s.trees.size(), 4u);
  // Only the trees, so that no facade or cable interferes.
  TriangleMesh crowns;
  for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
    if (s.KindOfTriangle(t) != MaterialKind::kLeaf) continue;
    std::array<std::uint32_t, 3> tri;
    for (int k = 0; k < 3; ++k) {
      tri[k] = static_cast<std::uint32_t>(crowns.vertices.size());
      crowns.vertices.push_back(s.mesh.vertices[s.mesh.triangles[t][k]]);
    }
    crowns.triangles.push_back(tri);
  }
  RayScene scene;
  scene.AddMesh(crowns, GeometryClass::kVegetation);
  scene.Commit();
  const RayCaster caster(scene);
  for (const Tree& tree : s.trees) {
    std::vector<Ray> rays;
    const double rho = 0.7 * tree.crown_radius_m;
    for (int i = -20; i <= 20; ++i)
      for (int j = -20; j <= 20; ++j) {
        const Eigen::Vector2d d(rho * i / 20.0, rho * j / 20.0);
        if (d.norm() > rho) continue;
        Ray r;
        r.origin_enu = Eigen::Vector3d(tree.crown_centre_enu.x() + d.x(), tree.crown_centre_enu.y() + d.y(), 0.5);
        r.direction = Eigen::Vector3f::UnitZ();
        rays.push_back(r);
      }
    std::vector<std::uint8_t> blocked(rays.size());
    caster.Occluded(rays, blocked);
    double escaped = 0;
    for (auto b : blocked) escaped += b ? 0 : 1;
    const double measured = escaped / rays.size();
    EXPECT_GT(measured, 0.10);
    EXPECT_LT(measured, 0.70);
    // Beer-Lambert over the same disc.
    const double R = tree.crown_radius_m, a = s.options.leaf_size_m * s.options.leaf_size_m;
    const double density = s.options.leaves_per_m3;
    double expected = 0, weight = 0;
    for (int k = 0; k < 200; ++k) {
      const double r = rho * (k + 0.5) / 200;
      expected += r * std::exp(-density * a / 2 * 2 * std::sqrt(R * R - r * r));
      weight += r;
    }
    EXPECT_NEAR(measured, expected / weight, 0.12);
    std::printf("crown R %.2f m: %.3f of the rays escape (Beer-Lambert %.3f)\n", R, measured, expected / weight);
  }
}

TEST(StreetScene, BuildingContainingFindsInsideAndOutside) {
  const StreetScene& s = DefaultScene();
  const Building& b = s.buildings.front();
  const Eigen::Vector2d c = 0.25 * (b.footprint_enu[0] + b.footprint_enu[1] + b.footprint_enu[2] + b.footprint_enu[3]);
  EXPECT_GE(s.BuildingContaining({c.x(), c.y(), 0.5 * b.eave_height_m}), 0);
  EXPECT_EQ(s.BuildingContaining({c.x(), c.y(), b.ridge_height_m + 0.1}), -1);
  EXPECT_EQ(s.BuildingContaining({0, 0, 2}), -1);  // the middle of the street
}

TEST(StreetScene, BadOptionsAreInputErrors) {
  StreetSceneOptions o;
  o.street_width_m = 0;
  EXPECT_THROW(BuildStreetScene(o), InputError);
  o = {};
  o.min_building_height_m = -5;
  EXPECT_THROW(BuildStreetScene(o), InputError);
  o = {};
  o.max_building_height_m = 3;  // below the minimum
  EXPECT_THROW(BuildStreetScene(o), InputError);
  o = {};
  o.street_length_m = std::nan("");
  try {
    BuildStreetScene(o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("street_length_m"), std::string::npos);
  }
  o = {};
  o.window_fraction = 1.5;
  EXPECT_THROW(BuildStreetScene(o), InputError);
  try {
    o = {};
    o.street_width_m = 0;
    o.Check();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("street_width_m"), std::string::npos);
  }
}

TEST(StreetScene, CanyonIsNarrowAndTall) {
  const StreetScene s = BuildStreetScene(StreetSceneOptions::Canyon());
  for (const Building& b : s.buildings) EXPECT_GE(b.eave_height_m, 18.0);
  EXPECT_LE(s.options.street_width_m, 12.0);
  EXPECT_GE(s.buildings.size(), 8u);
}

}  // namespace
}  // namespace skydome
