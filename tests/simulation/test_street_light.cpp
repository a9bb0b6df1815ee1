// The light simulation (street_light.hpp) against closed forms: a plane under a uniform dome and a
// sun, a black plate's shadow, a probe over a plane (0 vs 1 interreflection), an infinite wall on
// an infinite ground (the series of 0, 1, 2 interreflections); linearity in the dome with common
// random numbers; determinism; the probes on the synthetic fixture checked by an independent shadow
// ray; bad inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/lidar/ray_scene.hpp"
#include "skydome/simulation/street_light.hpp"
#include "skydome/simulation/street_scene.hpp"
#include "skydome/simulation/synth_presets.hpp"
#include "support/scratch.hpp"

namespace {

namespace fs = std::filesystem;
using namespace skydome;
using nlohmann::json;
using skydome::test::MessageOf;

constexpr double kPi = std::numbers::pi;
const fs::path kFixture = fs::path(SKYDOME_BINARY_DIR) / "fixtures" / "clear_small";

/// A dome of one radiance above the horizon (rows of latitude >= 0), zero below.
Dome UniformDome(const Eigen::Vector3d& l, int height = 64) {
  Dome d(DomeGrid::FromHeight(height));
  for (int y = 0; y < height; ++y) {
    if (d.grid.LatitudeRad(y) < 0) continue;
    for (int x = 0; x < d.grid.width_px; ++x) d.Set(x, y, l.cast<float>());
  }
  return d;
}

/// A dome that varies with the direction: brighter towards the zenith and the east.
Dome GradientDome(int height = 64) {
  Dome d(DomeGrid::FromHeight(height));
  for (int y = 0; y < height; ++y) {
    if (d.grid.LatitudeRad(y) < 0) continue;
    for (int x = 0; x < d.grid.width_px; ++x) {
      const Eigen::Vector3d dir = d.grid.DirectionEnu(x, y);
      d.Set(x, y, Eigen::Vector3f(float(0.1 + dir.z()), float(0.2 + 0.1 * dir.x()), float(0.05 + 0.05 * dir.y())));
    }
  }
  return d;
}

/// Adds the quad a, b, c, d (counter-clockwise seen from its front) with material m.
void AddQuad(LightWorld& w, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
             const Eigen::Vector3d& d, std::uint16_t m) {
  const auto base = std::uint32_t(w.mesh.vertices.size());
  for (const auto& v : {a, b, c, d}) w.mesh.vertices.push_back(v);
  w.mesh.triangles.push_back({base, base + 1, base + 2});
  w.mesh.triangles.push_back({base, base + 2, base + 3});
  w.triangle_material.push_back(m);
  w.triangle_material.push_back(m);
}

MaterialInfo Grey(double a, const std::string& name = "grey") {
  MaterialInfo m;
  m.name = name;
  m.albedo_rgb = Eigen::Vector3f::Constant(float(a));
  return m;
}

/// A horizontal square of half-side h at z = 0, albedo a (material 0).
LightWorld PlaneWorld(double a, double h = 1000) {
  LightWorld w;
  w.materials.push_back(Grey(a, "plane"));
  AddQuad(w, {-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}, 0);
  return w;
}

LightProbe Probe(const std::string& name, const Eigen::Vector3d& p, const Eigen::Vector3d& n, double albedo) {
  LightProbe q;
  q.name = name;
  q.position_enu = p;
  q.normal_enu = n;
  q.albedo_rgb = Eigen::Vector3d::Constant(albedo);
  return q;
}

Eigen::Vector3d SunAtZenithAngle(double z_deg, double azimuth_deg = 120) {
  const double z = z_deg * kPi / 180, a = azimuth_deg * kPi / 180;
  return {std::sin(z) * std::sin(a), std::sin(z) * std::cos(a), std::cos(z)};
}

StreetLightOptions Options(int paths = 1 << 14) {
  StreetLightOptions o;
  o.paths_per_probe = paths;
  o.batches = 32;
  return o;
}

TEST(StreetLight, PlaneUnderUniformDomeReflectsRhoL) {
  const double rho = 0.7;
  const Eigen::Vector3d l(0.3, 0.5, 0.9);
  LightWorld w = PlaneWorld(rho);
  for (const int k : {0, 1, 2, 4}) {
    StreetLightOptions o = Options();
    o.interreflections = k;
    o.sun_exclusion_deg = 0;
    const auto r = SimulateLight(w, {Probe("P", {3, -2, 0}, {0, 0, 1}, rho)}, {{"u", UniformDome(l), {1, 1, 1}, ""}}, o);
    const auto& d = r.probes[0].domes[0];
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(d.radiance_rgb[c], rho * l[c], 1e-6 * l[c]) << k << " " << c;
    EXPECT_LT(d.standard_error_rgb.maxCoeff(), 1e-9);
  }
}

TEST(StreetLight, SunAddsRhoECosZOverPiAndTheExclusionConeItsShare) {
  const double rho = 0.4, l = 0.05, e = 1.3, z_deg = 43, alpha_deg = 3;
  LightWorld w = PlaneWorld(rho);
  w.sun_direction_enu = SunAtZenithAngle(z_deg);
  w.sun_irradiance_rgb = Eigen::Vector3d::Constant(e);
  StreetLightOptions o = Options(1 << 16);
  o.sun_exclusion_deg = alpha_deg;
  const auto r = SimulateLight(w, {Probe("P", {0, 0, 0}, {0, 0, 1}, rho)},
                               {{"u", UniformDome(Eigen::Vector3d::Constant(l)), {1, 1, 1}, ""}}, o);
  // The cosine-weighted integral over a cap of half-angle a about s, wholly above the horizon, is
  // pi sin^2(a) (n . s): the cap's share of the sky's pi L.
  const double cz = std::cos(z_deg * kPi / 180), sa = std::sin(alpha_deg * kPi / 180);
  const double expected = rho * l * (1 - cz * sa * sa) + rho * e * cz / kPi;
  const auto& d = r.probes[0].domes[0];
  EXPECT_NEAR(d.radiance_rgb.x(), expected, 5 * d.standard_error_rgb.x() + 1e-9);
  EXPECT_NEAR(r.probes[0].sun_part_rgb.x(), rho * e * cz / kPi, 1e-9);
  EXPECT_LT(d.standard_error_rgb.x(), 1e-3 * expected);
}

TEST(StreetLight, BlackPlateShadowsOneProbeOnly) {
  const double rho = 0.5, e = 2.0, z_deg = 30;
  LightWorld w = PlaneWorld(rho);
  w.materials.push_back(Grey(0.0, "black plate"));
  w.sun_direction_enu = SunAtZenithAngle(z_deg);
  w.sun_irradiance_rgb = Eigen::Vector3d::Constant(e);
  const Eigen::Vector3d b(40, 0, 0);
  const Eigen::Vector3d c = b + w.sun_direction_enu * (5.0 / w.sun_direction_enu.z());  // plate centre at z = 5
  AddQuad(w, c + Eigen::Vector3d(-2, -2, 0), c + Eigen::Vector3d(2, -2, 0), c + Eigen::Vector3d(2, 2, 0),
          c + Eigen::Vector3d(-2, 2, 0), 1);
  const auto r = SimulateLight(w, {Probe("A", {-40, 0, 0}, {0, 0, 1}, rho), Probe("B", b, {0, 0, 1}, rho)},
                               {{"black sky", UniformDome(Eigen::Vector3d::Zero()), {1, 1, 1}, ""}}, Options());
  EXPECT_NEAR(r.probes[0].domes[0].radiance_rgb.x(), rho * e * std::cos(z_deg * kPi / 180) / kPi, 1e-9);
  EXPECT_EQ(r.probes[1].domes[0].radiance_rgb.x(), 0.0);
}

TEST(StreetLight, ProbeFacingDownSeesTheLitPlaneFromOneInterreflection) {
  // A probe at 2 m facing down sees only the plane, whose radiance is rho_g (L + E cos z / pi).
  const double rho_g = 0.6, rho_p = 0.8, l = 0.1, e = 1.5, z_deg = 50;
  LightWorld w = PlaneWorld(rho_g);
  w.sun_direction_enu = SunAtZenithAngle(z_deg);
  w.sun_irradiance_rgb = Eigen::Vector3d::Constant(e);
  const double ground = rho_g * (l + e * std::cos(z_deg * kPi / 180) / kPi);
  for (const int k : {0, 1, 2}) {
    StreetLightOptions o = Options();
    o.interreflections = k;
    o.sun_exclusion_deg = 0;
    const auto r = SimulateLight(w, {Probe("P", {0, 0, 2}, {0, 0, -1}, rho_p)},
                                 {{"u", UniformDome(Eigen::Vector3d::Constant(l)), {1, 1, 1}, ""}}, o);
    EXPECT_NEAR(r.probes[0].domes[0].radiance_rgb.x(), k == 0 ? 0.0 : rho_p * ground, 1e-6) << k;
  }
}

TEST(StreetLight, WallOnGroundGivesTheSeriesOfInterreflections) {
  // An "infinite" wall (x = 0, facing +x) on an "infinite" ground (x > 0): every wall point sees
  // half sky and half ground, every ground point half sky and half wall, so with up to K
  // interreflections a ground point's radiance is G_K = rho_g (L/2 + W_{K-1}/2), W_K = rho_w (L/2
  // + G_{K-1}/2), W_-1 = G_-1 = 0.
  // Finite planes: from a probe at distance d of a wall of height h, the sky over the wall's top
  // is a wedge of cosine-weighted share ~ d / (2 h) (6e-5 here), within the tolerance.
  const double rho_g = 0.5, rho_w = 0.8, l = 1.0, h = 2000;
  LightWorld w;
  w.materials = {Grey(rho_g, "ground"), Grey(rho_w, "wall")};
  AddQuad(w, {0, -h, 0}, {h, -h, 0}, {h, h, 0}, {0, h, 0}, 0);
  AddQuad(w, {0, -h, 0}, {0, h, 0}, {0, h, h}, {0, -h, h}, 1);
  double g = 0, wall = 0;
  for (const int k : {0, 1, 2}) {
    const double g_k = rho_g * (l / 2 + wall / 2), w_k = rho_w * (l / 2 + g / 2);
    g = g_k;
    wall = w_k;
    StreetLightOptions o = Options(1 << 16);
    o.interreflections = k;
    o.sun_exclusion_deg = 0;
    const auto r = SimulateLight(w, {Probe("P", {0.25, 0, 0}, {0, 0, 1}, rho_g)},
                                 {{"u", UniformDome(Eigen::Vector3d::Constant(l)), {1, 1, 1}, ""}}, o);
    const auto& d = r.probes[0].domes[0];
    EXPECT_NEAR(d.radiance_rgb.x(), g, 5 * d.standard_error_rgb.x() + 3e-4 * g) << k;
    EXPECT_LT(d.standard_error_rgb.x(), 0.01 * g) << k;
  }
}

/// A small street: ground, two facing walls, a lit and a shadowed probe.
LightWorld Canyon() {
  LightWorld w;
  w.materials = {Grey(0.3, "ground"), Grey(0.6, "wall")};
  AddQuad(w, {-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0}, 0);
  AddQuad(w, {-6, -50, 0}, {-6, 50, 0}, {-6, 50, 15}, {-6, -50, 15}, 1);
  AddQuad(w, {6, 50, 0}, {6, -50, 0}, {6, -50, 15}, {6, 50, 15}, 1);
  w.sun_direction_enu = SunAtZenithAngle(40, 90);  // from the east: the east wall shades the east side
  w.sun_irradiance_rgb = Eigen::Vector3d(1.3, 1.2, 1.0);
  return w;
}

std::vector<LightProbe> CanyonProbes() {
  return {Probe("A", {-5, 0, 0}, {0, 0, 1}, 0.3), Probe("B", {5, 0, 0}, {0, 0, 1}, 0.3)};
}

TEST(StreetLight, RadianceIsLinearInTheDomeWithCommonRandomNumbers) {
  const Dome d1 = UniformDome({0.05, 0.07, 0.1});
  const Dome d2 = GradientDome();
  Dome sum = d1;
  for (std::size_t i = 0; i < sum.rgb.size(); ++i) sum.rgb[i] = d1.rgb[i] + d2.rgb[i];
  Dome scaled = d1;
  for (auto& v : scaled.rgb) v *= 1.1f;
  LightWorld w = Canyon();
  w.sun_irradiance_rgb.setZero();  // sky light is all
  const auto r = SimulateLight(w, CanyonProbes(),
                               {{"d1", d1, {1, 1, 1}, ""},
                                {"d2", d2, {1, 1, 1}, ""},
                                {"sum", sum, {1, 1, 1}, ""},
                                {"same", d1, {1, 1, 1}, ""},
                                {"1.1", scaled, {1, 1, 1}, ""},
                                {"half x2", d1, {2, 2, 2}, ""}},
                               Options());
  for (const auto& p : r.probes) {
    const auto& d = p.domes;
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(d[2].radiance_rgb[c], d[0].radiance_rgb[c] + d[1].radiance_rgb[c], 1e-6 * d[2].radiance_rgb[c]);
      EXPECT_EQ(d[3].relative_difference_rgb[c], 0.0);  // the same dome: exactly 0
      EXPECT_EQ(d[3].relative_difference_se_rgb[c], 0.0);
      EXPECT_NEAR(d[4].relative_difference_rgb[c], 0.1, 1e-6);
      EXPECT_NEAR(d[5].relative_difference_rgb[c], 1.0, 1e-12);
      EXPECT_GT(d[0].standard_error_rgb[c], 0.0);  // the paths do carry noise; the differences do not
    }
  }
}

