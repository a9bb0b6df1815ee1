// Camera images through OpenCV (PNG, TIFF) and OpenEXR: stored values as float, saturation flags
// tested on the stored integers.
#include "skydome/core/image_io.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <system_error>

#include "exr_internal.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/image_downsample.hpp"

namespace skydome {
namespace {

void RequireFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path.string() + ": file not found");
  }
}

constexpr std::array<unsigned char, 8> kPngSignature = {0x89, 'P',  'N',  'G',
                                                        '\r', '\n', 0x1a, '\n'};

std::uint32_t BigEndian32(const unsigned char* bytes) {
  return (std::uint32_t(bytes[0]) << 24) | (std::uint32_t(bytes[1]) << 16) |
         (std::uint32_t(bytes[2]) << 8) | std::uint32_t(bytes[3]);
}

/// The PNG specification puts IHDR first, at a fixed place: size and layout without decoding.
std::optional<ImageInfo> ReadPngHeader(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 26> head{};
  if (!in.read(reinterpret_cast<char*>(head.data()), head.size())) return std::nullopt;
  if (!std::equal(kPngSignature.begin(), kPngSignature.end(), head.begin())) return std::nullopt;
  if (std::string(head.begin() + 12, head.begin() + 16) != "IHDR") {
    throw InputError(path.string() + ": PNG without an IHDR header");
  }
  ImageInfo info;
  info.width_px = static_cast<int>(BigEndian32(&head[16]));
  info.height_px = static_cast<int>(BigEndian32(&head[20]));
  const int bit_depth = head[24];
  const int colour_type = head[25];
  info.stored_type = bit_depth == 16 ? StoredType::kUint16 : StoredType::kUint8;
  switch (colour_type) {
    case 0:
      info.channels = 1;
      break;  // grey
    case 2:
      info.channels = 3;
      break;  // RGB
    case 3:
      info.channels = 3;
      break;  // palette, decoded to RGB
    case 4:
      info.channels = 2;
      break;  // grey + alpha
    case 6:
      info.channels = 4;
      break;  // RGBA
    default:
      throw InputError(path.string() + ": PNG with an invalid colour type");
  }
  if (info.width_px <= 0 || info.height_px <= 0) {
    throw InputError(path.string() + ": PNG with an empty or invalid size");
  }
  return info;
}

cv::Mat DecodeWithOpenCV(const std::filesystem::path& path) {
  cv::Mat mat;
  try {
    mat = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(path.string() + ": cannot read image: " + e.what());
  }
  if (mat.empty()) {
    throw InputError(path.string() + ": cannot read image (not a PNG, TIFF or EXR, or damaged)");
  }
  return mat;
}

StoredType FromCvDepth(const std::filesystem::path& path, int depth) {
  switch (depth) {
    case CV_8U:
      return StoredType::kUint8;
    case CV_16U:
      return StoredType::kUint16;
    default:
      throw InputError(path.string() +
                       ": unsupported sample type (PNG/TIFF must be 8 or 16-bit unsigned)");
  }
}

/// Significant bits, checked against what the container can hold.
int EffectiveBitDepth(const std::filesystem::path& path, int container_bits, int bit_depth) {
  if (bit_depth == 0) return container_bits;
  if (bit_depth < 1 || bit_depth > container_bits) {
    throw InputError(path.string() + ": bit_depth " + std::to_string(bit_depth) +
                     " does not fit in its " + std::to_string(container_bits) + "-bit samples");
  }
  return bit_depth;
}

// The first value of row y above the bit depth's maximum, named.
template <typename T>
[[noreturn]] void ThrowAboveBitDepth(const cv::Mat& mat, const std::filesystem::path& path, int y, int channels,
                                     const std::array<int, 3>& source_of, double max_value, const T* row) {
  for (int x = 0; x < mat.cols; ++x) {
    for (int c = 0; c < 3; ++c) {
      const double value = row[x * channels + source_of[c]];
      if (value <= max_value) continue;
      std::ostringstream message;
      message << path.string() << ": pixel (" << x << ", " << y << ") holds " << value << ", above the " << max_value
              << " of its bit_depth";
      throw InputError(message.str());
    }
  }
  throw InputError(path.string() + ": row " + std::to_string(y) + " holds a value above its bit_depth");
}

template <typename T>
void CopyStoredValues(const cv::Mat& mat, const std::filesystem::path& path, double max_value,
                      double saturation, LinearImage& image) {
  const int channels = mat.channels();
  // OpenCV's order is B, G, R (A); grey and grey + alpha give R = G = B.
  const std::array<int, 3> source_of =
      channels >= 3 ? std::array<int, 3>{2, 1, 0} : std::array<int, 3>{0, 0, 0};
  for (int y = 0; y < mat.rows; ++y) {
    const T* row = mat.ptr<T>(y);
    float* out = image.rgb.data() + 3 * image.PixelIndex(0, y);
    std::uint8_t* flags = image.saturated.data() + image.PixelIndex(0, y);
    T row_max = 0;
    for (int x = 0; x < mat.cols; ++x) {
      std::uint8_t f = 0;
      for (int c = 0; c < 3; ++c) {
        const T value = row[x * channels + source_of[c]];
        row_max = std::max(row_max, value);
        out[3 * x + c] = static_cast<float>(value);
        f |= static_cast<std::uint8_t>(static_cast<double>(value) >= saturation) << c;
      }
      flags[x] = f;
    }
    if (row_max > max_value) ThrowAboveBitDepth(mat, path, y, channels, source_of, max_value, row);
  }
}

