// The street renderer against closed forms: a white plane under a uniform sky shows the sky's
// radiance; a plane in the sun shows albedo/pi E cos plus its sky, and in the shadow of a black
// plate only the sky the plate leaves (the view factor of a parallel rectangle); a window is a
// Schlick mirror over a dark interior; the sun's disk; truth labels against a separate ray cast;
// sky fractions in a crown; determinism over threads and seeds; bad inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "skydome/core/camera.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/simulation/renderer.hpp"
#include "skydome/simulation/rig.hpp"
#include "skydome/simulation/street_scene.hpp"
#include "skydome/simulation/clouds.hpp"
#include "skydome/simulation/trajectory.hpp"
#include "skydome/simulation/true_sky.hpp"
#include "skydome/sky/dome_grid.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// A small world built in the test: triangles with one material each.
struct World {
  TriangleMesh mesh;
  std::vector<std::uint16_t> material;
  std::vector<MaterialInfo> materials;

  std::uint16_t Material(MaterialKind kind, float albedo, bool specular = false) {
    materials.push_back({"m" + std::to_string(materials.size()), kind,
                         Eigen::Vector3f::Constant(albedo), specular});
    return std::uint16_t(materials.size() - 1);
  }
  void Triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                std::uint16_t m) {
    const auto i = std::uint32_t(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), {a, b, c});
    mesh.triangles.push_back({i, i + 1, i + 2});
    material.push_back(m);
  }
  void Quad(const Eigen::Vector3d& o, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
            std::uint16_t m) {
    Triangle(o, o + u, o + u + v, m);
    Triangle(o, o + u + v, o + v, m);
  }
  // An axis-aligned box from lo to hi.
  void Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::uint16_t m) {
    const Eigen::Vector3d d = hi - lo;
    const Eigen::Vector3d ex(d.x(), 0, 0), ey(0, d.y(), 0), ez(0, 0, d.z());
    Quad(lo, ey, ex, m);
    Quad(lo + ez, ex, ey, m);
    Quad(lo, ex, ez, m);
    Quad(lo + ey, ez, ex, m);
    Quad(lo, ez, ey, m);
    Quad(lo + ex, ey, ez, m);
  }
  StreetRenderer Renderer(std::shared_ptr<const RenderSky> sky) const {
    return StreetRenderer(mesh, material, materials, std::move(sky));
  }
};

Camera Pinhole(int w, int h, double hfov_deg) {
  CameraIntrinsics k;
  k.model = CameraModel::kPinhole;
  k.width_px = w;
  k.height_px = h;
  k.fx_px = k.fy_px = 0.5 * w / std::tan(0.5 * hfov_deg * kDeg);
  k.cx_px = 0.5 * (w - 1);
  k.cy_px = 0.5 * (h - 1);
  return Camera::Create(k, "test");
}

// A camera at `centre` looking along `forward` with its x axis horizontal (OpenCV frame).
Pose LookAlong(const Eigen::Vector3d& centre, const Eigen::Vector3d& forward) {
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d r;
  r << x, y, z;
  return Pose{Eigen::Quaterniond(r), centre};
}

Eigen::Vector3d Radiance(const RenderedImage& im, int x, int y) {
  const std::size_t i = 3 * (std::size_t(y) * im.width_px + x);
  return {im.radiance_rgb[i], im.radiance_rgb[i + 1], im.radiance_rgb[i + 2]};
}

// Where the ray of pixel centre (x, y) meets the plane z = 0.
Eigen::Vector3d GroundPoint(const Camera& cam, const Pose& pose, int x, int y) {
  const Eigen::Vector3d d = pose.WorldFromCameraDirection(*cam.Unproject(Eigen::Vector2d(x, y)));
  return pose.C_world - pose.C_world.z() / d.z() * d;
}

// The view factor from a horizontal differential area to a parallel rectangle at height h whose
// corner lies straight above it, extending a x b (Howell's catalogue, C-11); odd in a and b, so
// any rectangle follows by superposition of its four corners.
double CornerViewFactor(double a, double b, double h) {
  const double x = a / h, y = b / h;
  const double sx = std::sqrt(1 + x * x), sy = std::sqrt(1 + y * y);
  return (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy)) / (2 * kPi);
}
double RectangleViewFactor(const Eigen::Vector3d& p, double x0, double x1, double y0, double y1,
                           double h) {
  const double a0 = x0 - p.x(), a1 = x1 - p.x(), b0 = y0 - p.y(), b1 = y1 - p.y();
  return CornerViewFactor(a1, b1, h) - CornerViewFactor(a0, b1, h) - CornerViewFactor(a1, b0, h) +
         CornerViewFactor(a0, b0, h);
}

