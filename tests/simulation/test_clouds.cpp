// The cloud layer: cover as the share of the layer, parallax by closed-form geometry, the noise's
// determinism, the two-stream limits, and the look (lit thin edges, dark thick cores).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/simulation/clouds.hpp"
#include "skydome/sky/dome_grid.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;
constexpr double kEarthRadius = 6360e3;

Eigen::Vector3d PlanetFromEnu(const Eigen::Vector3d& enu) {
  return enu + Eigen::Vector3d(0, 0, kEarthRadius);
}

double CoveredShare(const CloudLayer& layer, double offset_m) {
  // Positions far from where the threshold was sampled, on a grid finer than the cells.
  int covered = 0, n = 0;
  for (int j = 0; j < 300; ++j) {
    for (int i = 0; i < 300; ++i) {
      covered += layer.VerticalOpticalDepth(offset_m + 700.0 * i, -offset_m + 700.0 * j) > 0;
      ++n;
    }
  }
  return double(covered) / n;
}

TEST(Clouds, CoverIsTheShareOfTheLayer) {
  for (double cover : {0.0, 0.2, 0.5, 0.8, 1.0}) {
    CloudParams p;
    p.cover = cover;
    const CloudLayer layer(p, kEarthRadius, 0);
    EXPECT_NEAR(CoveredShare(layer, 5e6), cover, 0.04) << cover;
  }
  CloudParams p;
  p.cover = 1;
  const CloudLayer overcast(p, kEarthRadius, 0);
  EXPECT_EQ(CoveredShare(overcast, -3e7), 1.0);
  p.cover = 0;
  const CloudLayer clear(p, kEarthRadius, 0);
  EXPECT_EQ(CoveredShare(clear, 1e5), 0.0);
}

TEST(Clouds, CoverOnTheDome) {
  // Seen from the ground, the directions above 10 deg elevation that cross a cloud.
  const DomeGrid g = DomeGrid::FromHeight(64);
  for (double cover : {0.0, 0.5, 1.0}) {
    CloudParams p;
    p.cover = cover;
    const CloudLayer layer(p, kEarthRadius, 0);
    double cloudy = 0, total = 0;
    for (int y = 0; y < g.height_px; ++y) {
      for (int x = 0; x < g.width_px; ++x) {
        const Eigen::Vector3d d = g.DirectionEnu(x, y);
        if (d.z() < std::sin(10 * kDeg)) continue;
        const double w = g.PixelSolidAngleSr(x, y);
        cloudy += w * (layer.SlantOpticalDepth(PlanetFromEnu({0, 0, 1.5}), d) > 0);
        total += w;
      }
    }
    if (cover == 0.0) EXPECT_EQ(cloudy, 0.0);
    if (cover == 1.0) EXPECT_EQ(cloudy, total);
    if (cover == 0.5) EXPECT_NEAR(cloudy / total, 0.5, 0.2);  // one view of a random field
  }
}

TEST(Clouds, ParallaxBetweenTwoObservers50mApart) {
  CloudParams p;
  p.height_m = 1500;
  const CloudLayer layer(p, kEarthRadius, 35);
  const double layer_radius = kEarthRadius + 35 + 1500;
  const Eigen::Vector3d a = Eigen::Vector3d(0, 0, kEarthRadius + 35 + 2);
  const Eigen::Vector3d b = a + Eigen::Vector3d(50, 0, 0);
  int differ = 0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d d =
        EnuFromZenithAzimuth((5 + 0.4 * k) * kDeg, 0.37 * k);  // zenith 5..85 deg
    const std::optional<double> t = layer.Intersect(a, d);
    ASSERT_TRUE(t.has_value());
    const Eigen::Vector3d q = a + *t * d;
    EXPECT_NEAR(q.norm(), layer_radius, 1e-6);
    // From b, the direction to the same layer point sees the same cloud...
    const Eigen::Vector3d d_b = (q - b).normalized();
    const double tau_a = layer.SlantOpticalDepth(a, d);
    const std::optional<double> t_b = layer.Intersect(b, d_b);
    ASSERT_TRUE(t_b.has_value());
    EXPECT_LT((b + *t_b * d_b - q).norm(), 1e-5);
    EXPECT_NEAR(layer.VerticalOpticalDepth(q.x(), q.y()),
                layer.VerticalOpticalDepth((b + *t_b * d_b).x(), (b + *t_b * d_b).y()), 1e-6);
    // ...but not, in general, along the same direction: that is the parallax.
    differ += std::abs(layer.SlantOpticalDepth(b, d) - tau_a) > 1e-9;
    // The angular shift is about 50 m / distance (1.9 deg straight up at 1.5 km).
    EXPECT_GT(std::acos(std::clamp(d.dot(d_b), -1.0, 1.0)), 0.0);
  }
  EXPECT_GT(differ, 10);
  const Eigen::Vector3d up(0, 0, 1);
  const Eigen::Vector3d d_up_b = (a + 1500 * up - 2 * up - b).normalized();
  EXPECT_NEAR(std::acos(d_up_b.z()), std::atan(50.0 / 1498.0), 1e-6);
}

TEST(Clouds, NoiseIsDeterministicAndSeeded) {
  Fbm2d a, b, c;
  c.seed = 2;
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = 0.731 * i - 40, y = 1.37 * i + 3;
    const double va = a(x, y), vb = b(x, y), vc = c(x, y);
    EXPECT_EQ(std::memcmp(&va, &vb, sizeof va), 0);
    EXPECT_GE(va, 0.0);
    EXPECT_LE(va, 1.0);
    differ += va != vc;
  }
  EXPECT_GT(differ, 990);
  // Value noise hits its lattice values at integers and is continuous between them.
  EXPECT_NEAR(ValueNoise2d(3.0 - 1e-9, 5.0, 9), ValueNoise2d(3.0, 5.0, 9), 1e-8);
  // A pinned value (a regression guard, not a reference): the synthetic truth depends on the
  // hash and the interpolation, which must not change unnoticed. Recorded when written.
  EXPECT_NEAR(Fbm2d{}(12.5, -7.25), 0.52335351399905539, 1e-15);
}

