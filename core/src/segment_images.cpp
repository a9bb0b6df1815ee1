#include "skydome/core/segment_images.hpp"

#include "skydome/core/error.hpp"

namespace skydome {

ReadImageOptions ReadOptionsFor(const CameraSpec& camera) {
  ReadImageOptions options;
  options.bit_depth = camera.bit_depth == 32 ? 0 : camera.bit_depth;
  options.saturation = camera.saturation;
  return options;
}

ExposureSettings ExposureFor(const CameraSpec& camera, const ImageEntry& image) {
  ExposureSettings settings;
  settings.white_balance = camera.white_balance;
  settings.exposure_s = image.exposure_s;
  settings.gain = image.gain;
  return settings;
}

LinearImage ReadRelativeRadiance(const ImageEntry& image, const CameraSpec& camera,
                                 const FlatField* flat_field, int downsample) {
  if (!camera.flat_field.empty() && !flat_field) {
    throw InputError(image.path.string() + ": camera \"" + camera.name + "\" has flat-field " +
                     camera.flat_field.string() + " but none was given");
  }
  ReadImageOptions options = ReadOptionsFor(camera);
  options.downsample = downsample;
  return ToRelativeRadiance(ReadImage(image.path, options), ExposureFor(camera, image), flat_field);
}

}  // namespace skydome
