#pragma once
// Stored values to relative radiance (CONTRACT.md):
//   L_c = DN_c / (white_balance_c * exposure_s * gain * flat_field_c)
// The saturation flags are those of the stored values, taken before any division: dividing by a
// flat-field below 1 can lift a clipped blue above its neighbours' level and hide the clipping
// (the paper's rosy artifact), so flags are never recomputed on the result.
#include <array>
#include <filesystem>
#include <vector>

#include "skydome/core/image_io.hpp"
#include "skydome/core/linear_image.hpp"

namespace skydome {

/// The lens's darkening per pixel and channel, 1 where there is none.
struct FlatField {
  int width_px = 0;
  int height_px = 0;
  std::vector<float> rgb;  ///< interleaved R, G, B (a Y file gives R = G = B), all finite and > 0
  std::filesystem::path source;
};

/// Reads a float EXR with R, G, B or a single Y channel. Throws InputError naming the file if it
/// cannot be read, or a value is not finite or <= 0 (naming the pixel).
FlatField LoadFlatField(const std::filesystem::path& path);

/// How an image was taken: gains applied by the camera (R, G, B), exposure time, sensor gain.
struct ExposureSettings {
  std::array<double, 3> white_balance{1.0, 1.0, 1.0};
  double exposure_s = 1.0;
  double gain = 1.0;
};

/// Applies the contract's formula. `flat_field` (nullptr: none) must have the image's size.
/// Throws InputError naming the files on a size mismatch, or on a non-finite or non-positive
/// white balance, exposure or gain. The result keeps `raw`'s saturation flags. `raw` is taken by
/// value: a moved image is converted in place (a 2048 x 1536 image is 38 MB of floats).
LinearImage ToRelativeRadiance(RawImage raw, const ExposureSettings& settings,
                               const FlatField* flat_field = nullptr);

}  // namespace skydome
