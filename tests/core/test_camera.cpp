// Camera: the pixel-centre convention, round trips over whole images, the edges of the valid domain
// against closed forms, the vectorised forms, and the validation of the intrinsics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/calib3d.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "skydome/core/camera.hpp"
#include "skydome/core/error.hpp"

namespace skydome {
namespace {

constexpr double kRoundTripPx = 1e-9;

CameraIntrinsics Intrinsics(CameraModel model, std::vector<double> distortion, int width = 1920,
                            int height = 1080) {
  CameraIntrinsics in;
  in.model = model;
  in.width_px = width;
  in.height_px = height;
  in.fx_px = 1000.0;
  in.fy_px = 1000.0;
  in.cx_px = (width - 1) / 2.0;
  in.cy_px = (height - 1) / 2.0;
  in.distortion = std::move(distortion);
  return in;
}

cv::Point2d CvProject(const CameraIntrinsics& in, const Eigen::Vector3d& p) {
  const cv::Matx33d K(in.fx_px, 0, in.cx_px, 0, in.fy_px, in.cy_px, 0, 0, 1);
  std::vector<cv::Point2d> out;
  cv::projectPoints(std::vector<cv::Point3d>{{p.x(), p.y(), p.z()}}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K,
                    in.distortion, out);
  return out[0];
}

// ---------------------------------------------------------------- pixel-centre convention

TEST(CameraPixelCentre, CentredPrincipalPointUnprojectsToOpticalAxis) {
  for (CameraModel model : {CameraModel::kPinhole, CameraModel::kOpenCV, CameraModel::kFisheye}) {
    std::vector<double> distortion;
    if (model == CameraModel::kOpenCV) distortion = {-0.2, 0.05, 1e-3, 2e-3, 0.01};
    if (model == CameraModel::kFisheye) distortion = {0.02, -0.01, 0.0, 0.0};
    const Camera camera = Camera::Create(Intrinsics(model, distortion, 640, 480), "test");
    const auto ray = camera.Unproject(Eigen::Vector2d(319.5, 239.5));
    ASSERT_TRUE(ray.has_value()) << ToString(model);
    EXPECT_EQ(*ray, Eigen::Vector3d::UnitZ()) << ToString(model);
    const auto pixel = camera.Project(Eigen::Vector3d(0, 0, 3));
    ASSERT_TRUE(pixel.has_value());
    EXPECT_EQ(*pixel, Eigen::Vector2d(319.5, 239.5)) << ToString(model);
  }
}

TEST(CameraPixelCentre, ImageRaysAreRowMajorAtIntegerCentres) {
  // 4 x 3 pinhole, centre (1.5, 1): pixel (x, y) looks along (x - 1.5, y - 1, f) / norm.
  CameraIntrinsics in = Intrinsics(CameraModel::kPinhole, {}, 4, 3);
  in.fx_px = 2.0;
  in.fy_px = 4.0;
  const Camera camera = Camera::Create(in, "test");
  std::vector<Eigen::Vector3d> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  ASSERT_EQ(rays.size(), 12u);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      const Eigen::Vector3d expected = Eigen::Vector3d((x - 1.5) / 2.0, (y - 1.0) / 4.0, 1.0).normalized();
      EXPECT_TRUE(valid[y * 4 + x]);
      EXPECT_LT((rays[y * 4 + x] - expected).norm(), 1e-15) << x << "," << y;
    }
  }
}

TEST(CameraPixelCentre, InImageCoversHalfPixelBorders) {
  const Camera camera = Camera::Create(Intrinsics(CameraModel::kPinhole, {}, 4, 3), "test");
  EXPECT_TRUE(camera.InImage({-0.5, -0.5}));
  EXPECT_TRUE(camera.InImage({3.49, 2.49}));
  EXPECT_FALSE(camera.InImage({3.5, 1.0}));
  EXPECT_FALSE(camera.InImage({1.0, -0.51}));
}

// ---------------------------------------------------------------- round trips over whole images

