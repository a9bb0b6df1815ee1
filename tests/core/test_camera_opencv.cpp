// Camera against OpenCV itself: cv::projectPoints (rational model, 4, 5 and 8 coefficients),
// cv::fisheye::projectPoints, cv::undistortPoints and cv::fisheye::undistortPoints.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "skydome/core/camera.hpp"

namespace skydome {
namespace {

constexpr double kAgreementPx = 1e-6;
// OpenCV's iterative undistortion run until it cannot improve: its default (5 iterations for the
// rational model, 10 and 1e-8 for the fisheye) is far from 1e-6 px.
const cv::TermCriteria kTightCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 1000, 1e-15);

CameraIntrinsics Intrinsics(CameraModel model, std::vector<double> distortion) {
  CameraIntrinsics in;
  in.model = model;
  in.width_px = 1920;
  in.height_px = 1080;
  in.fx_px = 1100.0;
  in.fy_px = 1090.0;
  in.cx_px = 962.3;
  in.cy_px = 537.1;
  in.distortion = std::move(distortion);
  return in;
}

cv::Matx33d CameraMatrix(const CameraIntrinsics& in) {
  return {in.fx_px, 0, in.cx_px, 0, in.fy_px, in.cy_px, 0, 0, 1};
}

// Points in front of the camera whose field angle stays below max_angle_rad, at various depths.
std::vector<cv::Point3d> RandomPointsInFront(double max_angle_rad, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < count; ++i) {
    const double theta = max_angle_rad * std::sqrt(unit(rng));
    const double phi = 2 * M_PI * unit(rng);
    const double depth = 0.5 + 20 * unit(rng);
    points.emplace_back(depth * std::sin(theta) * std::cos(phi), depth * std::sin(theta) * std::sin(phi),
                        depth * std::cos(theta));
  }
  return points;
}

std::vector<cv::Point2d> RandomPixelsInImage(const CameraIntrinsics& in, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, in.width_px - 0.5), v(-0.5, in.height_px - 0.5);
  std::vector<cv::Point2d> pixels;
  for (int i = 0; i < count; ++i) pixels.emplace_back(u(rng), v(rng));
  return pixels;
}

// A realistic set of each size. The 8-coefficient one looks like CALIB_RATIONAL_MODEL results:
// large numerator and denominator terms that nearly cancel.
const std::vector<double> kRational4 = {-0.21, 0.047, 8e-4, -3e-4};
const std::vector<double> kRational5 = {-0.12, 0.03, 1e-3, -5e-4, -4e-3};
const std::vector<double> kRational8 = {2.1, 0.9, 1.2e-4, -3.1e-4, 0.021, 2.45, 1.6, 0.15};

class RationalModel : public ::testing::TestWithParam<std::vector<double>> {};

TEST_P(RationalModel, ProjectMatchesCvProjectPoints) {
  const CameraIntrinsics in = Intrinsics(CameraModel::kOpenCV, GetParam());
  const Camera camera = Camera::Create(in, "test");
  const std::vector<cv::Point3d> points = RandomPointsInFront(55 * M_PI / 180, 5000, 1);
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), CameraMatrix(in), GetParam(), expected);
  double worst_px = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto pixel = camera.Project(Eigen::Vector3d(points[i].x, points[i].y, points[i].z));
    ASSERT_TRUE(pixel.has_value()) << i;
    worst_px = std::max(worst_px, std::hypot(pixel->x() - expected[i].x, pixel->y() - expected[i].y));
  }
  RecordProperty("worst_px", (std::ostringstream() << std::scientific << worst_px).str());
  EXPECT_LT(worst_px, kAgreementPx);
}