TEST(Renderer, ViewFactorOfAHugePlateIsOne) {  // the test's own formula, checked at its limit
  EXPECT_NEAR(RectangleViewFactor(Eigen::Vector3d::Zero(), -1e6, 1e6, -1e6, 1e6, 1.0), 1.0, 1e-5);
  EXPECT_NEAR(RectangleViewFactor(Eigen::Vector3d::Zero(), 0, 1e6, 0, 1e6, 1.0), 0.25, 1e-5);
}

TEST(Renderer, WhitePlaneUnderUniformSkyShowsTheSkyRadiance) {
  // L_out = (1/pi) * integral of L cos over the hemisphere = L. With cosine-weighted sky rays each
  // ray carries albedo * L exactly, so the estimator has no variance at all: float rounding only.
  World w;
  w.Quad({-500, -500, 0}, {1000, 0, 0}, {0, 1000, 0}, w.Material(MaterialKind::kRoad, 1.0f));
  const Eigen::Vector3d sky_l(0.5, 1.0, 2.0);
  const StreetRenderer r = w.Renderer(std::make_shared<UniformSky>(sky_l));
  const Camera cam = Pinhole(32, 24, 60);
  const Pose pose = LookAlong({0, 0, 2}, {0, 1, -0.8});
  for (int bounces : {0, 1, 3}) {
    RenderOptions o;
    o.bounces = bounces;
    const RenderedImage im = r.Render(cam, pose, o, 0);
    for (int y = 0; y < im.height_px; ++y)
      for (int x = 0; x < im.width_px; ++x) {
        ASSERT_TRUE(Radiance(im, x, y).isApprox(sky_l, 1e-6)) << x << " " << y;
        ASSERT_EQ(im.label[y * im.width_px + x], TruthLabel::kGround);
        ASSERT_EQ(im.sky_fraction[y * im.width_px + x], 0.0f);
      }
  }
}

TEST(Renderer, PlaneInTheSunAndInTheShadowOfAPlate) {
  // Ground of albedo a; a black square plate (half-side 2 m) floating 2 m up; the sun at 60 deg
  // elevation, due north. In the sun: a/pi E sin(60) + a L (1 - F); in the plate's shadow: a L (1 - F),
  // F the plate's view factor from the point. Black plate: no light comes back off it.
  const double a = 0.5, h = 2.0, half = 2.0;
  World w;
  w.Quad({-500, -500, 0}, {1000, 0, 0}, {0, 1000, 0}, w.Material(MaterialKind::kSidewalk, float(a)));
  w.Box({-half, -half, h - 0.025}, {half, half, h + 0.025}, w.Material(MaterialKind::kWall, 0.0f));
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(30 * kDeg, 0);
  const Eigen::Vector3d e(3, 3, 3), sky_l(0.1, 0.2, 0.3);
  const StreetRenderer r = w.Renderer(std::make_shared<UniformSky>(sky_l, sun, e));
  const Eigen::Vector3d shadow_centre(0, -h / std::tan(60 * kDeg), 0);
  const Eigen::Vector3d sunny(4.5, shadow_centre.y(), 0);
  const Camera cam = Pinhole(8, 8, 4);
  RenderOptions o;
  o.samples_per_pixel = 1024;
  for (int filter : {0, 2}) {  // the unbiased estimate, and with the filter of the indirect light
    for (const Eigen::Vector3d& target : {shadow_centre, sunny}) {
      o.indirect_filter_px = filter;
      const Eigen::Vector3d eye(target.x(), -12, 6);
      const Pose pose = LookAlong(eye, target - eye);
      const RenderedImage im = r.Render(cam, pose, o, 0);
      Eigen::Vector3d rendered = Eigen::Vector3d::Zero(), expected = Eigen::Vector3d::Zero();
      for (int y = 2; y < 6; ++y)
        for (int x = 2; x < 6; ++x) {
          const Eigen::Vector3d p = GroundPoint(cam, pose, x, y);
          const double f = RectangleViewFactor(p, -half, half, -half, half, h);
          const bool lit = std::abs(p.y() - shadow_centre.y()) > half || std::abs(p.x()) > half;
          expected += a * sky_l * (1 - f) + (lit ? Eigen::Vector3d(a / kPi * e * sun.z()) : Eigen::Vector3d::Zero());
          rendered += Radiance(im, x, y);
        }
      // MC error: 2 * 1024 cosine-weighted sky rays a pixel, each a Bernoulli visibility (standard
      // deviation <= 1/2 of a L), over 16 pixels: sigma <= a L / (2 sqrt(32768)) = 0.0028 a L. 5 sigma:
      const double tol = 5 * a / (2 * std::sqrt(16.0 * 2048.0));
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(rendered[c] / 16, expected[c] / 16, tol * sky_l[c] + 1e-6 * expected[c] / 16)
            << "target " << target.transpose() << " channel " << c << " filter " << filter;
      }
    }
  }
}