// Every valid pixel centre -> ray -> pixel; returns the valid flags.
std::vector<std::uint8_t> ExpectImageRoundTrip(const Camera& camera) {
  std::vector<Eigen::Vector3d> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  const int width = camera.width_px();
  std::vector<Eigen::Vector2d> back(rays.size());
  std::vector<std::uint8_t> back_valid(rays.size());
  camera.ProjectMany(rays, back, back_valid);
  double worst_px = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (!valid[i]) continue;
    EXPECT_TRUE(back_valid[i]) << i;
    const Eigen::Vector2d pixel(double(i % width), double(i / width));
    worst_px = std::max(worst_px, (back[i] - pixel).norm());
  }
  ::testing::Test::RecordProperty("worst_px", (std::ostringstream() << std::scientific << worst_px).str());
  EXPECT_LT(worst_px, kRoundTripPx) << ToString(camera.model());
  return valid;
}

std::size_t CountValid(const std::vector<std::uint8_t>& valid) {
  return std::size_t(std::count(valid.begin(), valid.end(), std::uint8_t{1}));
}

TEST(CameraRoundTrip, WholeImagePinhole) {
  const Camera camera = Camera::Create(Intrinsics(CameraModel::kPinhole, {}), "test");
  EXPECT_EQ(CountValid(ExpectImageRoundTrip(camera)), 1920u * 1080u);
}

TEST(CameraRoundTrip, WholeImageOpenCVEightCoefficients) {
  CameraIntrinsics in = Intrinsics(CameraModel::kOpenCV, {2.1, 0.9, 1.2e-4, -3.1e-4, 0.021, 2.45, 1.6, 0.15});
  in.cx_px = 955.2;  // off centre, as calibrations are
  in.cy_px = 544.9;
  EXPECT_EQ(CountValid(ExpectImageRoundTrip(Camera::Create(in, "test"))), 1920u * 1080u);
}

TEST(CameraRoundTrip, WholeImageOpenCVStrongBarrelFoldingInsideTheImage) {
  CameraIntrinsics in = Intrinsics(CameraModel::kOpenCV, {-0.32, 0.11, 2e-3, -1.5e-3, -0.015});
  in.fx_px = in.fy_px = 900.0;
  const std::vector<std::uint8_t> valid = ExpectImageRoundTrip(Camera::Create(in, "test"));
  // The radial part's maximum, sampled densely here: r_d = r (1 - 0.32 r² + 0.11 r⁴ - 0.015 r⁶)
  // peaks near r = 1.8 at r_d near 1.1, inside the image's corners (1.22). The tangential terms
  // move points by at most 3 |p| r² = 0.025 there, so the edge by no more.
  double r_d_fold = 0;
  for (double r = 0; r < 3; r += 1e-6) {
    const double s = r * r;
    const double r_d = r * (1 - 0.32 * s + 0.11 * s * s - 0.015 * s * s * s);
    if (r_d < r_d_fold) break;
    r_d_fold = r_d;
  }
  EXPECT_NEAR(r_d_fold, 1.1, 0.05);
  std::size_t refused = 0;
  for (std::size_t i = 0; i < valid.size(); ++i) {
    const double rho = std::hypot(double(i % 1920) - in.cx_px, double(i / 1920) - in.cy_px) / in.fx_px;
    if (rho < r_d_fold - 0.03) EXPECT_TRUE(valid[i]) << i;
    if (rho > r_d_fold + 0.03) EXPECT_FALSE(valid[i]) << i;
    refused += !valid[i];
  }
  EXPECT_GT(refused, 1000u);
}

TEST(CameraRoundTrip, WholeImageFisheye) {
  CameraIntrinsics in = Intrinsics(CameraModel::kFisheye, {0.05, -0.01, 0.003, -5e-4});
  in.fx_px = in.fy_px = 520.0;
  EXPECT_EQ(CountValid(ExpectImageRoundTrip(Camera::Create(in, "test"))), 1920u * 1080u);
}

