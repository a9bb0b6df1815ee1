#include "skydome/core/camera_intrinsics.hpp"

namespace skydome {

std::string ToString(CameraModel model) {
  switch (model) {
    case CameraModel::kPinhole: return "pinhole";
    case CameraModel::kOpenCV: return "opencv";
    case CameraModel::kFisheye: return "fisheye";
    case CameraModel::kEquirectangular: return "equirectangular";
  }
  return "unknown";
}

}  // namespace skydome
