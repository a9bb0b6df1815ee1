#pragma once
// A calibrated camera: pixel -> ray and ray -> pixel for the four models of the segment manifest,
// one pixel at a time or over whole images. docs/cameras.md gives the formulas and the domain rules.
//
// Frames and pixels (CONTRACT.md): the camera frame is OpenCV's (x right, y down, z forward); the
// centre of the top-left pixel is (0, 0), so a centred principal point is ((W-1)/2, (H-1)/2).
//
// Models, with (X, Y, Z) a ray in the camera frame and (u, v) its pixel:
// - pinhole:  x = X/Z, y = Y/Z, u = fx x + cx, v = fy y + cy.
// - opencv:   OpenCV's rational model (cv::projectPoints), k1 k2 p1 p2 [k3 [k4 k5 k6]]:
//             s = x² + y², g = (1 + k1 s + k2 s² + k3 s³) / (1 + k4 s + k5 s² + k6 s³),
//             x_d = x g + 2 p1 x y + p2 (s + 2 x²), y_d = y g + p1 (s + 2 y²) + 2 p2 x y,
//             u = fx x_d + cx, v = fy y_d + cy.
// - fisheye:  OpenCV's equidistant model (cv::fisheye::projectPoints), k1..k4:
//             θ = angle between the ray and +z, θ_d = θ (1 + k1 θ² + k2 θ⁴ + k3 θ⁶ + k4 θ⁸),
//             (x_d, y_d) = θ_d (X, Y) / sqrt(X² + Y²), u = fx x_d + cx, v = fy y_d + cy.
//             θ is taken up to 180° (OpenCV's atan(r) stops at 90°; both agree for Z > 0).
// - equirectangular: a 360° image, W = 2H, the dome grid's Imf::LatLongMap layout in the camera
//             frame. Pixel (u, v) has latitude  lat = π/2 - π v/(H-1) and longitude
//             lon = π - 2π u/(W-1), and looks along
//               X = -sin(lon) cos(lat),  Y = -sin(lat),  Z = cos(lon) cos(lat),
//             i.e. the dome grid's EXR direction (x, y, z) = (-X, -Y, Z), a rotation by 180° about
//             z. The image centre looks along +z, row 0 along -y (up), row H-1 along +y, +x lies
//             right of the centre column (as east does in the dome), columns 0 and W-1 both look
//             along -z. A camera with x east, y down, z north sees exactly the dome grid.
//
// Valid domain (outside it the answer is std::nullopt, never a silently wrong number):
// - pinhole, opencv: the ray must have Z > 0. For opencv, the undistorted radius r = sqrt(s) must
//   also stay below the first fold of the radial distortion, the first r where r_d(r) = r g(r²)
//   stops increasing or g has a pole (found once at construction, see max_field_angle_rad()), and
//   the Jacobian of (x, y) -> (x_d, y_d) must have a positive determinant (no tangential fold).
//   A pixel whose distorted radius lies beyond the fold's image has no ray.
// - fisheye: θ must stay below the first maximum of θ_d(θ) and below 180°.
// - equirectangular: every non-zero ray; pixels with 0 <= v <= H-1 (u is periodic, W-1 columns
//   per turn; columns 0 and W-1 are the same direction). Pole rows project with any u.
// Project does not clip to the image: a valid pixel may lie outside it (see InImage).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "skydome/core/camera_intrinsics.hpp"

namespace skydome {

class Camera {
 public:
  /// Validates the intrinsics and precomputes the model's valid domain. Throws InputError naming
  /// `where` (e.g. "cameras.left") for: a size <= 0; fx, fy <= 0 or not finite, cx, cy not finite
  /// (perspective and fisheye models); a distortion count other than opencv: 4, 5 or 8, fisheye: 4,
  /// pinhole and equirectangular: 0; a non-finite coefficient; an equirectangular W != 2H or H < 2.
  static Camera Create(const CameraIntrinsics& intrinsics, const std::string& where);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  CameraModel model() const { return intrinsics_.model; }
  int width_px() const { return intrinsics_.width_px; }
  int height_px() const { return intrinsics_.height_px; }