TEST(Renderer, ShadowRatioMatchesTheClosedForm) {
  // The same scene at one spp more coarsely: the ratio sunlit / shadowed is (direct + sky) / sky.
  const double a = 0.4;
  World w;
  w.Quad({-500, -500, 0}, {1000, 0, 0}, {0, 1000, 0}, w.Material(MaterialKind::kRoad, float(a)));
  w.Box({-3, -3, 1.975}, {3, 3, 2.025}, w.Material(MaterialKind::kWall, 0.0f));
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(0.0, 0);  // overhead: the shadow is below it
  const StreetRenderer r = w.Renderer(std::make_shared<UniformSky>(Eigen::Vector3d::Constant(0.1), sun,
                                                                   Eigen::Vector3d::Constant(2.0)));
  const Camera cam = Pinhole(4, 4, 2);
  RenderOptions o;
  o.samples_per_pixel = 2048;
  const auto mean = [&](const Eigen::Vector3d& target) {
    const Eigen::Vector3d eye(target.x(), target.y() - 4, 1.5);  // below the plate
    const RenderedImage im = r.Render(cam, LookAlong(eye, target - eye), o, 7);
    double s = 0;
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) s += Radiance(im, x, y).y();
    return s / 16;
  };
  const Eigen::Vector3d below(0, 0, 0), away(40, 0, 0);
  const double f_below = RectangleViewFactor(below, -3, 3, -3, 3, 2.0);
  const double f_away = RectangleViewFactor(away, -3, 3, -3, 3, 2.0);
  const double expected = (a / kPi * 2.0 + a * 0.1 * (1 - f_away)) / (a * 0.1 * (1 - f_below));
  EXPECT_NEAR(mean(away) / mean(below), expected, 0.03 * expected);
}