TEST(CameraRoundTrip, RaysThroughProjectAndUnproject) {
  CameraIntrinsics in = Intrinsics(CameraModel::kOpenCV, {-0.12, 0.03, 1e-3, -5e-4, -4e-3});
  const Camera camera = Camera::Create(in, "test");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-0.9, 0.9);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d ray = Eigen::Vector3d(xy(rng), xy(rng), 1.0).normalized();
    const auto pixel = camera.Project(ray);
    ASSERT_TRUE(pixel.has_value());
    const auto back = camera.Unproject(*pixel);
    ASSERT_TRUE(back.has_value());
    EXPECT_LT((*back - ray).norm(), 1e-12);
  }
}

// ---------------------------------------------------------------- the edge of the valid domain

TEST(CameraDomain, RaysBehindOrInThePlaneOfAPerspectiveCameraAreRefused) {
  for (CameraModel model : {CameraModel::kPinhole, CameraModel::kOpenCV}) {
    const std::vector<double> distortion =
        model == CameraModel::kOpenCV ? std::vector<double>{-0.1, 0.01, 0, 0} : std::vector<double>{};
    const CameraIntrinsics in = Intrinsics(model, distortion);
    const Camera camera = Camera::Create(in, "test");
    EXPECT_FALSE(camera.Project({0.1, 0.2, -1.0}).has_value());
    EXPECT_FALSE(camera.Project({0.1, 0.2, 0.0}).has_value());
    EXPECT_FALSE(camera.Project({0.0, 0.0, -1.0}).has_value());
    // cv::projectPoints happily mirrors such a point into the image: that is what we refuse.
    const cv::Point2d mirrored = CvProject(in, {0.1, 0.2, -1.0});
    EXPECT_TRUE(std::isfinite(mirrored.x) && std::isfinite(mirrored.y));
  }
}

TEST(CameraDomain, ZeroAndNonFiniteInputsAreRefused) {
  for (CameraModel model :
       {CameraModel::kPinhole, CameraModel::kOpenCV, CameraModel::kFisheye, CameraModel::kEquirectangular}) {
    std::vector<double> distortion;
    if (model == CameraModel::kOpenCV) distortion = {-0.1, 0.01, 0, 0};
    if (model == CameraModel::kFisheye) distortion = {0, 0, 0, 0};
    const int width = model == CameraModel::kEquirectangular ? 2000 : 1920;
    const int height = model == CameraModel::kEquirectangular ? 1000 : 1080;
    const Camera camera = Camera::Create(Intrinsics(model, distortion, width, height), "test");
    EXPECT_FALSE(camera.Project(Eigen::Vector3d::Zero()).has_value()) << ToString(model);
    EXPECT_FALSE(camera.Project({NAN, 0, 1}).has_value()) << ToString(model);
    EXPECT_FALSE(camera.Project({0, INFINITY, 1}).has_value()) << ToString(model);
    EXPECT_FALSE(camera.Unproject({NAN, 3.0}).has_value()) << ToString(model);
    EXPECT_FALSE(camera.Unproject({3.0, INFINITY}).has_value()) << ToString(model);
  }
}

// r_d(r) = r (1 - r²/2) has its maximum at r = sqrt(2/3), where r_d = (2/3) sqrt(2/3).
TEST(CameraDomain, BarrelDistortionThatFoldsBackHasItsClosedFormBound) {
  const CameraIntrinsics in = Intrinsics(CameraModel::kOpenCV, {-0.5, 0.0, 0.0, 0.0});
  const Camera camera = Camera::Create(in, "test");
  const double r_fold = std::sqrt(2.0 / 3.0);
  const double r_d_fold = 2.0 / 3.0 * r_fold;
  EXPECT_NEAR(camera.max_field_angle_rad(), std::atan(r_fold), 1e-12);

  // Ray just inside / beyond the fold.
  EXPECT_TRUE(camera.Project({0.999 * r_fold, 0.0, 1.0}).has_value());
  EXPECT_FALSE(camera.Project({1.001 * r_fold, 0.0, 1.0}).has_value());
  EXPECT_FALSE(camera.Project({0.6, 0.8, 1.0}).has_value());  // r = 1

  // cv::projectPoints sends r = 1 (beyond the fold) to r_d = 1/2, the same pixel as the r < r_fold
  // root of r - r³/2 = 1/2; our Unproject of that pixel gives the root inside the fold.
  const cv::Point2d folded = CvProject(in, {0.6, 0.8, 1.0});
  const auto ray = camera.Unproject(Eigen::Vector2d(folded.x, folded.y));
  ASSERT_TRUE(ray.has_value());
  const double r = std::hypot(ray->x(), ray->y()) / ray->z();
  EXPECT_NEAR(r - r * r * r / 2, 0.5, 1e-12);
  EXPECT_LT(r, r_fold);
  EXPECT_NEAR(ray->y() / ray->x(), 0.8 / 0.6, 1e-12);

  // Pixels beyond the fold's image: no ray, over the whole image, at exactly the closed-form radius.
  std::vector<Eigen::Vector3d> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  std::size_t refused = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const double u = double(i % 1920), v = double(i / 1920);
    const double rho = std::hypot(u - in.cx_px, v - in.cy_px) / in.fx_px;
    if (std::abs(rho - r_d_fold) < 1e-9) continue;
    EXPECT_EQ(bool(valid[i]), rho < r_d_fold) << u << "," << v;
    if (!valid[i]) {
      ++refused;
      EXPECT_TRUE(std::isnan(rays[i].x()));
    }
  }
  EXPECT_GT(refused, 100000u);
}

