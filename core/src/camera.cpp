#include "skydome/core/camera.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "camera_distortion.hpp"
#include "skydome/core/error.hpp"

namespace skydome {
namespace {

using camera_detail::EquidistantDistortion;
using camera_detail::Fold;
using camera_detail::RationalDistortion;

constexpr double kPi = std::numbers::pi;

void CheckDistortionCount(const CameraIntrinsics& in, const std::string& where) {
  const std::size_t n = in.distortion.size();
  bool ok = false;
  const char* expected = "";
  switch (in.model) {
    case CameraModel::kPinhole:
    case CameraModel::kEquirectangular:
      ok = n == 0;
      expected = "none";
      break;
    case CameraModel::kOpenCV:
      ok = n == 4 || n == 5 || n == 8;
      expected = "4, 5 or 8 (k1 k2 p1 p2 [k3 [k4 k5 k6]])";
      break;
    case CameraModel::kFisheye:
      ok = n == 4;
      expected = "4 (k1 k2 k3 k4)";
      break;
  }
  if (!ok) {
    std::ostringstream message;
    message << where << ": camera model " << ToString(in.model) << " takes " << expected
            << " distortion coefficients, got " << n;
    throw InputError(message.str());
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(in.distortion[i])) {
      throw InputError(where + ": distortion[" + std::to_string(i) + "] is not finite");
    }
  }
}

void CheckSize(const CameraIntrinsics& in, const std::string& where) {
  if (in.width_px <= 0 || in.height_px <= 0) {
    throw InputError(where + ": width and height must be positive, got " + std::to_string(in.width_px) +
                     " x " + std::to_string(in.height_px));
  }
  if (in.model == CameraModel::kEquirectangular &&
      (in.width_px != 2 * in.height_px || in.height_px < 2)) {
    throw InputError(where + ": an equirectangular image needs width = 2 * height and height >= 2, got " +
                     std::to_string(in.width_px) + " x " + std::to_string(in.height_px));
  }
}

void CheckFocalAndCentre(const CameraIntrinsics& in, const std::string& where) {
  if (in.model == CameraModel::kEquirectangular) return;  // fx, fy, cx, cy are unused
  if (!std::isfinite(in.fx_px) || !std::isfinite(in.fy_px) || !(in.fx_px > 0) || !(in.fy_px > 0)) {
    std::ostringstream message;
    message << where << ": fx and fy must be finite and positive, got " << in.fx_px << ", " << in.fy_px;
    throw InputError(message.str());
  }
  if (!std::isfinite(in.cx_px) || !std::isfinite(in.cy_px)) {
    throw InputError(where + ": cx and cy must be finite");
  }
}

}  // namespace

Camera Camera::Create(const CameraIntrinsics& intrinsics, const std::string& where) {
  CheckSize(intrinsics, where);
  CheckFocalAndCentre(intrinsics, where);
  CheckDistortionCount(intrinsics, where);
  Camera camera;
  camera.intrinsics_ = intrinsics;
  const std::vector<double>& d = intrinsics.distortion;
  Fold fold;
  if (intrinsics.model == CameraModel::kOpenCV) {
    for (std::size_t i = 0; i < d.size(); ++i) camera.coefficients_[i] = d[i];
    fold = RationalDistortion(camera.coefficients_).FindFold();
  } else if (intrinsics.model == CameraModel::kFisheye) {
    for (std::size_t i = 0; i < d.size(); ++i) camera.coefficients_[i] = d[i];
    fold = EquidistantDistortion(d[0], d[1], d[2], d[3]).FindFold();
  }
  camera.fold_undistorted_ = fold.undistorted;
  camera.fold_distorted_ = fold.distorted;
  return camera;
}

double Camera::max_field_angle_rad() const {
  switch (intrinsics_.model) {
    case CameraModel::kPinhole: return kPi / 2;
    case CameraModel::kOpenCV: return std::atan(fold_undistorted_);
    case CameraModel::kFisheye: return fold_undistorted_;
    case CameraModel::kEquirectangular: return kPi;
  }
  return 0;
}

bool Camera::InImage(const Eigen::Vector2d& pixel_px) const {
  return pixel_px.x() >= -0.5 && pixel_px.x() < intrinsics_.width_px - 0.5 && pixel_px.y() >= -0.5 &&
         pixel_px.y() < intrinsics_.height_px - 0.5;
}

