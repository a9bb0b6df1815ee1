#pragma once
// MaskInputs for a manifest's image: full scale from the camera's bit depth, saturation and the
// file's storage; the DN scale from its white balance, the image's exposure and gain.
#include "skydome/core/image_io.hpp"
#include "skydome/core/radiometry.hpp"
#include "skydome/core/segment_manifest.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome {

/// The stored value of a full channel: the camera's `saturation` if given; else 2^bit_depth - 1
/// for a bit depth of 1..16; else (bit_depth 0, the container's depth, or 32, float) that of
/// `stored_type`: 255 (uint8), 65535 (uint16), 2^32 - 1 (uint32), 1.0 (half, float).
double FullScaleDnOf(const CameraSpec& camera, StoredType stored_type);

/// MaskInputs for `image` of `camera`, stored as `stored_type` (RawImage::stored_type or
/// ReadImageInfo), divided by `flat_field` (nullptr: none; it must outlive the result). No
/// elevation: set MaskInputs::elevation_deg for the horizon cut.
MaskInputs MaskInputsFor(const CameraSpec& camera, const ImageEntry& image, StoredType stored_type,
                         const FlatField* flat_field);

}  // namespace skydome
