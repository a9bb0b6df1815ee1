// The dome grid against OpenEXR's own Imf::LatLongMap (through ENU = (-x, z, y) of EXR), the
// contract's corner statements, and the solid-angle quadrature against closed-form integrals.
#include <gtest/gtest.h>

#include <ImfEnvmap.h>

#include <cmath>
#include <numbers>
#include <random>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_grid.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;

Imath::Box2i DataWindow(const DomeGrid& g) {
  return Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(g.width_px - 1, g.height_px - 1));
}

Eigen::Vector3d OpenExrDirectionEnu(const DomeGrid& g, double x, double y) {
  const Imath::V3f d = Imf::LatLongMap::direction(DataWindow(g), Imath::V2f(float(x), float(y)));
  return EnuFromExr(Eigen::Vector3d(d.x, d.y, d.z)).normalized();
}

TEST(DomeGrid, DirectionMatchesOpenExrLatLongMap) {
  const DomeGrid g = DomeGrid::FromHeight(64);
  for (int y = 0; y < g.height_px; y += 3) {
    for (int x = 0; x < g.width_px; x += 5) {
      const Eigen::Vector3d ours = g.DirectionEnu(x, y);
      const Eigen::Vector3d exr = OpenExrDirectionEnu(g, x, y);
      EXPECT_LT((ours - exr).norm(), 2e-6) << x << "," << y;  // OpenEXR works in float
      EXPECT_NEAR(ours.norm(), 1.0, 1e-14);
    }
  }
  // Real-valued positions too.
  for (double x : {0.3, 17.75, 100.5}) {
    for (double y : {0.5, 31.5, 40.25}) {
      EXPECT_LT((g.DirectionEnu(x, y) - OpenExrDirectionEnu(g, x, y)).norm(), 2e-6);
    }
  }
}

TEST(DomeGrid, PixelPositionMatchesOpenExrLatLongMap) {
  const DomeGrid g = DomeGrid::FromHeight(100);
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d d(n(rng), n(rng), n(rng));
    if (std::abs(d.x()) < 1e-3 && d.y() < 0) continue;  // the south seam: both edges are right
    const Eigen::Vector3d exr = ExrFromEnu(d);
    const Imath::V2f p = Imf::LatLongMap::pixelPosition(
        DataWindow(g), Imath::V3f(float(exr.x()), float(exr.y()), float(exr.z())));
    const Eigen::Vector2d ours = g.PixelFromDirectionEnu(d);
    EXPECT_NEAR(ours.x(), p.x, 2e-4 * g.width_px) << i;
    EXPECT_NEAR(ours.y(), p.y, 2e-4 * g.height_px) << i;
    // And the round trip through our own direction.
    EXPECT_LT((g.DirectionEnu(ours.x(), ours.y()) - d.normalized()).norm(), 1e-12);
  }
}