// g = 1 / (1 - r²): a pole at r = 1 (45°), r_d = r / (1 - r²) rising to infinity before it.
TEST(CameraDomain, RationalPoleBoundsTheField) {
  const CameraIntrinsics in = Intrinsics(CameraModel::kOpenCV, {0, 0, 0, 0, 0, -1.0, 0, 0});
  const Camera camera = Camera::Create(in, "test");
  EXPECT_NEAR(camera.max_field_angle_rad(), M_PI / 4, 1e-12);
  EXPECT_TRUE(camera.Project({0.99, 0.0, 1.0}).has_value());
  EXPECT_FALSE(camera.Project({1.01, 0.0, 1.0}).has_value());
  // cv::projectPoints flips the point beyond the pole to the other side of the image.
  EXPECT_LT(CvProject(in, {1.01, 0.0, 1.0}).x, in.cx_px);
  // Far pixels still have a ray, just inside the pole: r / (1 - r²) = 50.
  const auto ray = camera.Unproject(Eigen::Vector2d(in.cx_px + 50 * in.fx_px, in.cy_px));
  ASSERT_TRUE(ray.has_value());
  EXPECT_NEAR(ray->x() / ray->z(), (-1 + std::sqrt(1 + 4 * 50.0 * 50.0)) / 100, 1e-12);
}

TEST(CameraDomain, MonotoneDistortionReachesAlmostNinetyDegrees) {
  const Camera camera = Camera::Create(Intrinsics(CameraModel::kOpenCV, {-0.12, 0.03, 0, 0, 0}), "test");
  // 1 - 0.36 s + 0.15 s² > 0 for all s: no fold, the search's bound r = 1e6 remains.
  EXPECT_NEAR(camera.max_field_angle_rad(), std::atan(1e6), 1e-12);
  const Camera pinhole = Camera::Create(Intrinsics(CameraModel::kPinhole, {}), "test");
  EXPECT_EQ(pinhole.max_field_angle_rad(), M_PI / 2);
}

// θ_d = θ (1 - 0.3 θ²) peaks at θ = 1/sqrt(0.9), where θ_d = (2/3) / sqrt(0.9).
TEST(CameraDomain, FisheyeBeyondTheMaximumOfThetaDIsRefused) {
  const CameraIntrinsics in = Intrinsics(CameraModel::kFisheye, {-0.3, 0, 0, 0});
  const Camera camera = Camera::Create(in, "test");
  const double theta_max = 1 / std::sqrt(0.9);
  const double theta_d_max = 2.0 / 3.0 * theta_max;
  EXPECT_NEAR(camera.max_field_angle_rad(), theta_max, 1e-12);
  const auto at_angle = [](double theta) { return Eigen::Vector3d(std::sin(theta), 0, std::cos(theta)); };
  EXPECT_TRUE(camera.Project(at_angle(theta_max - 1e-6)).has_value());
  EXPECT_FALSE(camera.Project(at_angle(theta_max + 1e-6)).has_value());
  const auto pixel = camera.Project(at_angle(0.9));
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR(pixel->x(), in.cx_px + in.fx_px * 0.9 * (1 - 0.3 * 0.81), 1e-9);
  EXPECT_FALSE(camera.Unproject({in.cx_px + in.fx_px * (theta_d_max + 1e-6), in.cy_px}).has_value());
  const auto ray = camera.Unproject({in.cx_px, in.cy_px + in.fy_px * (theta_d_max - 1e-3)});
  ASSERT_TRUE(ray.has_value());
  const double theta = std::acos(ray->z());
  EXPECT_NEAR(theta * (1 - 0.3 * theta * theta), theta_d_max - 1e-3, 1e-12);
  EXPECT_LT(theta, theta_max);
}