TEST(StreetLight, TenPercentBrighterDomeOnAPlaneIsTenPercentWithinTheError) {
  const Dome truth = GradientDome();
  Dome brighter = truth;
  for (auto& v : brighter.rgb) v *= 1.1f;
  const auto r = SimulateLight(PlaneWorld(0.5), {Probe("P", {0, 0, 0}, {0, 0, 1}, 0.5)},
                               {{"truth", truth, {1, 1, 1}, ""}, {"x1.1", brighter, {1, 1, 1}, ""}}, Options());
  const auto& d = r.probes[0].domes;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(d[1].radiance_rgb[c] / d[0].radiance_rgb[c], 1.1, 1e-6);
    EXPECT_NEAR(d[1].relative_difference_rgb[c], 0.1, 3 * d[1].relative_difference_se_rgb[c] + 1e-6);
  }
}

TEST(StreetLight, SameResultWhateverTheThreadCount) {
  const LightWorld w = Canyon();
  StreetLightOptions o = Options();
  o.threads = 1;
  const auto a = SimulateLight(w, CanyonProbes(), {{"g", GradientDome(), {1, 1, 1}, ""}}, o);
  o.threads = 2;
  const auto b = SimulateLight(w, CanyonProbes(), {{"g", GradientDome(), {1, 1, 1}, ""}}, o);
  for (std::size_t p = 0; p < 2; ++p) {
    EXPECT_EQ(a.probes[p].domes[0].radiance_rgb, b.probes[p].domes[0].radiance_rgb);
    EXPECT_EQ(a.probes[p].domes[0].standard_error_rgb, b.probes[p].domes[0].standard_error_rgb);
  }
  o.seed = 2;
  const auto c = SimulateLight(w, CanyonProbes(), {{"g", GradientDome(), {1, 1, 1}, ""}}, o);
  EXPECT_NE(a.probes[1].domes[0].radiance_rgb, c.probes[1].domes[0].radiance_rgb);
}

