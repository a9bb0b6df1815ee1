// The glass-facades preset: curtain walls whose glass area is known in closed form from the cell
// grid, and a glass reflectance tied to Fresnel's equations (clear glass) and to the stated range
// of coated solar-control glass. The renderer's Schlick mirror at that reflectance is checked in
// test_renderer.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "skydome/core/error.hpp"
#include "skydome/simulation/street_scene.hpp"
#include "skydome/simulation/synth_presets.hpp"

namespace skydome {
namespace {

double TriangleArea(const TriangleMesh& m, std::size_t t) {
  const auto& v = m.triangles[t];
  return 0.5 * (m.vertices[v[1]] - m.vertices[v[0]]).cross(m.vertices[v[2]] - m.vertices[v[0]]).norm();
}

/// Glass area per building id, from the mesh.
std::map<std::string, double> GlassAreaByBuilding(const StreetScene& s) {
  std::map<std::string, double> area;
  for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
    if (s.KindOfTriangle(t) != MaterialKind::kWindow) continue;
    area[s.mesh.object_ids[s.mesh.object_index[t]]] += TriangleArea(s.mesh, t);
  }
  return area;
}

/// A curtain wall of length L and height h: n_b = round(L / bay) bays and n_f = round(h / floor)
/// floors, each cell glass but for a mullion m each side and a spandrel s above and below, so the
/// glass is (L - 2 m n_b)(h - 2 s n_f).
double CurtainGlassArea(double length_m, double height_m, const StreetSceneOptions& o) {
  const double bays = std::max(1.0, double(std::lround(length_m / o.bay_width_m)));
  const double floors = std::max(1.0, double(std::lround(height_m / o.floor_height_m)));
  return (length_m - 2 * o.curtain_mullion_m * bays) * (height_m - 2 * o.curtain_spandrel_m * floors);
}

TEST(GlassFacades, CurtainWallsAreGlassButForMullionsAndSpandrels) {
  StreetSceneOptions o = StreetSceneOptions::GlassFacades();
  o.curtain_wall_probability = 1.0;  // every building: each one's glass is known
  const StreetScene s = BuildStreetScene(o);
  const auto glass = GlassAreaByBuilding(s);
  ASSERT_GE(s.buildings.size(), 8u);
  for (const Building& b : s.buildings) {
    double expected = 0, facade = 0;
    for (int i = 0; i < 4; ++i) {
      const double length = (b.footprint_enu[(i + 1) % 4] - b.footprint_enu[i]).norm();
      expected += CurtainGlassArea(length, b.eave_height_m, o);
      facade += length * b.eave_height_m;
    }
    ASSERT_TRUE(glass.count(b.id)) << b.id;
    EXPECT_NEAR(glass.at(b.id), expected, 1e-6 * expected) << b.id;
    // "Most of each facade glass": a 2.7 m bay less 0.12 m, a 3.1 m floor less 0.8 m, ~71 %.
    EXPECT_GT(glass.at(b.id) / facade, 0.65) << b.id;
    EXPECT_LT(glass.at(b.id) / facade, 0.78) << b.id;
  }
  // No balconies on a curtain wall: nothing of a building stands out of its footprint but the
  // mullions' face, which is the footprint itself (the glass is recessed behind it).
  for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
    if (s.mesh.geometry_class[t] != GeometryClass::kBuilding) continue;
    for (auto i : s.mesh.triangles[t]) {
      const Eigen::Vector3d p = s.mesh.vertices[i];
      bool inside = false;
      for (const Building& b : s.buildings) {
        const Eigen::Vector2d st = s.StreetFromEnu(p);
        const Eigen::Vector2d c0 = s.StreetFromEnu({b.footprint_enu[0].x(), b.footprint_enu[0].y(), 0});
        const Eigen::Vector2d c2 = s.StreetFromEnu({b.footprint_enu[2].x(), b.footprint_enu[2].y(), 0});
        const double x0 = std::min(c0.x(), c2.x()), x1 = std::max(c0.x(), c2.x());
        const double y0 = std::min(c0.y(), c2.y()), y1 = std::max(c0.y(), c2.y());
        inside |= st.x() > x0 - 1e-6 && st.x() < x1 + 1e-6 && st.y() > y0 - 1e-6 && st.y() < y1 + 1e-6;
      }
      ASSERT_TRUE(inside) << "a building vertex outside every footprint: " << p.transpose();
    }
  }
}