TEST(CameraDomain, FisheyeSeesBehindItsPlaneUpToItsField) {
  // Equidistant without distortion: θ_d = θ, valid to (not at) 180°.
  const CameraIntrinsics in = Intrinsics(CameraModel::kFisheye, {0, 0, 0, 0});
  const Camera camera = Camera::Create(in, "test");
  EXPECT_NEAR(camera.max_field_angle_rad(), M_PI, 1e-12);
  const double theta = 2 * M_PI / 3;  // 120°, Z < 0
  const Eigen::Vector3d ray(0, std::sin(theta), std::cos(theta));
  const auto pixel = camera.Project(ray);
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR(pixel->x(), in.cx_px, 1e-9);
  EXPECT_NEAR(pixel->y(), in.cy_px + in.fy_px * theta, 1e-9);
  const auto back = camera.Unproject(*pixel);
  ASSERT_TRUE(back.has_value());
  EXPECT_LT((*back - ray).norm(), 1e-14);
  EXPECT_FALSE(camera.Project({0, 0, -1}).has_value());
  EXPECT_FALSE(camera.Unproject({in.cx_px + in.fx_px * (M_PI + 1e-6), in.cy_px}).has_value());
}

// ---------------------------------------------------------------- vectorised forms

TEST(CameraBatch, ManyFormsEqualTheSingleForms) {
  const Camera camera = Camera::Create(Intrinsics(CameraModel::kOpenCV, {-0.5, 0.0, 1e-3, 0.0}), "test");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(-1.5, 1.5), z(-0.5, 1.0), px(-200, 2100);
  std::vector<Eigen::Vector3d> rays(5000);
  std::vector<Eigen::Vector2d> pixels(5000);
  for (auto& r : rays) r = {xy(rng), xy(rng), z(rng)};
  for (auto& p : pixels) p = {px(rng), px(rng)};
  std::vector<Eigen::Vector2d> projected(rays.size());
  std::vector<Eigen::Vector3d> unprojected(pixels.size());
  std::vector<std::uint8_t> projected_valid(rays.size()), unprojected_valid(pixels.size());
  camera.ProjectMany(rays, projected, projected_valid);
  camera.UnprojectMany(pixels, unprojected, unprojected_valid);
  int valid_count = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const auto one = camera.Project(rays[i]);
    ASSERT_EQ(bool(projected_valid[i]), one.has_value());
    if (one) {
      EXPECT_EQ(projected[i], *one);
      ++valid_count;
    } else {
      EXPECT_TRUE(projected[i].array().isNaN().all());
    }
    const auto ray = camera.Unproject(pixels[i]);
    ASSERT_EQ(bool(unprojected_valid[i]), ray.has_value());
    if (ray) EXPECT_EQ(unprojected[i], *ray);
  }
  EXPECT_GT(valid_count, 100);
  EXPECT_LT(valid_count, 4900);
}

TEST(CameraBatch, FloatImageIsTheDoubleImageRounded) {
  const Camera camera = Camera::Create(Intrinsics(CameraModel::kFisheye, {0.05, -0.01, 0, 0}, 320, 240), "test");
  std::vector<Eigen::Vector3d> rays_d;
  std::vector<Eigen::Vector3f> rays_f;
  std::vector<std::uint8_t> valid_d, valid_f;
  camera.UnprojectImage(rays_d, valid_d);
  camera.UnprojectImage(rays_f, valid_f);
  ASSERT_EQ(valid_d, valid_f);
  for (std::size_t i = 0; i < rays_d.size(); ++i) EXPECT_EQ(rays_f[i], rays_d[i].cast<float>());
}