TEST(StreetLight, BadDomesOptionsAndProbesAreInputErrors) {
  const LightWorld w = PlaneWorld(0.5);
  const std::vector<LightProbe> p{Probe("P", {0, 0, 0}, {0, 0, 1}, 0.5)};
  Dome wrong = UniformDome(Eigen::Vector3d::Constant(0.1));
  wrong.grid.width_px = 100;
  EXPECT_NE(MessageOf([&] { SimulateLight(w, p, {{"bad", wrong, {1, 1, 1}, "bad.exr"}}, Options()); })
                .find("dome 'bad' (bad.exr): grid 100 x 64"),
            std::string::npos);
  Dome short_rgb = UniformDome(Eigen::Vector3d::Constant(0.1));
  short_rgb.rgb.pop_back();
  EXPECT_THROW(SimulateLight(w, p, {{"short", short_rgb, {1, 1, 1}, ""}}, Options()), InputError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(MessageOf([&] { SimulateLight(w, p, {{"f", UniformDome({1, 1, 1}), {1, nan, 1}, "x.exr"}}, Options()); })
                .find("relative_to_truth[1]"),
            std::string::npos);
  Dome negative = UniformDome(Eigen::Vector3d::Constant(0.1));
  negative.rgb[5] = -1;
  EXPECT_THROW(SimulateLight(w, p, {{"neg", negative, {1, 1, 1}, ""}}, Options()), InputError);
  EXPECT_THROW(SimulateLight(w, p, {}, Options()), InputError);
  StreetLightOptions o = Options();
  o.paths_per_probe = 1000;  // not a multiple of 32
  EXPECT_NE(MessageOf([&] { SimulateLight(w, p, {{"u", UniformDome({1, 1, 1}), {1, 1, 1}, ""}}, o); })
                .find("paths_per_probe"),
            std::string::npos);
  o = Options();
  o.interreflections = -1;
  EXPECT_THROW(SimulateLight(w, p, {{"u", UniformDome({1, 1, 1}), {1, 1, 1}, ""}}, o), InputError);
  EXPECT_THROW(SimulateLight(w, {Probe("P", {nan, 0, 0}, {0, 0, 1}, 0.5)}, {{"u", UniformDome({1, 1, 1}), {1, 1, 1}, ""}},
                             Options()),
               InputError);
}

// --- The synthetic fixture segment --------------------------------------------------------------

class StreetLightSegment : public skydome::test::ScratchFolderTest {
 protected:
  void SetUp() override {
    if (!fs::exists(kFixture / "truth" / "truth.json")) GTEST_SKIP() << "fixture " << kFixture << " not made (run ctest)";
    ScratchFolderTest::SetUp();
    std::ifstream f(kFixture / "truth" / "truth.json");
    truth_ = json::parse(f);
  }
  /// A copy of the fixture's truth files with truth.json edited.
  fs::path EditedCopy(const std::function<void(json&)>& edit) {
    const fs::path dir = Path("segment");
    fs::create_directories(dir / "truth");
    fs::copy_file(kFixture / "truth" / "dome.exr", dir / "truth" / "dome.exr");
    json t = truth_;
    edit(t);
    std::ofstream(dir / "truth" / "truth.json") << t.dump(1);
    return dir;
  }
  json truth_;
};

TEST_F(StreetLightSegment, WorldIsThePresetsStreetAndTheSunTruthJsons) {
  Eigen::Vector3d centre;
  Eigen::Vector2d axis;
  const LightWorld w = LoadSegmentLightWorld(kFixture, &centre, &axis);
  const StreetScene scene = BuildStreetScene(SynthOptions::FromPreset("clear", SynthSize::kSmall, 1).street);
  EXPECT_EQ(w.mesh.triangles.size(), scene.mesh.triangles.size());
  EXPECT_EQ(w.mesh.vertices.back(), scene.mesh.vertices.back());
  const auto& s = truth_["sun"]["direction_enu"];
  EXPECT_NEAR(w.sun_direction_enu.x(), s[0].get<double>(), 1e-12);
  EXPECT_NEAR(w.sun_irradiance_rgb.x(), truth_["sun"]["direct_irradiance_rgb"][0].get<double>(), 1e-12);
  // The centre is the truth dome's observer on the ground; the axis the preset's 20 deg heading.
  const auto& obs = truth_["dome"]["observer_enu"];
  EXPECT_NEAR(centre.x(), obs[0].get<double>(), 0.01);
  EXPECT_NEAR(centre.y(), obs[1].get<double>(), 0.01);
  EXPECT_NEAR(std::atan2(axis.x(), axis.y()) * 180 / kPi, 20.0, 1.0);  // the sway moves it by < 1 deg
}

TEST_F(StreetLightSegment, ProbesAreOneSunlitOneShadowedGroundPoint) {
  Eigen::Vector3d centre;
  Eigen::Vector2d axis;
  const LightWorld w = LoadSegmentLightWorld(kFixture, &centre, &axis);
  const auto probes = ChooseStreetProbes(w, centre, axis);
  ASSERT_EQ(probes.size(), 2u);
  // An independent shadow ray towards truth.json's sun from each probe.
  RayScene scene;
  scene.AddMesh(w.mesh, GeometryClass::kUnknown);
  scene.Commit();
  const RayCaster caster(scene);
  const auto& s = truth_["sun"]["direction_enu"];
  const Eigen::Vector3f sun(s[0].get<float>(), s[1].get<float>(), s[2].get<float>());
  std::vector<Ray> rays(2);
  for (int i = 0; i < 2; ++i) {
    rays[i].origin_enu = probes[i].position_enu + Eigen::Vector3d(0, 0, 0.01);
    rays[i].direction = sun;
  }
  std::vector<Hit> hits(2);
  caster.Intersect(rays, hits);
  EXPECT_TRUE(probes[0].sunlit);
  EXPECT_FALSE(hits[0].hit());
  EXPECT_FALSE(probes[1].sunlit);
  ASSERT_TRUE(hits[1].hit());
  EXPECT_EQ(ClassOf(w.materials[w.triangle_material[hits[1].primitive_id]].kind), GeometryClass::kBuilding);
  for (const auto& p : probes) {
    EXPECT_NEAR(p.position_enu.z(), 0.0, 1e-3) << p.name;  // on the ground
    EXPECT_GT(p.normal_enu.z(), 0.999) << p.name;
    EXPECT_LT(p.distance_to_centre_m, 30.0) << p.name;
    const auto m = std::find_if(w.materials.begin(), w.materials.end(),
                                [&](const MaterialInfo& x) { return x.name == p.material; });
    ASSERT_NE(m, w.materials.end()) << p.material;
    EXPECT_TRUE(m->kind == MaterialKind::kRoad || m->kind == MaterialKind::kSidewalk) << p.material;
    EXPECT_EQ(p.albedo_rgb, m->albedo_rgb.cast<double>()) << p.material;
  }
  // Deterministic.
  const auto again = ChooseStreetProbes(w, centre, axis, 1);
  EXPECT_EQ(again[0].position_enu, probes[0].position_enu);
  EXPECT_EQ(again[1].position_enu, probes[1].position_enu);
}

TEST_F(StreetLightSegment, FigureNineOnTheFixture) {
  NamedDome truth = LoadTruthDome(kFixture);
  const auto f = LoadRelativeToTruth(kFixture);
  EXPECT_NEAR(f[0], truth_["relative_to_truth"][0].get<double>(), 1e-18);
  // The truth dome as a dome of relative radiance: divided by the factor, multiplied back.
  NamedDome relative = truth;
  relative.name = "truth/f*f";
  for (std::size_t i = 0; i < relative.dome.rgb.size(); ++i) relative.dome.rgb[i] /= float(f[i % 3]);
  relative.to_truth_rgb = f;
  StreetLightOptions o;
  o.paths_per_probe = 1 << 15;
  const auto r = SimulateStreetLight(kFixture, {truth, relative}, o);
  ASSERT_EQ(r.probes.size(), 2u);
  for (const auto& p : r.probes) {
    ASSERT_EQ(p.domes.size(), 3u);
    EXPECT_EQ(p.domes[0].dome, "truth");
    EXPECT_EQ(p.domes[1].relative_difference_rgb, Eigen::Vector3d::Zero());
    EXPECT_NEAR(p.domes[2].relative_difference_rgb.x(), 0.0, 1e-6);
    EXPECT_LT(p.domes[0].standard_error_rgb.x(), 0.01 * p.domes[0].radiance_rgb.x()) << p.probe.name;
    EXPECT_GT(p.domes[0].radiance_rgb.x(), p.sun_part_rgb.x());
  }
  // The sunlit point is brighter; the shadowed one gets no direct sun but some sun light off the
  // facades (2 interreflections).
  EXPECT_GT(r.probes[0].domes[0].radiance_rgb.x(), r.probes[1].domes[0].radiance_rgb.x());
  EXPECT_GT(r.probes[1].sun_part_rgb.x(), 0.0);
  EXPECT_FALSE(FormatStreetLight(r).empty());
}

TEST_F(StreetLightSegment, BadSegmentsAreInputErrorsNamingTheFileAndKey) {
  EXPECT_NE(MessageOf([&] { LoadSegmentLightWorld(Path("nothing")); }).find("truth.json"), std::string::npos);
  const fs::path no_sun = EditedCopy([](json& t) { t["sun"].erase("direct_irradiance_rgb"); });
  EXPECT_NE(MessageOf([&] { LoadSegmentLightWorld(no_sun); }).find("sun.direct_irradiance_rgb"), std::string::npos);
  fs::remove_all(Path("segment"));
  const fs::path city = EditedCopy([](json& t) { t["options"]["city_file"] = "/nonexistent/model.gml"; });
  EXPECT_NE(MessageOf([&] { LoadSegmentLightWorld(city); }).find("--city /nonexistent/model.gml"), std::string::npos);
  fs::remove_all(Path("segment"));
  const fs::path width = EditedCopy([](json& t) { t["options"]["street"]["street_width_m"] = 25.0; });
  EXPECT_NE(MessageOf([&] { LoadSegmentLightWorld(width); }).find("options.street.street_width_m"),
            std::string::npos);
  fs::remove_all(Path("segment"));
  const fs::path factor = EditedCopy([](json& t) { t["relative_to_truth"][2] = "x"; });
  EXPECT_NE(MessageOf([&] { LoadRelativeToTruth(factor); }).find("relative_to_truth"), std::string::npos);
  EXPECT_THROW(LoadTruthDome(Path("nothing")), InputError);
}

/// The horizontal irradiance of a dome's upper hemisphere (midpoint sum over its pixels).
Eigen::Vector3d HorizontalIrradiance(const Dome& d) {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (int y = 0; y < d.grid.height_px; ++y) {
    const double share = d.grid.UpperHemisphereShare(y);
    if (share == 0) continue;
    const double cos_z = std::sin(d.grid.LatitudeRad(y));
    for (int x = 0; x < d.grid.width_px; ++x) {
      e += share * cos_z * d.grid.PixelSolidAngleSr(x, y) * d.At(x, y).cast<double>();
    }
  }
  return e;
}

// The figure-9 table of docs/light_simulation.md: the truth dome against itself and simple
// alternatives. Run: build/bin/simulation_test_street_light --gtest_also_run_disabled_tests
// --gtest_filter='*FigureNineTable*' (SKYDOME_LIGHT_PATHS sets the paths per probe,
// SKYDOME_LIGHT_SEGMENT another segment folder).
TEST_F(StreetLightSegment, DISABLED_FigureNineTable) {
  const char* other = std::getenv("SKYDOME_LIGHT_SEGMENT");  // another segment than the fixture
  const fs::path segment = other ? fs::path(other) : kFixture;
  const NamedDome truth = LoadTruthDome(segment);
  std::vector<NamedDome> alt;
  alt.push_back(truth);
  alt.back().name = "truth again";
  const Eigen::Vector3d e = HorizontalIrradiance(truth.dome);
  alt.push_back({"uniform same E_h", UniformDome(e / kPi, truth.dome.grid.height_px), {1, 1, 1}, ""});
  alt.push_back(truth);
  alt.back().name = "truth x 0.8";
  alt.back().to_truth_rgb = {0.8, 0.8, 0.8};
  alt.push_back(truth);
  alt.back().name = "red x 1.1";
  alt.back().to_truth_rgb = {1.1, 1.0, 1.0};
  // The aggregation's holes near the horizon filled by the last row above them (elevation < 15 deg).
  NamedDome filled = truth;
  filled.name = "horizon 15 filled";
  const DomeGrid& g = filled.dome.grid;
  int y15 = 0;
  while (g.LatitudeRad(y15 + 1) >= 15 * kPi / 180) ++y15;
  for (int y = y15 + 1; y < g.height_px && g.LatitudeRad(y) >= 0; ++y) {
    for (int x = 0; x < g.width_px; ++x) filled.dome.Set(x, y, filled.dome.At(x, y15));
  }
  alt.push_back(filled);
  StreetLightOptions o;
  if (const char* n = std::getenv("SKYDOME_LIGHT_PATHS")) o.paths_per_probe = std::atoi(n);
  const auto r = SimulateStreetLight(segment, alt, o);
  std::cout << FormatStreetLight(r);
  std::cout << "truth zenith R " << truth.dome.LookupEnu(Eigen::Vector3d::UnitZ()).x() << ", uniform of the same E_h R "
            << e.x() / kPi << "\n";
  for (const auto& p : r.probes) EXPECT_EQ(p.domes[1].relative_difference_rgb, Eigen::Vector3d::Zero());
}

}  // namespace
