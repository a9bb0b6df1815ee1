// The per-image label source: the colour mask, fused with the geometry labels for --masks fused.
#include "skydome/fusion/image_mask.hpp"

#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_image_mask.hpp"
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
  result.mask = ColourMask(context, settings.colour);
  result.used = MaskSource::kColour;
  if (settings.source == MaskSource::kFused && settings.geometry != nullptr && !settings.geometry->empty()) {
    GeometryLabelOptions options = settings.geometry_labels;
    options.horizon_deg = settings.colour.horizon_deg;
    FusedImageMask fused = ComputeFusedImageMask(result.mask, context.radiance, *settings.geometry,
                                                 *context.camera, *context.image, options);
    result.mask = std::move(fused.mask);
    result.used = MaskSource::kFused;
    result.warnings = std::move(fused.warnings);
    result.geometry_rays = fused.geometry.rays_cast + fused.geometry.probe_rays;
    result.geometry_cast_seconds = fused.geometry.cast_seconds;
  }
  return result;
}

}  // namespace skydome
