// The equirectangular camera against closed forms and CONTRACT.md's dome-grid formula.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "skydome/core/camera.hpp"

namespace skydome {
namespace {

constexpr int kHeight = 181;  // odd: the equator is a pixel row
constexpr int kWidth = 2 * kHeight;

Camera Panorama(int height = kHeight) {
  CameraIntrinsics in;
  in.model = CameraModel::kEquirectangular;
  in.width_px = 2 * height;
  in.height_px = height;
  return Camera::Create(in, "test");
}

void ExpectRay(const Camera& camera, double u, double v, const Eigen::Vector3d& expected) {
  const auto ray = camera.Unproject(Eigen::Vector2d(u, v));
  ASSERT_TRUE(ray.has_value()) << u << "," << v;
  EXPECT_LT((*ray - expected).norm(), 4e-15) << u << "," << v << ": " << ray->transpose();
}

TEST(EquirectangularCamera, ClosedFormDirections) {
  const Camera camera = Panorama();
  const double centre_u = (kWidth - 1) / 2.0, equator_v = (kHeight - 1) / 2.0;
  ExpectRay(camera, centre_u, equator_v, Eigen::Vector3d::UnitZ());        // centre: forward
  ExpectRay(camera, 17.0, 0.0, -Eigen::Vector3d::UnitY());                 // top row: up
  ExpectRay(camera, 250.0, kHeight - 1, Eigen::Vector3d::UnitY());         // bottom row: down
  ExpectRay(camera, 3 * (kWidth - 1) / 4.0, equator_v, Eigen::Vector3d::UnitX());  // right: +x
  ExpectRay(camera, (kWidth - 1) / 4.0, equator_v, -Eigen::Vector3d::UnitX());     // left: -x
  ExpectRay(camera, 0.0, equator_v, -Eigen::Vector3d::UnitZ());            // both edges: back
  ExpectRay(camera, kWidth - 1, equator_v, -Eigen::Vector3d::UnitZ());
  // Halfway up on the centre column: 45° above the axis.
  ExpectRay(camera, centre_u, equator_v / 2, Eigen::Vector3d(0, -1, 1).normalized());
}

TEST(EquirectangularCamera, IsTheDomeGridRotatedHalfATurnAboutZ) {
  // CONTRACT.md: pixel (x, y) of the dome grid has EXR direction (sin lon cos lat, sin lat,
  // cos lon cos lat), lat = π/2 - π y/(H-1), lon = π - 2π x/(W-1); the camera frame takes it as
  // (-X, -Y, Z). The same numbers through ENU: with x east, y down, z north, the zenith angle is
  // π y/(H-1) and the azimuth (from north, clockwise) 2π x/(W-1) - π.
  const Camera camera = Panorama();
  for (int y = 0; y < kHeight; y += 7) {
    for (int x = 0; x < kWidth; x += 5) {
      const double lat = M_PI / 2 - M_PI * y / (kHeight - 1);
      const double lon = M_PI - 2 * M_PI * x / (kWidth - 1);
      const Eigen::Vector3d exr(std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat));
      const auto ray = camera.Unproject(Eigen::Vector2d(x, y));
      ASSERT_TRUE(ray.has_value());
      EXPECT_LT((*ray - Eigen::Vector3d(-exr.x(), -exr.y(), exr.z())).norm(), 4e-15);
      const double east = ray->x(), north = ray->z(), up = -ray->y();
      EXPECT_NEAR(std::acos(std::clamp(up, -1.0, 1.0)), M_PI * y / (kHeight - 1), 1e-7);
      if (y != 0 && y != kHeight - 1 && x != 0 && x != kWidth - 1) {
        EXPECT_NEAR(std::atan2(east, north), 2 * M_PI * x / (kWidth - 1) - M_PI, 1e-12) << x << "," << y;
      }
    }
  }
}

TEST(EquirectangularCamera, WholeImageRoundTrip) {
  const Camera camera = Panorama(1000);
  const int width = camera.width_px(), height = camera.height_px();
  std::vector<Eigen::Vector3d> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  double worst_px = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = std::size_t(y) * width + x;
      ASSERT_TRUE(valid[i]);
      const auto pixel = camera.Project(rays[i]);
      ASSERT_TRUE(pixel.has_value());
      worst_px = std::max(worst_px, std::abs(pixel->y() - y));
      if (y == 0 || y == height - 1) continue;  // at a pole every column is the same direction
      // Columns 0 and W-1 are one direction: compare modulo a turn of W-1 columns.
      double du = std::remainder(pixel->x() - x, width - 1.0);
      worst_px = std::max(worst_px, std::abs(du));
    }
  }
  RecordProperty("worst_px", (std::ostringstream() << std::scientific << worst_px).str());
  EXPECT_LT(worst_px, 1e-9);
}

TEST(EquirectangularCamera, ProjectClosedForms) {
  const Camera camera = Panorama();
  const auto pixel = [&](const Eigen::Vector3d& ray) { return camera.Project(ray).value(); };
  EXPECT_LT((pixel({0, 0, 5}) - Eigen::Vector2d((kWidth - 1) / 2.0, (kHeight - 1) / 2.0)).norm(), 1e-12);
  EXPECT_NEAR(pixel({0, -2, 0}).y(), 0.0, 1e-12);
  EXPECT_NEAR(pixel({0, 2, 0}).y(), kHeight - 1, 1e-12);
  EXPECT_LT((pixel({1, 0, 0}) - Eigen::Vector2d(3 * (kWidth - 1) / 4.0, (kHeight - 1) / 2.0)).norm(), 1e-12);
  const Eigen::Vector2d back = pixel({0, 0, -1});
  EXPECT_TRUE(std::abs(back.x()) < 1e-12 || std::abs(back.x() - (kWidth - 1)) < 1e-12) << back.x();
  // Every non-zero ray has a pixel inside [0, W-1] x [0, H-1].
  for (double x : {-1.0, -1e-9, 0.0, 0.3}) {
    for (double y : {-1.0, 0.0, 1e-12, 2.0}) {
      for (double z : {-3.0, 0.0, 1.0}) {
        if (x == 0 && y == 0 && z == 0) continue;
        const auto p = camera.Project({x, y, z});
        ASSERT_TRUE(p.has_value());
        EXPECT_GE(p->x(), 0.0);
        EXPECT_LE(p->x(), kWidth - 1);
        EXPECT_GE(p->y(), 0.0);
        EXPECT_LE(p->y(), kHeight - 1);
      }
    }
  }
}

TEST(EquirectangularCamera, RowsBeyondThePolesHaveNoRay) {
  const Camera camera = Panorama();
  EXPECT_FALSE(camera.Unproject({10.0, -0.25}).has_value());
  EXPECT_FALSE(camera.Unproject({10.0, kHeight - 1 + 0.25}).has_value());
  // Columns are periodic, W-1 per turn.
  const auto a = camera.Unproject({-10.0, 40.0});
  const auto b = camera.Unproject({kWidth - 11.0, 40.0});
  ASSERT_TRUE(a && b);
  EXPECT_LT((*a - *b).norm(), 1e-14);
  EXPECT_NEAR(camera.max_field_angle_rad(), M_PI, 0.0);
}

}  // namespace
}  // namespace skydome