// CopyStoredValues for F > 1: the picked pixel of each block, the flags of all its pixels OR-ed
// (the bit-depth check still covers every value).
template <typename T>
void CopyPickedStoredValues(const cv::Mat& mat, const std::filesystem::path& path, double max_value,
                            double saturation, int factor, LinearImage& image) {
  const int channels = mat.channels();
  const std::array<int, 3> source_of =
      channels >= 3 ? std::array<int, 3>{2, 1, 0} : std::array<int, 3>{0, 0, 0};
  const int o = BlockPixelOffset(factor);
  for (int y = 0; y < image.height_px * factor; ++y) {
    const T* row = mat.ptr<T>(y);
    const bool picked_row = y % factor == o;
    float* out = image.rgb.data() + 3 * image.PixelIndex(0, y / factor);
    std::uint8_t* flags = image.saturated.data() + image.PixelIndex(0, y / factor);
    T row_max = 0;
    for (int x = 0; x < image.width_px * factor; ++x) {
      std::uint8_t f = 0;
      for (int c = 0; c < 3; ++c) {
        const T value = row[x * channels + source_of[c]];
        row_max = std::max(row_max, value);
        f |= static_cast<std::uint8_t>(static_cast<double>(value) >= saturation) << c;
      }
      flags[x / factor] |= f;
      if (picked_row && x % factor == o) {
        for (int c = 0; c < 3; ++c) out[3 * (x / factor) + c] = static_cast<float>(row[x * channels + source_of[c]]);
      }
    }
    if (row_max > max_value) ThrowAboveBitDepth(mat, path, y, channels, source_of, max_value, row);
  }
  // The rows and columns of no block hold no sample, but a value above the bit depth is still
  // an unreadable file.
  for (int y = 0; y < mat.rows; ++y) {
    const T* row = mat.ptr<T>(y);
    const int x_begin = y < image.height_px * factor ? image.width_px * factor : 0;
    for (int x = x_begin; x < mat.cols; ++x) {
      for (int c = 0; c < 3; ++c) {
        if (static_cast<double>(row[x * channels + source_of[c]]) > max_value) {
          ThrowAboveBitDepth(mat, path, y, channels, source_of, max_value, row);
        }
      }
    }
  }
}

RawImage ReadIntegerImage(const std::filesystem::path& path, const ReadImageOptions& options) {
  const cv::Mat mat = DecodeWithOpenCV(path);
  RawImage raw;
  raw.source = path;
  raw.stored_type = FromCvDepth(path, mat.depth());
  raw.file_channels = mat.channels();
  if (raw.file_channels < 1 || raw.file_channels > 4) {
    throw InputError(path.string() + ": " + std::to_string(raw.file_channels) +
                     " channels (expected 1 grey or 3 RGB, alpha ignored)");
  }
  const int container_bits = raw.stored_type == StoredType::kUint8 ? 8 : 16;
  const int bits = EffectiveBitDepth(path, container_bits, options.bit_depth);
  const double max_value = std::ldexp(1.0, bits) - 1.0;
  const double saturation = options.saturation.value_or(max_value);
  const int f = options.downsample;
  raw.stored = LinearImage(DownsampledSize(mat.cols, f), DownsampledSize(mat.rows, f));
  if (f > 1 && raw.stored_type == StoredType::kUint8) {
    CopyPickedStoredValues<std::uint8_t>(mat, path, max_value, saturation, f, raw.stored);
  } else if (f > 1) {
    CopyPickedStoredValues<std::uint16_t>(mat, path, max_value, saturation, f, raw.stored);
  } else if (raw.stored_type == StoredType::kUint8) {
    CopyStoredValues<std::uint8_t>(mat, path, max_value, saturation, raw.stored);
  } else {
    CopyStoredValues<std::uint16_t>(mat, path, max_value, saturation, raw.stored);
  }
  return raw;
}

}  // namespace

std::string ToString(StoredType type) {
  switch (type) {
    case StoredType::kUint8:
      return "uint8";
    case StoredType::kUint16:
      return "uint16";
    case StoredType::kHalf:
      return "half";
    case StoredType::kFloat:
      return "float";
    case StoredType::kUint32:
      return "uint32";
  }
  return "unknown";
}

ImageInfo ReadImageInfo(const std::filesystem::path& path) {
  RequireFile(path);
  if (detail::IsExrFile(path)) return detail::ReadExrInfo(path);
  if (auto png = ReadPngHeader(path)) return *png;
  const cv::Mat mat = DecodeWithOpenCV(path);
  ImageInfo info;
  info.width_px = mat.cols;
  info.height_px = mat.rows;
  info.channels = mat.channels();
  info.stored_type = FromCvDepth(path, mat.depth());
  return info;
}

RawImage ReadImage(const std::filesystem::path& path, const ReadImageOptions& options) {
  RequireFile(path);
  if (options.saturation && !std::isfinite(*options.saturation)) {
    throw InputError(path.string() + ": saturation is not finite");
  }
  if (options.downsample < 1 || options.downsample > kMaxImageDownsample) {
    throw InputError(path.string() + ": downsampling factor " + std::to_string(options.downsample) +
                     " is outside 1.." + std::to_string(kMaxImageDownsample));
  }
  if (detail::IsExrFile(path)) {
    RawImage raw = detail::ReadExrImage(path, options);
    if (options.downsample > 1) raw.stored = DownsampleBlocks(raw.stored, options.downsample);
    return raw;
  }
  return ReadIntegerImage(path, options);
}

}  // namespace skydome
