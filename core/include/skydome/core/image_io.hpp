#pragma once
// Reading camera images (8/16-bit PNG and TIFF, float EXR) as stored values with saturation flags,
// and writing float EXR with header attributes. Codecs are OpenCV's and OpenEXR's.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "skydome/core/linear_image.hpp"

namespace skydome {

/// How a file stores its samples.
enum class StoredType { kUint8, kUint16, kHalf, kFloat, kUint32 };

/// "uint8", "uint16", "half", "float", "uint32".
std::string ToString(StoredType type);

/// What a file holds, read without decoding its pixels where the format allows (EXR and PNG
/// headers; TIFF is decoded by OpenCV, which has no header-only reader in 4.6).
struct ImageInfo {
  int width_px = 0;
  int height_px = 0;
  int channels = 0;  ///< as stored: 1 grey or Y, 3 RGB, 4 RGBA ...
  StoredType stored_type = StoredType::kUint8;
  bool IsFloat() const {
    return stored_type == StoredType::kHalf || stored_type == StoredType::kFloat;
  }
};

/// Throws InputError naming the file if it is missing, unreadable or of an unknown format.
ImageInfo ReadImageInfo(const std::filesystem::path& path);

/// How stored values are read and where they clip.
struct ReadImageOptions {
  /// Significant bits of an integer file, held in the low bits (a 12-bit value is 0..4095 in a
  /// 16-bit file). 0 (default): the container's own depth (8 or 16). Ignored for float EXR.
  int bit_depth = 0;
  /// Stored value at or above which a channel is clipped. Absent (default): 2^bit_depth - 1 for
  /// integer files; for float EXR no channel is ever flagged without it.
  std::optional<double> saturation;
  /// 1 (default): every pixel. F > 1: only each F x F block's picked pixel is kept, its clipping
  /// flags OR-ed over the block (DownsampleBlocks, image_downsample.hpp, applied while copying
  /// the decoded values: the full-size float image is never made); the stored image is then
  /// DownsampledSize(W, F) x DownsampledSize(H, F).
  int downsample = 1;
};

/// An image as stored: the values of the file as float (not scaled: a 12-bit 4095 reads 4095.0)
/// and the saturation flags tested on those stored values.
struct RawImage {
  LinearImage stored;
  StoredType stored_type = StoredType::kUint8;
  int file_channels = 0;
  std::filesystem::path source;
};

/// Reads PNG/TIFF (8 or 16 bit, 1 or 3 channels: grey gives R = G = B; alpha is ignored) or EXR
/// (R, G, B or a single Y channel, half or float). Throws InputError naming the file when it
/// cannot be read, has another layout, holds a value above 2^bit_depth - 1, or a float value that
/// is not finite.
RawImage ReadImage(const std::filesystem::path& path, const ReadImageOptions& options = {});

/// EXR's `envmap` attribute (Imf::Envmap).
enum class ExrEnvmap { kLatLong, kCube };

/// A header attribute: string, float, double, int, 3-vectors (float or double), float vector,
/// envmap. Each maps onto OpenEXR's attribute type of the same kind.
using ExrAttribute = std::variant<std::string, float, double, int, Eigen::Vector3f, Eigen::Vector3d,
                                  std::vector<float>, ExrEnvmap>;
using ExrAttributes = std::map<std::string, ExrAttribute>;

/// The header attributes of an EXR file whose type is one of ExrAttribute's; others
/// (chromaticities, boxes, the channel list...) are left out. Throws InputError naming the file.
ExrAttributes ReadExrAttributes(const std::filesystem::path& path);

/// The lossless compression of a written EXR. ZIP is the smaller; RLE, which packs only runs of
/// equal bytes (a dome's zero lower half), writes a 1024 x 512 float dome about 8x faster for
/// about 10 % more bytes: `skydome run` writes its outputs with it (docs/performance.md).
enum class ExrCompression { kZip, kRle };

/// Writes a float32 RGB EXR (ZIP-compressed unless `compression` says otherwise) of `image.rgb` with `attributes` in its header. The
/// file is written under a temporary name in the same folder and renamed when whole: on failure
/// no file is left under `path` (an older one there is kept) and ProcessingError names the file.
/// InputError if `image.rgb` does not hold 3 * width * height values or an attribute name is a
/// standard one the writer owns (channels, dataWindow, compression ...).
void WriteExr(const std::filesystem::path& path, const LinearImage& image,
              const ExrAttributes& attributes = {},
              ExrCompression compression = ExrCompression::kZip);

/// Writes a float32 single-channel EXR (e.g. a coverage map), same rules as WriteExr.
void WriteExrSingleChannel(const std::filesystem::path& path, int width_px, int height_px,
                           std::span<const float> values, const ExrAttributes& attributes = {},
                           const std::string& channel_name = "Y",
                           ExrCompression compression = ExrCompression::kZip);

/// Reads one channel of an EXR as float (all of it, row-major). Throws InputError naming the file
/// and the channels it has if `channel_name` is not among them.
std::vector<float> ReadExrChannel(const std::filesystem::path& path,
                                  const std::string& channel_name, int* width_px = nullptr,
                                  int* height_px = nullptr);

}  // namespace skydome