// The whole-image form takes a mirrored pixel's ray from its twin; it must still be Unproject's
// ray to the bit, for every pixel, with and without the symmetry (and a fold inside the image).
TEST(CameraBatch, ImageRaysAreUnprojectToTheBitMirroredOrNot) {
  struct Case {
    CameraIntrinsics in;
    bool mirrors;
  };
  std::vector<Case> cases;
  cases.push_back({Intrinsics(CameraModel::kPinhole, {}, 64, 48), true});
  cases.push_back({Intrinsics(CameraModel::kOpenCV, {-0.06, 0.01, 0, 0, 0}, 64, 48), true});
  cases.push_back({Intrinsics(CameraModel::kOpenCV, {-0.4, 0.05, 0, 0, 0.01, 0.1, 0.0, 0.02}, 80, 60), true});
  cases.push_back({Intrinsics(CameraModel::kOpenCV, {-1.2, 0, 0, 0}, 96, 64), true});  // folds inside
  cases.push_back({Intrinsics(CameraModel::kOpenCV, {-0.2, 0.0, 1e-3, -2e-3}, 64, 48), false});  // tangential
  cases.push_back({Intrinsics(CameraModel::kOpenCV, {-0.2, 0.01, 0, 0}, 63, 47), false});  // centre on a pixel
  Case off = {Intrinsics(CameraModel::kOpenCV, {-0.2, 0.01, 0, 0}, 64, 48), true};
  off.in.cx_px = 20.5;  // between centres but off the middle: only some pixels have a twin
  off.in.cy_px = 30.5;
  cases.push_back(off);
  Case skew = {Intrinsics(CameraModel::kPinhole, {}, 64, 48), false};
  skew.in.cx_px = 31.25;
  cases.push_back(skew);
  for (Case& c : cases) {
    c.in.fx_px = c.in.fy_px = 0.8 * c.in.width_px;
    const Camera camera = Camera::Create(c.in, "test");
    EXPECT_EQ(camera.MirrorsPixels(), c.mirrors) << c.in.width_px;
    std::vector<Eigen::Vector3d> rays;
    std::vector<Eigen::Vector3f> rays_f;
    std::vector<std::uint8_t> valid, valid_f;
    camera.UnprojectImage(rays, valid);
    camera.UnprojectImage(rays_f, valid_f);
    ASSERT_EQ(valid, valid_f);
    std::size_t refused = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Eigen::Vector2d pixel(double(i % c.in.width_px), double(i / c.in.width_px));
      const auto ray = camera.Unproject(pixel);
      ASSERT_EQ(bool(valid[i]), ray.has_value()) << pixel.transpose();
      if (!ray) {
        ++refused;
        EXPECT_TRUE(rays[i].array().isNaN().all());
        continue;
      }
      EXPECT_EQ(std::memcmp(rays[i].data(), ray->data(), sizeof(double) * 3), 0)
          << pixel.transpose() << ": " << rays[i].transpose() << " against " << ray->transpose();
      EXPECT_EQ(rays_f[i], ray->cast<float>());
    }
    if (c.in.distortion.size() == 4 && c.in.distortion[0] == -1.2) EXPECT_GT(refused, 100u);
  }
}

TEST(CameraBatch, MismatchedSpansThrow) {
  const Camera camera = Camera::Create(Intrinsics(CameraModel::kPinhole, {}), "test");
  std::vector<Eigen::Vector3d> rays(3);
  std::vector<Eigen::Vector2d> pixels(2);
  std::vector<std::uint8_t> valid(3);
  EXPECT_THROW(camera.ProjectMany(rays, pixels, valid), std::invalid_argument);
  EXPECT_THROW(camera.UnprojectMany(pixels, rays, valid), std::invalid_argument);
}

// ---------------------------------------------------------------- validation