TEST(Clouds, TwoStreamLimits) {
  // No cloud lets everything through; a thick conservative slab lets through
  // (1/2 + 3 mu0/4) / (3/4 (1 - g) tau), and less the thicker it is.
  EXPECT_DOUBLE_EQ(TwoStreamTransmittance(0, 0.85, 0.6), 1.0);
  const double thick = TwoStreamTransmittance(1000, 0.85, 0.6);
  EXPECT_NEAR(thick, (0.5 + 0.75 * 0.6) / (0.75 * 0.15 * 1000), 1e-4);
  double previous = 1;
  for (double tau : {0.5, 1.0, 5.0, 20.0, 60.0}) {
    const double t = TwoStreamTransmittance(tau, 0.85, 0.6);
    EXPECT_LT(t, previous);
    EXPECT_GT(t, std::exp(-tau / 0.6));  // more than the direct beam alone
    previous = t;
  }
}

TEST(Clouds, LitThinEdgesAndDarkThickCores) {
  CloudParams p;
  p.cover = 0.5;
  const CloudLayer layer(p, kEarthRadius, 0);
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(50 * kDeg, 0);
  Spectrum sun_e{}, sky_e{};
  sun_e.fill(1.5);
  sky_e.fill(0.3);
  // Find a thin (tau ~ 1) and a thick (tau > 50) spot of the layer.
  Eigen::Vector2d thin(0, 0), thick(0, 0);
  bool found_thin = false, found_thick = false;
  for (int i = 0; i < 200000 && !(found_thin && found_thick); ++i) {
    const double x = 37.0 * (i % 500), y = 41.0 * (i / 500);
    const double tau = layer.VerticalOpticalDepth(x, y);
    if (!found_thin && tau > 0.5 && tau < 2) thin = {x, y}, found_thin = true;
    if (!found_thick && tau > 50) thick = {x, y}, found_thick = true;
  }
  ASSERT_TRUE(found_thin && found_thick);
  const double r = kEarthRadius + p.height_m;
  const auto at = [&](const Eigen::Vector2d& xy) {
    return Eigen::Vector3d(xy.x(), xy.y(), std::sqrt(r * r - xy.squaredNorm()));
  };
  // Looking 10 deg beside the sun: the thin edge is bright (forward scattering), the core dark.
  const Eigen::Vector3d view = EnuFromZenithAzimuth(45 * kDeg, 12 * kDeg);
  const CloudShading edge = layer.Shade(at(thin), view, sun, sun_e, sky_e);
  const CloudShading core = layer.Shade(at(thick), view, sun, sun_e, sky_e);
  EXPECT_GT(edge.radiance[0], 3 * core.radiance[0]);
  // The thin part lets some of the sky behind through, the core nothing.
  EXPECT_GT(edge.transmittance, 0.05);
  EXPECT_LT(core.transmittance, 1e-20);
  EXPECT_NEAR(core.transmittance,
              std::exp(-layer.VerticalOpticalDepth(thick.x(), thick.y()) /
                       std::max(0.15, view.dot(at(thick).normalized()))),
              1e-30);
  // Grey: the same in every band for a grey illumination.
  for (double v : core.radiance) EXPECT_DOUBLE_EQ(v, core.radiance[0]);
  // Away from the sun the edge is much dimmer than towards it.
  const CloudShading edge_away =
      layer.Shade(at(thin), EnuFromZenithAzimuth(45 * kDeg, 180 * kDeg), sun, sun_e, sky_e);
  EXPECT_GT(edge.radiance[0], 3 * edge_away.radiance[0]);
  // A clear spot sends nothing and hides nothing.
  const CloudShading none = layer.Shade(at({1e7, 1e7}), view, sun, sun_e, sky_e);
  if (layer.VerticalOpticalDepth(1e7, 1e7) == 0) {
    EXPECT_EQ(none.transmittance, 1.0);
    EXPECT_EQ(none.radiance[0], 0.0);
  }
}

TEST(Clouds, SunBehindACloud) {
  CloudParams p;
  p.cover = 1;
  p.optical_depth_floor = 10;
  const CloudLayer layer(p, kEarthRadius, 0);
  const Eigen::Vector3d o = PlanetFromEnu({0, 0, 2});
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(40 * kDeg, 1.0);
  const double tau = layer.SlantOpticalDepth(o, sun);
  EXPECT_GE(tau, 10 / std::cos(40 * kDeg) * 0.99);
  EXPECT_NEAR(layer.SunTransmittance(o, sun), std::exp(-tau), 1e-300);
  // Above the layer the sun is not occluded.
  EXPECT_EQ(layer.SunTransmittance(PlanetFromEnu({0, 0, 3000}), sun), 1.0);
}

TEST(Clouds, ValidateNamesTheField) {
  CloudParams p;
  p.cover = 1.2;
  EXPECT_THROW(p.Validate(), InputError);
  p = {};
  p.optical_depth_floor = 100;
  EXPECT_THROW(p.Validate(), InputError);
  p = {};
  p.height_m = -1;
  EXPECT_THROW(CloudLayer(p, kEarthRadius, 0), InputError);
  p = {};
  p.octaves = 0;
  EXPECT_THROW(p.Validate(), InputError);
  EXPECT_NO_THROW(CloudParams{}.Validate());
}

}  // namespace
}  // namespace skydome