TEST(GlassFacades, NoCurtainWallsLeaveThePunchedWindows) {
  StreetSceneOptions o = StreetSceneOptions::GlassFacades();
  o.curtain_wall_probability = 0.0;
  const StreetScene s = BuildStreetScene(o);
  const auto glass = GlassAreaByBuilding(s);
  for (const Building& b : s.buildings) {
    double facade = 0;
    for (int i = 0; i < 4; ++i) facade += (b.footprint_enu[(i + 1) % 4] - b.footprint_enu[i]).norm() * b.eave_height_m;
    // A punched window is 56 % of its bay by at most 1 - 0.9 m - 0.45 m of its floor (under 3.9 m:
    // floor = height / round(height / 3.1)), 37 % of a cell.
    const double share = glass.count(b.id) ? glass.at(b.id) / facade : 0.0;
    EXPECT_LT(share, 0.4) << b.id;
  }
}

TEST(GlassFacades, PresetParameters) {
  const SynthOptions clear = SynthOptions::FromPreset("clear");
  const SynthOptions glass = SynthOptions::FromPreset("glass-facades", SynthSize::kSmall, 7);
  EXPECT_NO_THROW(glass.Check());
  EXPECT_EQ(glass.preset, "glass-facades");
  EXPECT_DOUBLE_EQ(glass.street.curtain_wall_probability, 0.8);
  EXPECT_DOUBLE_EQ(clear.street.curtain_wall_probability, 0.0);
  EXPECT_GE(glass.street.min_wall_albedo, 0.55);  // light walls
  EXPECT_GT(glass.street.bright_wall_probability, clear.street.bright_wall_probability);
  // Everything else is the clear preset's: the street's heading, the sky, the sensor, the time.
  EXPECT_DOUBLE_EQ(glass.street.street_heading_deg, clear.street.street_heading_deg);
  EXPECT_DOUBLE_EQ(glass.street.street_width_m, clear.street.street_width_m);
  EXPECT_FALSE(glass.sky.clouds.has_value());
  EXPECT_EQ(glass.time.unix_seconds, clear.time.unix_seconds);
  EXPECT_EQ(glass.sensor.radiance_to_electrons, clear.sensor.radiance_to_electrons);
  // Reflective coated glass: outside visible reflectance 0.2-0.45 as glazing makers state it.
  EXPECT_GE(glass.window_normal_reflectance, 0.2);
  EXPECT_LE(glass.window_normal_reflectance, 0.45);
}

TEST(GlassFacades, ClearGlassReflectanceIsDoubleGlazingByFresnel) {
  // Clear float glass, n = 1.52: one face reflects ((n - 1) / (n + 1))^2 = 0.0426 at normal
  // incidence; a pane, with its interreflections, 2 R / (1 + R) = 0.0817; two panes (a double-
  // glazed unit) R1 + T1^2 R2 / (1 - R1 R2), T1 = 1 - R1 (no absorption): 0.151. The default
  // window of the other presets is that unit; the coated glass more than doubles it.
  const double n = 1.52, face = std::pow((n - 1) / (n + 1), 2);
  const double pane = 2 * face / (1 + face);
  const double unit = pane + (1 - pane) * (1 - pane) * pane / (1 - pane * pane);
  EXPECT_NEAR(face, 0.0426, 1e-4);
  EXPECT_NEAR(unit, 0.151, 1e-3);
  EXPECT_NEAR(SynthOptions::FromPreset("clear").window_normal_reflectance, unit, 0.005);
  EXPECT_GT(SynthOptions::FromPreset("glass-facades").window_normal_reflectance, 2 * unit);
}

TEST(GlassFacades, BadCurtainOptionsAreInputErrors) {
  StreetSceneOptions o = StreetSceneOptions::GlassFacades();
  o.curtain_wall_probability = 1.5;
  EXPECT_THROW(o.Check(), InputError);
  o = StreetSceneOptions::GlassFacades();
  o.curtain_mullion_m = 0.7;  // 1.4 m of a 2.7 m bay: less than half glass
  EXPECT_THROW(o.Check(), InputError);
  o = StreetSceneOptions::GlassFacades();
  o.curtain_spandrel_m = -0.1;
  EXPECT_THROW(o.Check(), InputError);
  SynthOptions so = SynthOptions::FromPreset("glass-facades");
  so.window_normal_reflectance = 1.2;
  try {
    so.Check();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("window_normal_reflectance"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skydome