TEST(Renderer, IndirectFilterLowersTheNoiseNotTheMean) {
  // Ground under a black plate with the sun overhead: the pixels in its shadow hold only sky
  // light through the sky rays, a Bernoulli per ray. The filter averages it over the same
  // surface: the mean stays, the pixel-to-pixel spread falls (a 5 x 5 window: up to 5 times).
  World w;
  w.Quad({-500, -500, 0}, {1000, 0, 0}, {0, 1000, 0}, w.Material(MaterialKind::kRoad, 0.5f));
  w.Box({-4, -4, 1.975}, {4, 4, 2.025}, w.Material(MaterialKind::kWall, 0.0f));
  const StreetRenderer r = w.Renderer(std::make_shared<UniformSky>(
      Eigen::Vector3d::Ones(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Constant(5.0)));
  const Camera cam = Pinhole(32, 32, 6);
  const Pose pose = LookAlong({0, -4, 1.5}, {0, 4, -1.5});
  const auto stats = [&](int radius) {
    RenderOptions o;
    o.indirect_filter_px = radius;
    const RenderedImage im = r.Render(cam, pose, o, 3);
    double s = 0, s2 = 0;
    for (int y = 4; y < 28; ++y)
      for (int x = 4; x < 28; ++x) {
        const double v = Radiance(im, x, y).y();
        s += v, s2 += v * v;
      }
    const double n = 24 * 24, mean = s / n;
    return std::pair<double, double>(mean, std::sqrt(std::max(0.0, s2 / n - mean * mean)));
  };
  const auto [mean_raw, sd_raw] = stats(0);
  const auto [mean_filtered, sd_filtered] = stats(2);
  EXPECT_GT(sd_raw, 0.01);  // there is noise to remove
  EXPECT_LT(sd_filtered, 0.5 * sd_raw);
  // 576 pixels of sd_raw each: the raw mean is known to sd_raw / 24; the view factor varies a
  // little over the patch, which the filter's window may shift at most slightly.
  EXPECT_NEAR(mean_filtered, mean_raw, 4 * sd_raw / 24 + 0.002);
}

/// A vertical glass wall facing south, nothing else, no far ground: the view ray is mirrored to
/// the sky (R L, Schlick R) and the interior, a Lambertian of the glass's albedo, sees the upper
/// half of its hemisphere: (1 - R) a L / 2. Returns the rendered and the expected mean.
std::pair<double, double> GlassWall(double normal_reflectance) {
  World w;
  const float glass = 0.08f;
  w.Quad({-200, 0, -50}, {0, 0, 200}, {400, 0, 0}, w.Material(MaterialKind::kWindow, glass, true));
  const Eigen::Vector3d sky_l(1, 1, 1);
  const StreetRenderer r = w.Renderer(std::make_shared<UniformSky>(sky_l));
  const Camera cam = Pinhole(16, 16, 10);
  const Pose pose = LookAlong({0, -10, 1}, {0.3, 1, 0.5});
  RenderOptions o;
  o.samples_per_pixel = 64;
  o.far_ground_albedo = 0;
  o.window_normal_reflectance = normal_reflectance;
  const double f0 = o.window_normal_reflectance;
  const RenderedImage im = r.Render(cam, pose, o, 0);
  double rendered = 0, expected = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      EXPECT_EQ(im.label[y * 16 + x], TruthLabel::kWindow);
      const Eigen::Vector3d d = pose.WorldFromCameraDirection(*cam.Unproject(Eigen::Vector2d(x, y)));
      const double cos_i = d.normalized().y();  // the glass's normal is -y
      const double refl = f0 + (1 - f0) * std::pow(1 - cos_i, 5);
      expected += refl + (1 - refl) * glass * 0.5;
      rendered += Radiance(im, x, y).x();
    }
  return {rendered / 256, expected / 256};
}

TEST(Renderer, WindowIsASchlickMirrorOverADarkInterior) {
  // Interior term ~0.07 L with Bernoulli(1/2) sky rays over 256 pixels x 128: sigma ~ 2e-4 L.
  const auto [rendered, expected] = GlassWall(RenderOptions{}.window_normal_reflectance);
  EXPECT_NEAR(rendered, expected, 2e-3);
}

TEST(Renderer, CoatedGlassMirrorsMoreSky) {
  // The glass-facades preset's coated glass, R0 = 0.35: the same closed form, above R0 by the
  // interior's share and Schlick's rise at oblique incidence (the view rays meet it at 0-70 deg).
  const auto [rendered, expected] = GlassWall(0.35);
  EXPECT_NEAR(rendered, expected, 2e-3);
  EXPECT_GT(expected, 0.35 + (1 - 0.35) * 0.08 * 0.5);
  const auto [clear_rendered, clear_expected] = GlassWall(0.15);
  EXPECT_GT(rendered, clear_rendered + 0.15);  // 0.2 more of the sky, less 0.2 of a dim interior
}