  /// The field angle (from camera +z) at which the model's valid domain ends: pinhole 90°; opencv
  /// atan of the radial fold's undistorted radius (below 90°; 90° less 6e-5° when no fold is found
  /// up to r = 1e6); fisheye the first maximum of θ_d(θ), at most 180°; equirectangular 180°.
  double max_field_angle_rad() const;

  /// Ray in the camera frame (any length > 0) -> pixel; nullopt outside the valid domain or for a
  /// zero or non-finite ray.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& ray_camera) const;

  /// Pixel -> unit ray in the camera frame; nullopt outside the valid domain, for a non-finite
  /// pixel, or where the inversion of the distortion (Newton, to about 1e-15 of the normalised
  /// radius, accepted within 1e-12) does not converge.
  std::optional<Eigen::Vector3d> Unproject(const Eigen::Vector2d& pixel_px) const;

  /// True for a pixel inside the image's area, [-0.5, W-0.5) x [-0.5, H-0.5).
  bool InImage(const Eigen::Vector2d& pixel_px) const;

  /// Project for each ray. The spans have one size (else std::invalid_argument); an invalid entry
  /// gets valid = 0 and NaN coordinates. Parallel, and the same whatever the thread count.
  void ProjectMany(std::span<const Eigen::Vector3d> rays_camera, std::span<Eigen::Vector2d> pixels_px,
                   std::span<std::uint8_t> valid) const;

  /// Unproject for each pixel, as ProjectMany (invalid rays are NaN).
  void UnprojectMany(std::span<const Eigen::Vector2d> pixels_px,
                     std::span<Eigen::Vector3d> rays_camera, std::span<std::uint8_t> valid) const;

  /// Unit rays of all W*H pixel centres, row-major: pixel (x, y), centred at the integer
  /// coordinates (x, y), at index y*W + x. Resizes the outputs; invalid rays are NaN, valid = 0.
  /// Exactly Unproject's rays; where the model is mirror-symmetric about a principal point
  /// between pixel centres (MirrorsPixels), a mirrored pixel's ray is its twin's, sign-flipped:
  /// the same bits, a quarter of the inversions.
  void UnprojectImage(std::vector<Eigen::Vector3d>& rays_camera, std::vector<std::uint8_t>& valid) const;
  /// The same in float (for ray casters), computed in double.
  void UnprojectImage(std::vector<Eigen::Vector3f>& rays_camera, std::vector<std::uint8_t>& valid) const;

  /// True where Unproject at (2 cx - x, y) is Unproject at (x, y) with x negated, and likewise in
  /// y, to the bit: a pinhole, or an opencv model without tangential terms, whose cx and cy lie
  /// halfway between pixel centres (no pixel on either axis, where a zero's sign could differ).
  bool MirrorsPixels() const;

 private:
  Camera() = default;

  std::optional<Eigen::Vector2d> ProjectPerspective(const Eigen::Vector3d& ray_camera) const;
  std::optional<Eigen::Vector2d> ProjectFisheye(const Eigen::Vector3d& ray_camera) const;
  std::optional<Eigen::Vector2d> ProjectEquirectangular(const Eigen::Vector3d& ray_camera) const;
  std::optional<Eigen::Vector3d> UnprojectPerspective(const Eigen::Vector2d& pixel_px) const;
  std::optional<Eigen::Vector3d> UnprojectFisheye(const Eigen::Vector2d& pixel_px) const;
  std::optional<Eigen::Vector3d> UnprojectEquirectangular(const Eigen::Vector2d& pixel_px) const;

  CameraIntrinsics intrinsics_;
  /// opencv: k1 k2 p1 p2 k3 k4 k5 k6 (absent ones 0); fisheye: k1..k4 then 0.
  std::array<double, 8> coefficients_{};
  /// opencv: the fold's undistorted radius r and its distorted radius r_d (may be infinite at a
  /// pole); fisheye: θ_max and θ_d(θ_max). Unused for pinhole and equirectangular.
  double fold_undistorted_ = 0;
  double fold_distorted_ = 0;
};

}  // namespace skydome
