#include "skydome/segmentation/camera_mask_inputs.hpp"

#include <cmath>

#include "skydome/core/segment_images.hpp"

namespace skydome {

double FullScaleDnOf(const CameraSpec& camera, StoredType stored_type) {
  if (camera.saturation || (camera.bit_depth >= 1 && camera.bit_depth <= 16)) {
    return FullScaleDn(camera.bit_depth == 32 ? 0 : camera.bit_depth, camera.saturation);
  }
  switch (stored_type) {
    case StoredType::kUint8: return 255.0;
    case StoredType::kUint16: return 65535.0;
    case StoredType::kUint32: return std::ldexp(1.0, 32) - 1.0;
    case StoredType::kHalf:
    case StoredType::kFloat: return 1.0;
  }
  return 1.0;
}

MaskInputs MaskInputsFor(const CameraSpec& camera, const ImageEntry& image, StoredType stored_type,
                         const FlatField* flat_field) {
  return MaskInputsFor(FullScaleDnOf(camera, stored_type), ExposureFor(camera, image), flat_field);
}

}  // namespace skydome
