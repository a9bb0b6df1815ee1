#pragma once
// The images of a manifest read the way their camera says: bit depth, saturation, white balance,
// exposure, gain and flat-field (CONTRACT.md), from stored values to relative radiance.
#include "skydome/core/image_io.hpp"
#include "skydome/core/radiometry.hpp"
#include "skydome/core/segment_manifest.hpp"

namespace skydome {

/// bit_depth (0 for float cameras: ignored) and saturation of `camera`.
ReadImageOptions ReadOptionsFor(const CameraSpec& camera);

/// White balance of `camera`, exposure and gain of `image`.
ExposureSettings ExposureFor(const CameraSpec& camera, const ImageEntry& image);

/// Reads `image` and converts it to relative radiance. `flat_field` is the camera's, loaded once by
/// the caller with LoadFlatField (nullptr when the camera has none). Throws InputError naming the
/// file on any problem, or if the camera has a flat-field and none is given. With `downsample`
/// F > 1 the image is read at 1/F of its size (ReadImageOptions::downsample) and `flat_field`
/// must be at that size too (DownsampleBlocks of the camera's).
LinearImage ReadRelativeRadiance(const ImageEntry& image, const CameraSpec& camera,
                                 const FlatField* flat_field, int downsample = 1);

}  // namespace skydome
