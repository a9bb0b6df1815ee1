// Irradiance integrals against closed forms (uniform: pi L and pi L / 2; L = cos theta: 2 pi / 3
// and 2 / 3 ... ; Moon & Spencer), an independent one-dimensional quadrature written here for the
// azimuthally uniform CIE type 1, dome against model quadrature, and the east/west symmetry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_io.hpp"
#include "skydome/sky/irradiance.hpp"
#include "skydome/sky/sky_model.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

template <typename F>
Dome DomeOf(int height_px, F radiance_of_up) {
  Dome dome(DomeGrid::FromHeight(height_px));
  for (int y = 0; y < dome.grid.height_px; ++y) {
    for (int x = 0; x < dome.grid.width_px; ++x) {
      const Eigen::Vector3d d = dome.grid.DirectionEnu(x, y);
      if (d.z() < -1e-12) continue;
      dome.Set(x, y, Eigen::Vector3f::Constant(float(radiance_of_up(std::max(0.0, d.z())))));
    }
  }
  return dome;
}

// Midpoint rule in theta of an azimuthally uniform sky r(theta): horizontal 2 pi int r cos sin,
// vertical 2 int r sin^2 (the half-cosine lobe integrates to 2 over azimuth).
template <typename F>
void OneDimensional(F r, double* horizontal, double* vertical) {
  const int n = 200000;
  const double h = kPi / 2 / n;
  double sh = 0, sv = 0;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * h;
    sh += r(t) * std::cos(t) * std::sin(t);
    sv += r(t) * std::sin(t) * std::sin(t);
  }
  *horizontal = 2 * kPi * sh * h;
  *vertical = 2 * sv * h;
}

TEST(Irradiance, UniformDomeGivesPiLAndHalfPiL) {
  const double radiance = 2.5;
  for (int h : {256, 257}) {  // without and with a horizon row
    const FacadeIrradiance f = ComputeFacadeIrradiance(DomeOf(h, [&](double) { return radiance; }));
    EXPECT_NEAR(f.horizontal.x(), kPi * radiance, 1e-4 * kPi * radiance) << h;
    for (const Eigen::Vector3d& v : {f.north, f.east, f.south, f.west}) {
      EXPECT_NEAR(v.y(), kPi * radiance / 2, 1e-4 * kPi * radiance / 2) << h;
    }
  }
}

TEST(Irradiance, CosineSkyGivesTwoPiOverThree) {
  // L = cos theta: horizontal 2 pi int cos^2 sin = 2 pi / 3; vertical 2 int cos sin^2 = 2 / 3.
  const FacadeIrradiance f = ComputeFacadeIrradiance(DomeOf(256, [](double up) { return up; }));
  EXPECT_NEAR(f.horizontal.x(), 2 * kPi / 3, 1e-4 * 2 * kPi / 3);
  EXPECT_NEAR(f.east.x(), 2.0 / 3, 1e-4 * 2.0 / 3);
  EXPECT_NEAR(f.south.z(), 2.0 / 3, 1e-4 * 2.0 / 3);
}

TEST(Irradiance, MoonSpencerDomeMatchesItsClosedForms) {
  // L = (1 + 2 cos theta) / 3: horizontal 7 pi / 9, vertical pi / 6 + 4 / 9.
  const FacadeIrradiance f =
      ComputeFacadeIrradiance(DomeOf(256, [](double up) { return (1 + 2 * up) / 3; }));
  EXPECT_NEAR(f.horizontal.x(), 7 * kPi / 9, 1e-4 * 7 * kPi / 9);
  EXPECT_NEAR(f.west.x(), kPi / 6 + 4.0 / 9, 1e-4 * (kPi / 6 + 4.0 / 9));
}

