// The per-image label source: colour today, colour + geometry with the fused masks (next issue).
#include "skydome/fusion/image_mask.hpp"

#include "skydome/core/error.hpp"
#include "skydome/segmentation/camera_mask_inputs.hpp"

namespace skydome {
namespace {

SkyMask ColourMask(const ImageContext& context, const SkyMaskOptions& options) {
  MaskInputs inputs = MaskInputsFor(*context.camera, *context.image, context.stored_type,
                                    context.flat_field);
  inputs.elevation_deg = context.elevation_deg;
  return ComputeColourSkyMask(*context.radiance, inputs, options);
}

}  // namespace

ImageMask ComputeImageMask(const ImageContext& context, const MaskSettings& settings) {
  if (context.image == nullptr || context.camera == nullptr || context.radiance == nullptr) {
    throw InputError("ComputeImageMask: the context needs its image, camera and radiance");
  }
  const std::size_t pixels = context.radiance->PixelCount();
  if (context.elevation_deg.size() != pixels) {
    throw InputError("ComputeImageMask: " + context.image->file + ": " +
                     std::to_string(context.elevation_deg.size()) + " elevations for " +
                     std::to_string(pixels) + " pixels");
  }
  ImageMask result;
  if (settings.source == MaskSource::kFused) {
    result.warnings.push_back("--masks fused: geometry masks not available yet; colour masks used");
  }
  result.mask = ColourMask(context, settings.colour);
  result.used = MaskSource::kColour;
  return result;
}

}  // namespace skydome