void ExpectInputErrorNaming(const CameraIntrinsics& in, const std::string& what) {
  try {
    Camera::Create(in, "cameras.left");
    ADD_FAILURE() << "no error for " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cameras.left"), std::string::npos) << e.what();
  }
}

TEST(CameraCreate, RejectsBadIntrinsicsNamingTheCamera) {
  const CameraIntrinsics good = Intrinsics(CameraModel::kOpenCV, {-0.1, 0.01, 0, 0, 0});
  EXPECT_NO_THROW(Camera::Create(good, "cameras.left"));
  for (std::size_t n : {0u, 1u, 3u, 6u, 7u, 9u, 12u}) {
    CameraIntrinsics in = good;
    in.distortion.assign(n, 0.0);
    ExpectInputErrorNaming(in, "opencv with " + std::to_string(n) + " coefficients");
  }
  for (std::size_t n : {4u, 5u, 8u}) {
    CameraIntrinsics in = good;
    in.distortion.assign(n, 0.0);
    EXPECT_NO_THROW(Camera::Create(in, "cameras.left"));
  }
  CameraIntrinsics in = good;
  in.model = CameraModel::kFisheye;
  ExpectInputErrorNaming(in, "fisheye with 5");
  in.distortion = {0, 0, 0, 0};
  EXPECT_NO_THROW(Camera::Create(in, "cameras.left"));
  in.model = CameraModel::kPinhole;
  ExpectInputErrorNaming(in, "pinhole with 4");

  const auto with = [&good](auto change) {
    CameraIntrinsics copy = good;
    change(copy);
    return copy;
  };
  ExpectInputErrorNaming(with([](CameraIntrinsics& c) { c.width_px = 0; }), "width 0");
  ExpectInputErrorNaming(with([](CameraIntrinsics& c) { c.height_px = -3; }), "height -3");
  ExpectInputErrorNaming(with([](CameraIntrinsics& c) { c.fx_px = 0; }), "fx 0");
  ExpectInputErrorNaming(with([](CameraIntrinsics& c) { c.fy_px = -1000; }), "fy < 0");
  ExpectInputErrorNaming(with([](CameraIntrinsics& c) { c.fx_px = NAN; }), "fx NaN");
  ExpectInputErrorNaming(with([](CameraIntrinsics& c) { c.fy_px = INFINITY; }), "fy inf");
  ExpectInputErrorNaming(with([](CameraIntrinsics& c) { c.cx_px = NAN; }), "cx NaN");
  ExpectInputErrorNaming(with([](CameraIntrinsics& c) { c.cy_px = -INFINITY; }), "cy -inf");
  ExpectInputErrorNaming(with([](CameraIntrinsics& c) { c.distortion[2] = NAN; }), "p1 NaN");
  ExpectInputErrorNaming(with([](CameraIntrinsics& c) { c.distortion[4] = INFINITY; }), "k3 inf");
}

TEST(CameraCreate, EquirectangularNeedsWidthTwiceHeightAndNoDistortion) {
  CameraIntrinsics in = Intrinsics(CameraModel::kEquirectangular, {}, 2000, 1000);
  in.fx_px = in.fy_px = 0;  // unused: not checked
  EXPECT_NO_THROW(Camera::Create(in, "cameras.pano"));
  in.width_px = 1999;
  ExpectInputErrorNaming(in, "1999 x 1000");
  in.width_px = 2;
  in.height_px = 1;
  ExpectInputErrorNaming(in, "2 x 1");
  in = Intrinsics(CameraModel::kEquirectangular, {0.1, 0, 0, 0}, 2000, 1000);
  ExpectInputErrorNaming(in, "equirectangular with distortion");
}

TEST(CameraIntrinsics, ModelNamesRoundTrip) {
  for (CameraModel model :
       {CameraModel::kPinhole, CameraModel::kOpenCV, CameraModel::kFisheye, CameraModel::kEquirectangular}) {
    EXPECT_EQ(ParseCameraModel(ToString(model), "x"), model);
  }
  try {
    ParseCameraModel("kannala", "cameras.left.model");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cameras.left.model"), std::string::npos);
  }
}

}  // namespace
}  // namespace skydome