TEST(Irradiance, ModelQuadratureOfUniformIsExact) {
  const SkyModel m = SkyModel::Uniform({1.0, 2.0, 3.0});
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(30 * kDeg, 1.0);
  const FacadeIrradiance f = ComputeFacadeIrradiance(m, sun);
  EXPECT_NEAR(f.horizontal.z(), 3 * kPi, 1e-12);
  EXPECT_NEAR(f.north.y(), kPi, 1e-12);
  EXPECT_NEAR(f.west.x(), kPi / 2, 1e-12);
  // A tilted plane (45 deg up, facing south-east) sees a uniform sky as pi L (1 + cos 45) / 2.
  const Eigen::Vector3d tilted(std::sin(kPi / 4) * std::sin(135 * kDeg),
                               std::sin(kPi / 4) * std::cos(135 * kDeg), std::cos(kPi / 4));
  EXPECT_NEAR(IrradianceOnPlane(m, sun, tilted).x(), kPi * (1 + std::cos(kPi / 4)) / 2, 1e-9);
  // Facing straight down it sees no sky.
  EXPECT_NEAR(IrradianceOnPlane(m, sun, -Eigen::Vector3d::UnitZ()).x(), 0.0, 1e-15);
}

TEST(Irradiance, CieType1AgainstAnIndependentQuadratureAndMoonSpencer) {
  const SkyModel m = SkyModel::Cie(1);
  auto r = [](double t) {
    const double c = std::cos(t);
    return (1 + 4 * std::exp(-0.7 / c)) / (1 + 4 * std::exp(-0.7));
  };
  double horizontal = 0, vertical = 0;
  OneDimensional(r, &horizontal, &vertical);
  const FacadeIrradiance f = ComputeFacadeIrradiance(m, EnuFromZenithAzimuth(40 * kDeg, 0));
  EXPECT_NEAR(f.horizontal.x(), horizontal, 1e-7 * horizontal);
  EXPECT_NEAR(f.east.x(), vertical, 1e-7 * vertical);
  EXPECT_NEAR(f.north.x(), vertical, 1e-7 * vertical);
  // The ISO overcast sky gives within 0.3 % of Moon & Spencer's horizontal 7 pi / 9 Lz, i.e. a
  // ratio Lz / Dv of 0.408 against 9 / (7 pi) = 0.409.
  EXPECT_NEAR(f.horizontal.x() / (7 * kPi / 9), 1.0, 0.003);
  EXPECT_NEAR(1 / f.horizontal.x(), 0.408, 0.0005);
}

TEST(Irradiance, DomeAgreesWithModelQuadratureForAClearSky) {
  const SkyModel m = SkyModel::Cie(12);
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(50 * kDeg, 90 * kDeg);
  const FacadeIrradiance from_model =
      ComputeFacadeIrradiance(m, sun, {.zenith_nodes = 256, .azimuth_nodes = 512});
  const FacadeIrradiance from_dome = ComputeFacadeIrradiance(RenderModelDome(m, sun, 256));
  auto close = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::abs(a.x() - b.x()) / b.x();
  };
  EXPECT_LT(close(from_dome.horizontal, from_model.horizontal), 1e-4);
  EXPECT_LT(close(from_dome.east, from_model.east), 1e-4);
  EXPECT_LT(close(from_dome.west, from_model.west), 1e-4);
  EXPECT_LT(close(from_dome.north, from_model.north), 1e-4);
  // The sun is in the east.
  EXPECT_GT(from_model.east.x(), 2 * from_model.west.x());
  EXPECT_GT(from_dome.east.x(), 2 * from_dome.west.x());
  EXPECT_NEAR(from_model.north.x(), from_model.south.x(), 1e-9 * from_model.north.x());
}

TEST(Irradiance, BadInputThrows) {
  const Dome dome(DomeGrid::FromHeight(8));
  EXPECT_THROW(IrradianceOnPlane(dome, Eigen::Vector3d::Zero()), InputError);
  Dome broken = dome;
  broken.rgb.pop_back();
  EXPECT_THROW(IrradianceOnPlane(broken, Eigen::Vector3d::UnitZ()), InputError);
  const SkyModel m = SkyModel::Uniform();
  EXPECT_THROW(IrradianceOnPlane(m, {0, 0, 1}, {0, 0, 1}, {.zenith_nodes = 1}), InputError);
  EXPECT_THROW(IrradianceOnPlane(m, {0, 0, 1}, {std::nan(""), 0, 1}), InputError);
}

}  // namespace
}  // namespace skydome
