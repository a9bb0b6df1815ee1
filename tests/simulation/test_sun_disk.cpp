// The sun disk: its radiance integrated over the sky by an independent quadrature (a tangent-
// plane grid around the sun, exact solid-angle Jacobian) gives back the direct irradiance.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/simulation/sun_disk.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// Integral of f(direction) over a square of the tangent plane at `centre`, half-width `half`
// (tan of the angle), n x n midpoint cells; dOmega = du dv / (1 + u^2 + v^2)^1.5.
template <class F>
double IntegrateAround(const Eigen::Vector3d& centre, double half, int n, F f) {
  const Eigen::Vector3d e1 = centre.unitOrthogonal();
  const Eigen::Vector3d e2 = centre.cross(e1);
  const double h = 2 * half / n;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double u = -half + (i + 0.5) * h, v = -half + (j + 0.5) * h;
      const Eigen::Vector3d d = centre + u * e1 + v * e2;
      sum += f(d.normalized()) * h * h / std::pow(1 + u * u + v * v, 1.5);
    }
  }
  return sum;
}

TEST(SunDisk, RadianceIntegratesToTheDirectIrradiance) {
  const Eigen::Vector3d sun = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (double u : {0.0, 0.6, 1.0}) {
    SunDisk disk;
    disk.limb_darkening_u = u;
    const double e = 900.0;  // W m^-2
    const double total = IntegrateAround(sun, std::tan(0.3 * kDeg), 1500, [&](const Eigen::Vector3d& d) {
      return disk.Radiance(d, sun, e);
    });
    EXPECT_NEAR(total / e, 1.0, 2e-4) << u;
  }
}

TEST(SunDisk, SizeAndLimbDarkening) {
  const SunDisk disk;  // 0.53 deg, u = 0.6
  EXPECT_NEAR(disk.AngularRadiusRad(), 0.265 * kDeg, 1e-15);
  // Solid angle of a small cap: pi r^2 (1 - r^2/12 ...): 6.7213e-5 sr.
  const double r = 0.265 * kDeg;
  EXPECT_NEAR(disk.SolidAngleSr(), kPi * r * r * (1 - r * r / 12), 1e-15);
  EXPECT_NEAR(disk.SolidAngleSr(), 6.7213e-5, 1e-8);
  EXPECT_DOUBLE_EQ(disk.LimbDarkening(0), 1.0);
  // Half-way out, mu = sqrt(3)/2 (to the small-angle approximation of r/R).
  EXPECT_NEAR(disk.LimbDarkening(r / 2), 1 - 0.6 * (1 - std::sqrt(0.75)), 1e-5);
  EXPECT_NEAR(disk.LimbDarkening(r * 0.999999), 1 - 0.6, 2e-3);
  EXPECT_EQ(disk.LimbDarkening(r * 1.0001), 0.0);
  EXPECT_EQ(disk.Radiance(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1), 1000.0), 0.0);
  // The centre is brighter than the mean E / Omega by 1 / (1 - u/3) = 1.25.
  EXPECT_NEAR(disk.Radiance(0.0, 1.0) * disk.SolidAngleSr(), 1.25, 1e-12);
}

TEST(SunDisk, ValidateRejectsBadValues) {
  SunDisk d;
  d.angular_diameter_deg = 0;
  EXPECT_THROW(d.Validate(), InputError);
  d = {};
  d.limb_darkening_u = 1.5;
  EXPECT_THROW(d.Validate(), InputError);
  d = {};
  d.angular_diameter_deg = NAN;
  EXPECT_THROW(d.Validate(), InputError);
  EXPECT_NO_THROW(SunDisk{}.Validate());
}

}  // namespace
}  // namespace skydome