TEST_P(RationalModel, UnprojectMatchesCvUndistortPointsWithTightCriteria) {
  const CameraIntrinsics in = Intrinsics(CameraModel::kOpenCV, GetParam());
  const Camera camera = Camera::Create(in, "test");
  const std::vector<cv::Point2d> pixels = RandomPixelsInImage(in, 5000, 2);
  std::vector<cv::Point2d> undistorted;  // with P = K: the undistorted point's pinhole pixel
  cv::undistortPoints(pixels, undistorted, CameraMatrix(in), GetParam(), cv::noArray(), CameraMatrix(in),
                      kTightCriteria);
  double worst_px = 0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const auto ray = camera.Unproject(Eigen::Vector2d(pixels[i].x, pixels[i].y));
    ASSERT_TRUE(ray.has_value()) << i;
    EXPECT_NEAR(ray->norm(), 1.0, 1e-14);
    const double u = in.fx_px * ray->x() / ray->z() + in.cx_px;
    const double v = in.fy_px * ray->y() / ray->z() + in.cy_px;
    worst_px = std::max(worst_px, std::hypot(u - undistorted[i].x, v - undistorted[i].y));
  }
  RecordProperty("worst_px", (std::ostringstream() << std::scientific << worst_px).str());
  EXPECT_LT(worst_px, kAgreementPx);
}

TEST_P(RationalModel, DefaultCvUndistortPointsIsNotEnough) {
  // Documents why the criteria above are needed: OpenCV's default 5 iterations miss by far more.
  const CameraIntrinsics in = Intrinsics(CameraModel::kOpenCV, GetParam());
  const Camera camera = Camera::Create(in, "test");
  const std::vector<cv::Point2d> corner = {{0.0, 0.0}};
  std::vector<cv::Point2d> loose, tight;
  cv::undistortPoints(corner, loose, CameraMatrix(in), GetParam(), cv::noArray(), CameraMatrix(in));
  cv::undistortPoints(corner, tight, CameraMatrix(in), GetParam(), cv::noArray(), CameraMatrix(in),
                      kTightCriteria);
  const double default_error_px = std::hypot(loose[0].x - tight[0].x, loose[0].y - tight[0].y);
  RecordProperty("default_error_px", (std::ostringstream() << std::scientific << default_error_px).str());
  EXPECT_GT(default_error_px, 1e-3);
  const auto ray = camera.Unproject(Eigen::Vector2d(0.0, 0.0));
  ASSERT_TRUE(ray.has_value());
  EXPECT_NEAR(in.fx_px * ray->x() / ray->z() + in.cx_px, tight[0].x, kAgreementPx);
}

INSTANTIATE_TEST_SUITE_P(FourFiveAndEightCoefficients, RationalModel,
                         ::testing::Values(kRational4, kRational5, kRational8));

// A wide equidistant lens, about 200° across the diagonal at this focal length.
const cv::Vec4d kFisheye(0.05, -0.01, 0.003, -5e-4);

CameraIntrinsics FisheyeIntrinsics() {
  CameraIntrinsics in = Intrinsics(CameraModel::kFisheye, {kFisheye[0], kFisheye[1], kFisheye[2], kFisheye[3]});
  in.fx_px = 520.0;
  in.fy_px = 521.5;
  return in;
}

TEST(FisheyeModel, ProjectMatchesCvFisheyeProjectPoints) {
  const CameraIntrinsics in = FisheyeIntrinsics();
  const Camera camera = Camera::Create(in, "test");
  // cv::fisheye takes θ = atan(r) and so only knows the front half-space.
  const std::vector<cv::Point3d> points = RandomPointsInFront(89 * M_PI / 180, 5000, 3);
  std::vector<cv::Point2d> expected;
  cv::fisheye::projectPoints(points, expected, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), CameraMatrix(in), kFisheye);
  double worst_px = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto pixel = camera.Project(Eigen::Vector3d(points[i].x, points[i].y, points[i].z));
    ASSERT_TRUE(pixel.has_value()) << i;
    worst_px = std::max(worst_px, std::hypot(pixel->x() - expected[i].x, pixel->y() - expected[i].y));
  }
  RecordProperty("worst_px", (std::ostringstream() << std::scientific << worst_px).str());
  EXPECT_LT(worst_px, kAgreementPx);
}