TEST(Renderer, PixelOnTheSunIsLabelledSunAndShowsTheDisk) {
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(50 * kDeg, 120 * kDeg);
  const Eigen::Vector3d e(900, 1000, 800), sky_l(0.2, 0.3, 0.5);
  SunDisk disk;
  World w;  // nothing to hit
  const StreetRenderer r = w.Renderer(std::make_shared<UniformSky>(sky_l, sun, e, disk));
  const Camera cam = Pinhole(33, 33, 2.0);
  const RenderedImage im = r.Render(cam, LookAlong({0, 0, 2}, sun), RenderOptions{}, 0);
  EXPECT_TRUE(im.sun_in_view);
  EXPECT_NEAR(im.sun_pixel.x(), 16.0, 1e-6);
  EXPECT_NEAR(im.sun_pixel.y(), 16.0, 1e-6);
  EXPECT_NEAR(im.sun_angle_to_axis_deg, 0.0, 1e-6);
  EXPECT_EQ(im.label[16 * 33 + 16], TruthLabel::kSun);
  EXPECT_EQ(im.sky_fraction[16 * 33 + 16], 1.0f);
  // The disk's centre radiance E / (Omega (1 - u/3)), Omega = 2 pi (1 - cos r); the pixel spans
  // 0.06 deg, where limb darkening is above 0.995.
  const double r_disk = 0.5 * disk.angular_diameter_deg * kDeg;
  const double omega = 2 * kPi * (1 - std::cos(r_disk));
  const Eigen::Vector3d centre = sky_l + e / (omega * (1 - disk.limb_darkening_u / 3));
  const Eigen::Vector3d got = Radiance(im, 16, 16);
  for (int c = 0; c < 3; ++c) {
    EXPECT_LT(got[c], centre[c] * 1.0001);
    EXPECT_GT(got[c], centre[c] * 0.995);
  }
  // 16 px from the centre is ~1 deg from the sun: open sky.
  EXPECT_EQ(im.label[0], TruthLabel::kSky);
  EXPECT_TRUE(Radiance(im, 0, 0).isApprox(sky_l, 1e-6));
  // Looking away from the sun: not in view, the angle to the axis is the angle to the sun.
  const RenderedImage away = r.Render(cam, LookAlong({0, 0, 2}, -sun), RenderOptions{}, 0);
  EXPECT_FALSE(away.sun_in_view);
  EXPECT_NEAR(away.sun_angle_to_axis_deg, 180.0, 1e-6);
}

TEST(Renderer, CloudAndSkyLabelsFollowTheOpticalDepthThreshold) {
  World w;
  const Camera cam = Pinhole(4, 4, 20);
  const Pose pose = LookAlong({0, 0, 2}, {0, 1, 1});
  for (double tau : {0.05, 0.5}) {
    const StreetRenderer r = w.Renderer(std::make_shared<UniformSky>(
        Eigen::Vector3d::Ones(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), SunDisk{}, tau));
    const RenderedImage im = r.Render(cam, pose, RenderOptions{}, 0);
    for (TruthLabel l : im.label) {
      EXPECT_EQ(l, tau > 0.1 ? TruthLabel::kCloud : TruthLabel::kSky);
      EXPECT_TRUE(IsSkyInContract(l));
    }
  }
}

TEST(Renderer, SkyFractionIsPartialInACrownAndOneInOpenSky) {
  // A crown of small random leaves against the sky: through it, some samples escape.
  World w;
  const std::uint16_t leaf = w.Material(MaterialKind::kLeaf, 0.2f);
  std::mt19937_64 gen(4);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d crown(0, 15, 8);
  for (int i = 0; i < 400;) {
    const Eigen::Vector3d p(u(gen), u(gen), u(gen));
    if (p.norm() > 1) continue;
    ++i;
    const Eigen::Vector3d e1 = Eigen::Vector3d(u(gen), u(gen), u(gen)).normalized() * 0.25;
    const Eigen::Vector3d e2 = e1.cross(Eigen::Vector3d(u(gen), u(gen), u(gen))).normalized() * 0.25;
    w.Quad(crown + 2.0 * p, e1, e2, leaf);
  }
  const StreetRenderer r = w.Renderer(std::make_shared<UniformSky>(Eigen::Vector3d::Ones()));
  const Camera cam = Pinhole(64, 48, 40);
  RenderOptions o;
  o.samples_per_pixel = 16;
  const RenderedImage im = r.Render(cam, LookAlong({0, 0, 2}, crown - Eigen::Vector3d(0, 0, 2)), o, 0);
  int partial = 0, vegetation = 0;
  for (std::size_t i = 0; i < im.label.size(); ++i) {
    ASSERT_GE(im.sky_fraction[i], 0.0f);
    ASSERT_LE(im.sky_fraction[i], 1.0f);
    if (im.sky_fraction[i] > 0 && im.sky_fraction[i] < 1) ++partial;
    if (im.label[i] == TruthLabel::kVegetation) {
      ++vegetation;
      EXPECT_LT(im.sky_fraction[i], 1.0f);
      EXPECT_FALSE(IsSkyInContract(im.label[i]));
    }
  }
  EXPECT_GT(vegetation, 50);
  EXPECT_GT(partial, vegetation / 4);
  EXPECT_EQ(im.label[0], TruthLabel::kSky);
  EXPECT_EQ(im.sky_fraction[0], 1.0f);
  EXPECT_EQ(im.sky_fraction.back(), 1.0f);
}

