#pragma once
// The calibration of one camera as the segment manifest gives it (CONTRACT.md).
#include <string>
#include <vector>

namespace skydome {

enum class CameraModel {
  kPinhole,          ///< no distortion
  kOpenCV,           ///< OpenCV's rational model: k1 k2 p1 p2 [k3 [k4 k5 k6]]
  kFisheye,          ///< OpenCV's equidistant fisheye: k1 k2 k3 k4
  kEquirectangular,  ///< 360° lat-long image, W = 2H, laid out like the dome grid in the camera frame
};

/// "pinhole", "opencv", "fisheye", "equirectangular".
std::string ToString(CameraModel model);

/// The inverse of ToString; throws InputError naming `where` (e.g. "cameras.left.model") for any
/// other name.
CameraModel ParseCameraModel(const std::string& name, const std::string& where);

/// Intrinsics in pixels, OpenCV's pixel convention: the centre of the top-left pixel is (0, 0).
/// A plain record of the manifest's numbers; Camera::Create (camera.hpp) validates it.
struct CameraIntrinsics {
  CameraModel model = CameraModel::kPinhole;
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0, fy_px = 0;  ///< focal lengths (unused for equirectangular)
  double cx_px = 0, cy_px = 0;  ///< principal point (unused for equirectangular)
  std::vector<double> distortion;  ///< per `model`: 4, 5 or 8 for opencv, 4 for fisheye, none else
};

}  // namespace skydome