TEST(DomeGrid, ContractCorners) {
  const DomeGrid g = DomeGrid::FromHeight(64);
  const double xc = (g.width_px - 1) / 2.0;  // the centre column
  const double yh = (g.height_px - 1) / 2.0;  // the horizon
  // Row 0 is the zenith and row H-1 the nadir, whatever the column.
  for (int x : {0, 17, g.width_px - 1}) {
    EXPECT_LT((g.DirectionEnu(x, 0) - Eigen::Vector3d(0, 0, 1)).norm(), 1e-15);
    EXPECT_LT((g.DirectionEnu(x, g.height_px - 1) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  }
  // The centre column is north, east to its right, columns 0 and W-1 both south.
  EXPECT_LT((g.DirectionEnu(xc, yh) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-15);
  EXPECT_LT((g.DirectionEnu(xc + (g.width_px - 1) / 4.0, yh) - Eigen::Vector3d(1, 0, 0)).norm(),
            1e-15);
  EXPECT_LT((g.DirectionEnu(xc - (g.width_px - 1) / 4.0, yh) - Eigen::Vector3d(-1, 0, 0)).norm(),
            1e-15);
  EXPECT_LT((g.DirectionEnu(0, yh) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-15);
  EXPECT_LT((g.DirectionEnu(g.width_px - 1, yh) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-15);
  // The same statements through OpenEXR itself.
  EXPECT_LT((OpenExrDirectionEnu(g, xc, yh) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-6);
  EXPECT_LT((OpenExrDirectionEnu(g, 0, 0) - Eigen::Vector3d(0, 0, 1)).norm(), 1e-6);
  EXPECT_LT((OpenExrDirectionEnu(g, 0, yh) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-6);
  EXPECT_GT(OpenExrDirectionEnu(g, xc + 10, yh).x(), 0.0);  // east to the right of north
  // Latitude and longitude as the contract writes them.
  EXPECT_DOUBLE_EQ(g.LatitudeRad(0), kPi / 2);
  EXPECT_DOUBLE_EQ(g.LatitudeRad(g.height_px - 1), -kPi / 2);
  EXPECT_DOUBLE_EQ(g.LongitudeRad(0), kPi);
  EXPECT_DOUBLE_EQ(g.LongitudeRad(g.width_px - 1), -kPi);
  // Pixel of the cardinal directions.
  EXPECT_NEAR(g.PixelFromDirectionEnu({0, 1, 0}).x(), xc, 1e-12);
  EXPECT_NEAR(g.PixelFromDirectionEnu({0, 1, 0}).y(), yh, 1e-12);
  EXPECT_NEAR(g.PixelFromDirectionEnu({1, 0, 0}).x(), 0.75 * (g.width_px - 1), 1e-12);
  EXPECT_NEAR(g.PixelFromDirectionEnu({0, 0, 1}).y(), 0.0, 1e-12);
  EXPECT_NEAR(g.PixelFromDirectionEnu({0, 0, -2}).y(), g.height_px - 1.0, 1e-12);
  const double south_x = g.PixelFromDirectionEnu({0, -1, 0}).x();
  EXPECT_TRUE(south_x == 0.0 || south_x == g.width_px - 1.0) << south_x;
}

TEST(DomeGrid, ZenithAzimuthFollowsSpaConvention) {
  auto za = [](double e, double n, double u) { return ZenithAzimuthFromEnu({e, n, u}); };
  EXPECT_NEAR(za(0, 1, 0).azimuth_rad, 0.0, 1e-15);
  EXPECT_NEAR(za(1, 0, 0).azimuth_rad, kPi / 2, 1e-15);
  EXPECT_NEAR(za(0, -1, 0).azimuth_rad, kPi, 1e-15);
  EXPECT_NEAR(za(-1, 0, 0).azimuth_rad, 3 * kPi / 2, 1e-15);
  EXPECT_NEAR(za(1, 0, 0).zenith_rad, kPi / 2, 1e-15);
  EXPECT_NEAR(za(0, 0, 5).zenith_rad, 0.0, 1e-15);
  EXPECT_NEAR(za(0, 0, -1).zenith_rad, kPi, 1e-15);
  EXPECT_EQ(za(0, 0, 1).azimuth_rad, 0.0);
  EXPECT_NEAR(za(1, 1, std::sqrt(2.0)).zenith_rad, kPi / 4, 1e-15);
  EXPECT_NEAR(za(1, 1, std::sqrt(2.0)).azimuth_rad, kPi / 4, 1e-15);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 500; ++i) {
    const double zen = kPi * u(rng);
    const double az = 2 * kPi * u(rng);
    const ZenithAzimuth back = ZenithAzimuthFromEnu(EnuFromZenithAzimuth(zen, az));
    EXPECT_NEAR(back.zenith_rad, zen, 1e-12);
    EXPECT_NEAR(std::remainder(back.azimuth_rad - az, 2 * kPi), 0.0, 1e-9);
  }
  EXPECT_THROW(ZenithAzimuthFromEnu({0, 0, 0}), InputError);
  EXPECT_THROW(ZenithAzimuthFromEnu({NAN, 0, 1}), InputError);
}

TEST(DomeGrid, LatitudeTrapezoidIsHCotHalfH) {
  // Derivation check: sum_y cos(lat_y) h = h sum_{k=0}^{n} sin(k h) = h cot(h/2) for h = pi/n.
  for (int height : {3, 4, 16, 64, 513}) {
    const DomeGrid g = DomeGrid::FromHeight(height);
    const double h = g.RowStepRad();
    double sum = 0;
    for (int y = 0; y < height; ++y) sum += g.SolidAngleWeight(y) * h;
    EXPECT_NEAR(sum, h / std::tan(h / 2), 1e-13) << height;
  }
}

TEST(DomeGrid, RawWeightsIntegrateTo4PiAnd2PiWithinTheDerivedBound) {
  // sum over all W columns of cos(lat) dlat dlon = 4 pi (W/(W-1)) (h/2) cot(h/2): the duplicated
  // seam column adds 1/(W-1), the latitude trapezoid loses 1 - x cot x <= 1.1 x^2/3 (x = h/2 <= 1/2).
  for (int height : {8, 64, 512}) {
    const DomeGrid g = DomeGrid::FromHeight(height);
    const double h = g.RowStepRad();
    double raw = 0, raw_upper = 0;
    for (int y = 0; y < g.height_px; ++y) {
      for (int x = 0; x < g.width_px; ++x) {
        raw += g.SolidAngleWeight(y) * h * g.ColumnStepRad();
        raw_upper += g.SolidAngleWeight(y) * h * g.ColumnStepRad() * g.UpperHemisphereShare(y);
      }
    }
    const double bound = 1.0 / (g.width_px - 1) + 1.1 * h * h / 12;
    EXPECT_LT(std::abs(raw / (4 * kPi) - 1), bound) << height;
    EXPECT_GT(std::abs(raw / (4 * kPi) - 1), 0.0);
    // The upper rows are half of the symmetric row set: the same relative error against 2 pi.
    EXPECT_LT(std::abs(raw_upper / (2 * kPi) - 1), bound) << height;
  }
}

TEST(DomeGrid, PixelSolidAnglesSumTo4PiAndHemisphereTo2Pi) {
  for (int height : {3, 4, 7, 64, 255, 512}) {
    const DomeGrid g = DomeGrid::FromHeight(height);
    double all = 0, upper = 0;
    for (int y = 0; y < g.height_px; ++y) {
      for (int x = 0; x < g.width_px; ++x) {
        const double w = g.PixelSolidAngleSr(x, y);
        EXPECT_GE(w, 0.0);
        all += w;
        upper += w * g.UpperHemisphereShare(y);
      }
    }
    EXPECT_NEAR(all, 4 * kPi, 1e-12 * 4 * kPi) << height;
    EXPECT_NEAR(upper, 2 * kPi, 1e-12 * 2 * kPi) << height;
  }
  const DomeGrid g = DomeGrid::FromHeight(64);
  EXPECT_EQ(g.SolidAngleWeight(0), 0.0);
  EXPECT_EQ(g.SolidAngleWeight(63), 0.0);
  EXPECT_EQ(g.UpperHemisphereShare(31), 1.0);
  EXPECT_EQ(g.UpperHemisphereShare(32), 0.0);
  EXPECT_EQ(DomeGrid::FromHeight(65).UpperHemisphereShare(32), 0.5);
}

TEST(DomeGrid, HorizontalIrradianceOfUniformSkyIsPi) {
  // Integral of cos(theta) over the upper hemisphere = pi. Bound: the latitude rule for
  // f = sin(lat) cos(lat) on [0, pi/2] (|f''| <= 2) errs by <= pi h^2/12 (trapezoid, H odd) or
  // pi h^2/24 + h^2/8 (midpoint rows and the pole cell, H even), relative to 1/2, plus the
  // normalisation tan(h/2)/(h/2) - 1 <= 1.1 h^2/12.
  for (int height : {9, 16, 64, 65, 512}) {
    const DomeGrid g = DomeGrid::FromHeight(height);
    const double h = g.RowStepRad();
    double e = 0;
    for (int y = 0; y < g.height_px; ++y) {
      for (int x = 0; x < g.width_px; ++x) {
        const double up = g.DirectionEnu(x, y).z();
        e += g.PixelSolidAngleSr(x, y) * g.UpperHemisphereShare(y) * std::max(0.0, up);
      }
    }
    const double bound = h * h * (kPi / 6 + 0.25 + 1.1 / 12);
    EXPECT_LT(std::abs(e / kPi - 1), bound) << height;
  }
}

TEST(DomeGrid, ValidateRejectsBadShapes) {
  EXPECT_THROW((DomeGrid{10, 4}.Validate()), InputError);
  EXPECT_THROW((DomeGrid{2, 1}.Validate()), InputError);
  EXPECT_THROW((DomeGrid{0, 0}.Validate()), InputError);
  EXPECT_NO_THROW(DomeGrid::FromHeight(2).Validate());
  EXPECT_THROW(Dome(DomeGrid{8, 3}), InputError);
  EXPECT_THROW(DomeGrid::FromHeight(8).PixelFromDirectionEnu({0, 0, 0}), InputError);
  EXPECT_THROW(DomeGrid::FromHeight(8).PixelFromDirectionEnu({INFINITY, 0, 0}), InputError);
}

TEST(Dome, BilinearLookupByDirection) {
  Dome dome(DomeGrid::FromHeight(32));
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 64; ++x) dome.Set(x, y, Eigen::Vector3f(x, 100.0f * y, 1.0f));
  }
  // A linear field is reproduced exactly by bilinear interpolation.
  for (double x : {3.25, 30.5, 62.75}) {
    for (double y : {1.5, 7.25, 14.0}) {
      const Eigen::Vector3d v = dome.LookupEnu(dome.grid.DirectionEnu(x, y));
      EXPECT_NEAR(v.x(), x, 1e-9);
      EXPECT_NEAR(v.y(), 100 * y, 1e-7);
      EXPECT_NEAR(v.z(), 1.0, 1e-12);
    }
  }
  // At a pixel centre the pixel itself.
  EXPECT_LT((dome.LookupEnu(dome.grid.DirectionEnu(10, 5)) - Eigen::Vector3d(10, 500, 1)).norm(),
            1e-9);
  // Below the horizon zero; on it the last sky row (y = 15, latitude h/2), not a darker blend.
  EXPECT_EQ(dome.LookupEnu({1, 0, -0.01}), Eigen::Vector3d::Zero());
  EXPECT_NEAR(dome.LookupEnu({0, 1, 0}).y(), 1500.0, 1e-9);
  EXPECT_THROW(dome.LookupEnu({0, 0, 0}), InputError);
  Dome bad = dome;
  bad.rgb.pop_back();
  EXPECT_THROW(bad.LookupEnu({0, 0, 1}), InputError);
}

}  // namespace
}  // namespace skydome