struct Street {
  StreetScene scene = BuildStreetScene(StreetSceneOptions{});
  TrueSky sky = MakeSky();
  static TrueSky MakeSky() {
    TrueSkyOptions o;
    o.grid = DomeGrid::FromHeight(32);
    o.atmosphere.view_steps = 16;
    o.atmosphere.sun_steps = 8;
    return TrueSky(o, EnuFromZenithAzimuth(55 * kDeg, 135 * kDeg), Eigen::Vector3d(0, 0, 2));
  }
};

const Street& TheStreet() {
  static const Street street;
  return street;
}

TEST(Renderer, TruthLabelsAgreeWithASeparateRayCast) {
  const Street& s = TheStreet();
  const StreetRenderer r(s.scene, s.sky);
  RigOptions ro;
  ro.width_px = 160;
  ro.height_px = 120;
  const auto rig = MakeRig(ro);
  const Trajectory traj = Trajectory::AlongStreet(s.scene, {});
  const RayScene scene = MakeRayScene(s.scene);
  const RayCaster caster(scene);
  RenderOptions o;
  o.samples_per_pixel = 1;
  std::vector<int> seen(9, 0);
  for (std::size_t c : {std::size_t(0), std::size_t(2), std::size_t(4)}) {
    const Camera cam = Camera::Create(rig[c].intrinsics, rig[c].name);
    const Pose pose = CameraPose(traj.At(1.0).AsPose(), rig[c]);
    const RenderedImage im = r.Render(cam, pose, o, c);
    std::vector<Ray> rays(std::size_t(cam.width_px()) * cam.height_px());
    for (int y = 0; y < cam.height_px(); ++y)
      for (int x = 0; x < cam.width_px(); ++x) {
        Ray& ray = rays[std::size_t(y) * cam.width_px() + x];
        ray.origin_enu = pose.C_world;
        ray.direction = (pose.R_world_from_camera * *cam.Unproject(Eigen::Vector2d(x, y))).cast<float>();
      }
    std::vector<Hit> hits(rays.size());
    caster.Intersect(rays, hits);
    std::size_t agree = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      TruthLabel expected;
      const Eigen::Vector3d d = rays[i].direction.cast<double>().normalized();
      if (hits[i].hit()) {
        const MaterialKind k = s.scene.KindOfTriangle(hits[i].primitive_id);
        expected = k == MaterialKind::kWindow ? TruthLabel::kWindow
                   : k == MaterialKind::kLeaf || k == MaterialKind::kTrunk ? TruthLabel::kVegetation
                   : k == MaterialKind::kRoad || k == MaterialKind::kSidewalk ? TruthLabel::kGround
                   : k == MaterialKind::kWall || k == MaterialKind::kRoof ? TruthLabel::kBuilding
                                                                         : TruthLabel::kOther;
      } else if (d.z() < 0) {
        expected = TruthLabel::kGround;
      } else {
        const double angle = std::acos(std::clamp(d.dot(s.sky.sun_direction_enu().normalized()), -1.0, 1.0));
        expected = angle < 0.265 * kDeg ? TruthLabel::kSun : TruthLabel::kSky;  // a clear sky
      }
      agree += im.label[i] == expected;
      ++seen[int(im.label[i])];
    }
    // The same rays: only a last-bit difference of a direction at a triangle edge may differ.
    EXPECT_GE(agree, rays.size() - rays.size() / 1000) << rig[c].name;
  }
  // The street shows sky, buildings, windows and ground.
  for (TruthLabel l : {TruthLabel::kSky, TruthLabel::kBuilding, TruthLabel::kWindow, TruthLabel::kGround}) {
    EXPECT_GT(seen[int(l)], 100) << ToString(l);
  }
}