std::optional<Eigen::Vector2d> Camera::Project(const Eigen::Vector3d& ray_camera) const {
  if (!ray_camera.allFinite()) return std::nullopt;
  switch (intrinsics_.model) {
    case CameraModel::kPinhole:
    case CameraModel::kOpenCV: return ProjectPerspective(ray_camera);
    case CameraModel::kFisheye: return ProjectFisheye(ray_camera);
    case CameraModel::kEquirectangular: return ProjectEquirectangular(ray_camera);
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> Camera::Unproject(const Eigen::Vector2d& pixel_px) const {
  if (!pixel_px.allFinite()) return std::nullopt;
  switch (intrinsics_.model) {
    case CameraModel::kPinhole:
    case CameraModel::kOpenCV: return UnprojectPerspective(pixel_px);
    case CameraModel::kFisheye: return UnprojectFisheye(pixel_px);
    case CameraModel::kEquirectangular: return UnprojectEquirectangular(pixel_px);
  }
  return std::nullopt;
}

std::optional<Eigen::Vector2d> Camera::ProjectPerspective(const Eigen::Vector3d& ray_camera) const {
  if (!(ray_camera.z() > 0)) return std::nullopt;  // behind the camera or in its plane
  Eigen::Vector2d xy(ray_camera.x() / ray_camera.z(), ray_camera.y() / ray_camera.z());
  if (!xy.allFinite()) return std::nullopt;
  if (intrinsics_.model == CameraModel::kOpenCV) {
    const RationalDistortion distortion(coefficients_);
    if (!distortion.InDomain(xy, {fold_undistorted_, fold_distorted_})) return std::nullopt;
    xy = distortion.Distort(xy);
  }
  return Eigen::Vector2d(intrinsics_.fx_px * xy.x() + intrinsics_.cx_px,
                         intrinsics_.fy_px * xy.y() + intrinsics_.cy_px);
}

bool Camera::MirrorsPixels() const {
  const auto between_centres = [](double c) {
    return std::isfinite(c) && std::abs(c) < 1e9 && std::abs(c - std::floor(c) - 0.5) == 0.0;
  };
  const bool symmetric_model =
      intrinsics_.model == CameraModel::kPinhole ||
      (intrinsics_.model == CameraModel::kOpenCV && coefficients_[2] == 0 && coefficients_[3] == 0);
  return symmetric_model && between_centres(intrinsics_.cx_px) && between_centres(intrinsics_.cy_px);
}

std::optional<Eigen::Vector3d> Camera::UnprojectPerspective(const Eigen::Vector2d& pixel_px) const {
  Eigen::Vector2d xy((pixel_px.x() - intrinsics_.cx_px) / intrinsics_.fx_px,
                     (pixel_px.y() - intrinsics_.cy_px) / intrinsics_.fy_px);
  if (intrinsics_.model == CameraModel::kOpenCV) {
    const std::optional<Eigen::Vector2d> undistorted =
        RationalDistortion(coefficients_).Undistort(xy, {fold_undistorted_, fold_distorted_});
    if (!undistorted) return std::nullopt;
    xy = *undistorted;
  }
  return Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
}

std::optional<Eigen::Vector2d> Camera::ProjectFisheye(const Eigen::Vector3d& ray_camera) const {
  const double rho = std::hypot(ray_camera.x(), ray_camera.y());
  if (rho == 0 && !(ray_camera.z() > 0)) return std::nullopt;  // zero, or straight back (θ = 180°)
  const double theta = std::atan2(rho, ray_camera.z());
  if (!(theta < fold_undistorted_)) return std::nullopt;  // beyond the model's field
  if (rho == 0) return Eigen::Vector2d(intrinsics_.cx_px, intrinsics_.cy_px);
  const EquidistantDistortion distortion(coefficients_[0], coefficients_[1], coefficients_[2],
                                         coefficients_[3]);
  const double radial = distortion.ThetaDistorted(theta) / rho;
  return Eigen::Vector2d(intrinsics_.fx_px * radial * ray_camera.x() + intrinsics_.cx_px,
                         intrinsics_.fy_px * radial * ray_camera.y() + intrinsics_.cy_px);
}

std::optional<Eigen::Vector3d> Camera::UnprojectFisheye(const Eigen::Vector2d& pixel_px) const {
  const Eigen::Vector2d xy_d((pixel_px.x() - intrinsics_.cx_px) / intrinsics_.fx_px,
                             (pixel_px.y() - intrinsics_.cy_px) / intrinsics_.fy_px);
  const double theta_d = xy_d.norm();
  if (theta_d == 0) return Eigen::Vector3d::UnitZ();
  const EquidistantDistortion distortion(coefficients_[0], coefficients_[1], coefficients_[2],
                                         coefficients_[3]);
  const std::optional<double> theta = distortion.Undistort(theta_d, {fold_undistorted_, fold_distorted_});
  if (!theta) return std::nullopt;
  const double sin_over_rho = std::sin(*theta) / theta_d;
  return Eigen::Vector3d(sin_over_rho * xy_d.x(), sin_over_rho * xy_d.y(), std::cos(*theta));
}

std::optional<Eigen::Vector2d> Camera::ProjectEquirectangular(const Eigen::Vector3d& ray_camera) const {
  const double horizontal = std::hypot(ray_camera.x(), ray_camera.z());
  if (horizontal == 0 && ray_camera.y() == 0) return std::nullopt;  // the zero ray
  const double longitude = std::atan2(-ray_camera.x(), ray_camera.z());
  const double latitude = std::atan2(-ray_camera.y(), horizontal);
  const double w_1 = intrinsics_.width_px - 1, h_1 = intrinsics_.height_px - 1;
  return Eigen::Vector2d((kPi - longitude) * w_1 / (2 * kPi), (kPi / 2 - latitude) * h_1 / kPi);
}

std::optional<Eigen::Vector3d> Camera::UnprojectEquirectangular(const Eigen::Vector2d& pixel_px) const {
  const double w_1 = intrinsics_.width_px - 1, h_1 = intrinsics_.height_px - 1;
  if (!(pixel_px.y() >= 0 && pixel_px.y() <= h_1)) return std::nullopt;  // beyond a pole
  const double latitude = kPi / 2 - kPi * pixel_px.y() / h_1;
  const double longitude = kPi - 2 * kPi * pixel_px.x() / w_1;
  const double cos_latitude = std::cos(latitude);
  return Eigen::Vector3d(-std::sin(longitude) * cos_latitude, -std::sin(latitude),
                         std::cos(longitude) * cos_latitude);
}

}  // namespace skydome
