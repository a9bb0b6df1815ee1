#include "skydome/core/camera_intrinsics.hpp"

#include "skydome/core/error.hpp"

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

CameraModel ParseCameraModel(const std::string& name, const std::string& where) {
  for (CameraModel model : {CameraModel::kPinhole, CameraModel::kOpenCV, CameraModel::kFisheye,
                            CameraModel::kEquirectangular}) {
    if (name == ToString(model)) return model;
  }
  throw InputError(where + ": unknown camera model \"" + name +
                   "\" (expected pinhole, opencv, fisheye or equirectangular)");
}

}  // namespace skydome