TEST(Renderer, CloudLabelsFollowTheTrueSkysOpticalDepth) {
  // Half-covered sky, a camera looking up: where the label says cloud, the true sky model (not
  // its table) finds a slant optical depth above 0.1 along the pixel's ray, and vice versa, but
  // for pixels at cloud edges, where the table's nearest dome pixel (0.7 deg) may differ.
  const Street& s = TheStreet();
  TrueSkyOptions so;
  so.grid = DomeGrid::FromHeight(128);
  so.atmosphere.view_steps = 16;
  so.atmosphere.sun_steps = 8;
  so.clouds = CloudParams{};
  const TrueSky sky(so, EnuFromZenithAzimuth(55 * kDeg, 135 * kDeg), Eigen::Vector3d(0, 0, 2));
  const StreetRenderer r(s.scene, sky);
  RigOptions ro;
  ro.width_px = 64;
  ro.height_px = 48;
  const auto rig = MakeRig(ro);
  const Camera cam = Camera::Create(rig[4].intrinsics, rig[4].name);
  const Pose pose = CameraPose(Trajectory::AlongStreet(s.scene, {}).At(1.0).AsPose(), rig[4]);
  RenderOptions o;
  o.samples_per_pixel = 1;
  const RenderedImage im = r.Render(cam, pose, o, 0);
  int cloud = 0, clear = 0, agree = 0;
  for (int y = 0; y < im.height_px; ++y)
    for (int x = 0; x < im.width_px; ++x) {
      const TruthLabel l = im.label[std::size_t(y) * im.width_px + x];
      if (l != TruthLabel::kSky && l != TruthLabel::kCloud) continue;
      const Eigen::Vector3d d = pose.WorldFromCameraDirection(*cam.Unproject(Eigen::Vector2d(x, y)));
      const bool thick = sky.model().Evaluate(sky.observer_enu_m(), d.normalized()).cloud_optical_depth > 0.1;
      (l == TruthLabel::kCloud ? cloud : clear) += 1;
      agree += thick == (l == TruthLabel::kCloud);
    }
  EXPECT_GT(cloud, 50);
  EXPECT_GT(clear, 50);
  EXPECT_GE(agree, 0.9 * (cloud + clear));
}

TEST(Renderer, BitIdenticalForThreadsAndSeeds) {
  const Street& s = TheStreet();
  const StreetRenderer r(s.scene, s.sky);
  RigOptions ro;
  ro.width_px = 48;
  ro.height_px = 36;
  const auto rig = MakeRig(ro);
  const Camera cam = Camera::Create(rig[3].intrinsics, rig[3].name);
  const Pose pose = CameraPose(Trajectory::AlongStreet(s.scene, {}).At(2.0).AsPose(), rig[3]);
  RenderOptions o;
  o.samples_per_pixel = 2;
  o.tile_px = 8;
  o.threads = 1;
  const RenderedImage one = r.Render(cam, pose, o, 5);
  o.threads = 2;
  const RenderedImage two = r.Render(cam, pose, o, 5);
  EXPECT_EQ(one.radiance_rgb, two.radiance_rgb);
  EXPECT_EQ(one.label, two.label);
  EXPECT_EQ(one.sky_fraction, two.sky_fraction);
  EXPECT_EQ(r.Render(cam, pose, o, 5).radiance_rgb, one.radiance_rgb);
  for (float v : one.radiance_rgb) ASSERT_TRUE(std::isfinite(v) && v >= 0);
  o.seed = 2;
  EXPECT_NE(r.Render(cam, pose, o, 5).radiance_rgb, one.radiance_rgb);
  o.seed = 1;
  EXPECT_NE(r.Render(cam, pose, o, 6).radiance_rgb, one.radiance_rgb);
  EXPECT_EQ(r.Render(cam, pose, o, 6).label, one.label);  // labels are not sampled
}

TEST(Renderer, EquirectangularCameraSeesSkyAboveAndGroundBelow) {
  // The 360 camera: its pole rows half outside the domain (the jitter leaves [0, H-1]); those
  // samples are dropped, the rest give a full pixel.
  const Street& s = TheStreet();
  const StreetRenderer r(s.scene, s.sky);
  RigOptions ro;
  ro.equirectangular = true;
  ro.equirectangular_height_px = 32;
  const auto rig = MakeRig(ro);
  const RigCamera& pano = rig.back();
  ASSERT_EQ(pano.intrinsics.model, CameraModel::kEquirectangular);
  const Camera cam = Camera::Create(pano.intrinsics, pano.name);
  const Pose pose = CameraPose(Trajectory::AlongStreet(s.scene, {}).At(1.0).AsPose(), pano);
  RenderOptions o;
  o.samples_per_pixel = 2;
  const RenderedImage im = r.Render(cam, pose, o, 0);
  const int w = im.width_px, h = im.height_px;
  ASSERT_EQ(w, 64);
  // Row 0's samples spread up to 2.8 deg from the zenith, where a cable may pass: mostly sky.
  int sky_top = 0, ground_bottom = 0;
  double top_fraction = 0;
  for (int x = 0; x < w; ++x) {
    sky_top += IsSkyInContract(im.label[x]);
    top_fraction += im.sky_fraction[x] / double(w);
    ground_bottom += im.label[std::size_t(h - 1) * w + x] == TruthLabel::kGround;
  }
  EXPECT_EQ(sky_top, w);
  EXPECT_GT(top_fraction, 0.7);
  EXPECT_EQ(ground_bottom, w);
  for (float v : im.radiance_rgb) ASSERT_TRUE(std::isfinite(v) && v >= 0);
}