TEST(FisheyeModel, UnprojectMatchesCvFisheyeUndistortPointsWithTightCriteria) {
  const CameraIntrinsics in = FisheyeIntrinsics();
  const Camera camera = Camera::Create(in, "test");
  // Pixels within 80° of the axis, where cv's pinhole-plane answer is well conditioned.
  std::vector<cv::Point2d> pixels;
  for (const cv::Point3d& p : RandomPointsInFront(80 * M_PI / 180, 5000, 4)) {
    const auto pixel = camera.Project(Eigen::Vector3d(p.x, p.y, p.z));
    ASSERT_TRUE(pixel.has_value());
    pixels.emplace_back(pixel->x(), pixel->y());
  }
  std::vector<cv::Point2d> undistorted;
  cv::fisheye::undistortPoints(pixels, undistorted, CameraMatrix(in), kFisheye, cv::noArray(), CameraMatrix(in),
                               kTightCriteria);
  double worst_px = 0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const auto ray = camera.Unproject(Eigen::Vector2d(pixels[i].x, pixels[i].y));
    ASSERT_TRUE(ray.has_value()) << i;
    const double u = in.fx_px * ray->x() / ray->z() + in.cx_px;
    const double v = in.fy_px * ray->y() / ray->z() + in.cy_px;
    worst_px = std::max(worst_px, std::hypot(u - undistorted[i].x, v - undistorted[i].y));
  }
  RecordProperty("worst_px", (std::ostringstream() << std::scientific << worst_px).str());
  EXPECT_LT(worst_px, kAgreementPx);
}

TEST(PinholeModel, MatchesCvProjectPointsWithoutDistortion) {
  CameraIntrinsics in = Intrinsics(CameraModel::kPinhole, {});
  const Camera camera = Camera::Create(in, "test");
  const std::vector<cv::Point3d> points = RandomPointsInFront(70 * M_PI / 180, 2000, 5);
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), CameraMatrix(in), cv::noArray(), expected);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto pixel = camera.Project(Eigen::Vector3d(points[i].x, points[i].y, points[i].z));
    ASSERT_TRUE(pixel.has_value());
    EXPECT_NEAR(pixel->x(), expected[i].x, kAgreementPx);
    EXPECT_NEAR(pixel->y(), expected[i].y, kAgreementPx);
  }
}

// Where the tangential terms fold the image, cv::projectPoints' Jacobian (by central differences)
// changes sign; Project must refuse exactly there and agree with cv elsewhere.
TEST(RationalModel, TangentialFoldFollowsTheSignOfCvJacobian) {
  const std::vector<double> coefficients = {0.0, 0.0, 0.4, -0.25};
  const CameraIntrinsics in = Intrinsics(CameraModel::kOpenCV, coefficients);
  const Camera camera = Camera::Create(in, "test");
  const cv::Matx33d K = CameraMatrix(in);
  const auto cv_pixel = [&](double x, double y) {
    std::vector<cv::Point2d> out;
    cv::projectPoints(std::vector<cv::Point3d>{{x, y, 1.0}}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K,
                      coefficients, out);
    return out[0];
  };
  int refused = 0, accepted = 0;
  const double h = 1e-6;
  for (double x = -1.5; x <= 1.5; x += 0.05) {
    for (double y = -1.5; y <= 1.5; y += 0.05) {
      const cv::Point2d dx = (cv_pixel(x + h, y) - cv_pixel(x - h, y)) * (0.5 / h);
      const cv::Point2d dy = (cv_pixel(x, y + h) - cv_pixel(x, y - h)) * (0.5 / h);
      const double det = (dx.x * dy.y - dx.y * dy.x) / (in.fx_px * in.fy_px);
      const auto pixel = camera.Project(Eigen::Vector3d(x, y, 1.0));
      if (det > 1e-6) {
        ASSERT_TRUE(pixel.has_value()) << x << " " << y;
        const cv::Point2d expected = cv_pixel(x, y);
        EXPECT_NEAR(pixel->x(), expected.x, kAgreementPx);
        EXPECT_NEAR(pixel->y(), expected.y, kAgreementPx);
        ++accepted;
      } else if (det < -1e-6) {
        EXPECT_FALSE(pixel.has_value()) << x << " " << y;
        ++refused;
      }
    }
  }
  EXPECT_GT(refused, 100);
  EXPECT_GT(accepted, 100);
}

}  // namespace
}  // namespace skydome