TEST(Renderer, LabelsMapOntoTheContractsSky) {
  const std::vector<std::pair<TruthLabel, bool>> table = {
      {TruthLabel::kNone, false},   {TruthLabel::kSky, true},      {TruthLabel::kCloud, true},
      {TruthLabel::kSun, true},     {TruthLabel::kBuilding, false}, {TruthLabel::kWindow, false},
      {TruthLabel::kVegetation, false}, {TruthLabel::kGround, false}, {TruthLabel::kOther, false}};
  for (const auto& [l, sky] : table) EXPECT_EQ(IsSkyInContract(l), sky) << ToString(l);
  EXPECT_EQ(ToString(TruthLabel::kVegetation), "vegetation");
  EXPECT_EQ(ToString(TruthLabel::kSun), "sun");
  EXPECT_EQ(LabelOf(MaterialKind::kWindow), TruthLabel::kWindow);
  EXPECT_EQ(LabelOf(MaterialKind::kRoof), TruthLabel::kBuilding);
  EXPECT_EQ(LabelOf(MaterialKind::kTrunk), TruthLabel::kVegetation);
  EXPECT_EQ(LabelOf(MaterialKind::kSidewalk), TruthLabel::kGround);
  EXPECT_EQ(LabelOf(MaterialKind::kCrane), TruthLabel::kOther);
}

TEST(Renderer, RejectsBadInput) {
  for (auto bad : std::vector<void (*)(RenderOptions&)>{
           [](RenderOptions& o) { o.samples_per_pixel = 0; }, [](RenderOptions& o) { o.bounces = -1; },
           [](RenderOptions& o) { o.bounces = 9; }, [](RenderOptions& o) { o.threads = -2; },
           [](RenderOptions& o) { o.sky_rays = 0; },
           [](RenderOptions& o) { o.window_normal_reflectance = 1.5; },
           [](RenderOptions& o) { o.cloud_optical_depth_threshold = std::nan(""); },
           [](RenderOptions& o) { o.far_ground_albedo = -0.1; }, [](RenderOptions& o) { o.tile_px = 0; }}) {
    RenderOptions o;
    bad(o);
    EXPECT_THROW(o.Check(), InputError);
  }
  World w;
  w.Quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, w.Material(MaterialKind::kRoad, 0.5f));
  const auto sky = std::make_shared<UniformSky>(Eigen::Vector3d::Ones());
  EXPECT_THROW(StreetRenderer(w.mesh, {0}, w.materials, sky), InputError);       // one too few
  EXPECT_THROW(StreetRenderer(w.mesh, {0, 1}, w.materials, sky), InputError);    // no material 1
  EXPECT_THROW(StreetRenderer(w.mesh, w.material, w.materials, nullptr), InputError);
  auto bright = w.materials;
  bright[0].albedo_rgb.x() = 1.5f;
  EXPECT_THROW(StreetRenderer(w.mesh, w.material, bright, sky), InputError);
  EXPECT_THROW(UniformSky(Eigen::Vector3d(-1, 0, 0)), InputError);
  EXPECT_THROW(UniformSky(Eigen::Vector3d::Ones(), Eigen::Vector3d::Zero()), InputError);
  const StreetRenderer r = w.Renderer(sky);
  Pose pose;
  pose.C_world.x() = std::nan("");
  EXPECT_THROW(r.Render(Pinhole(4, 4, 30), pose, RenderOptions{}, 0), InputError);
  RenderOptions o;
  o.samples_per_pixel = -3;
  EXPECT_THROW(r.Render(Pinhole(4, 4, 30), Pose{}, o, 0), InputError);
}

}  // namespace
}  // namespace skydome
