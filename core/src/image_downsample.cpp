// Images and cameras at 1/F of their size (image_downsample.hpp).
#include "skydome/core/image_downsample.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

// Each block's representing pixel of an interleaved float image of 3 channels.
std::vector<float> PickedPixels(const std::vector<float>& values, int width, int height, int factor) {
  const int w = DownsampledSize(width, factor);
  const int h = DownsampledSize(height, factor);
  const int o = BlockPixelOffset(factor);
  std::vector<float> out(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    const float* row = values.data() + (static_cast<std::size_t>(factor) * y + o) * width * 3;
    float* picked = out.data() + static_cast<std::size_t>(y) * w * 3;
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) picked[3 * x + c] = row[3 * (factor * x + o) + c];
    }
  }
  return out;
}

}  // namespace

int DownsampledSize(int full_px, int factor) { return factor >= 1 ? full_px / factor : 0; }

int BlockPixelOffset(int factor) { return factor / 2; }

CameraIntrinsics DownsampledIntrinsics(const CameraIntrinsics& full, int factor, const std::string& where) {
  if (factor < 1 || factor > kMaxImageDownsample) {
    throw InputError("--image-downsample " + std::to_string(factor) + " is outside 1.." +
                     std::to_string(kMaxImageDownsample));
  }
  if (full.width_px < factor || full.height_px < factor) {
    throw InputError(where + ": the image, " + std::to_string(full.width_px) + " x " + std::to_string(full.height_px) +
                     " px, is smaller than --image-downsample " + std::to_string(factor));
  }
  if (full.model == CameraModel::kEquirectangular && factor > 1) {
    throw InputError(where + ": an equirectangular image cannot be downsampled: its pixel centres include both "
                     "poles and both 180 deg columns, so a block of its pixels is no pixel of a smaller "
                     "equirectangular image");
  }
  CameraIntrinsics small = full;
  small.width_px = DownsampledSize(full.width_px, factor);
  small.height_px = DownsampledSize(full.height_px, factor);
  const double f = factor;
  const double offset = BlockPixelOffset(factor);
  small.fx_px = full.fx_px / f;
  small.fy_px = full.fy_px / f;
  small.cx_px = (full.cx_px - offset) / f;
  small.cy_px = (full.cy_px - offset) / f;
  return small;
}

int DownsampleForPixelAngle(const CameraIntrinsics& full, double max_pixel_angle_rad) {
  if (!std::isfinite(max_pixel_angle_rad) || !(max_pixel_angle_rad > 0.0)) {
    throw InputError("the processed pixel angle must be finite and > 0, got " + std::to_string(max_pixel_angle_rad));
  }
  if (full.model == CameraModel::kEquirectangular) return 1;
  const double px_per_rad = std::max(full.fx_px, full.fy_px);
  if (!std::isfinite(px_per_rad) || !(px_per_rad > 0.0)) return 1;  // Camera::Create names the fault
  const double factor = std::floor(max_pixel_angle_rad * px_per_rad);
  return static_cast<int>(std::clamp(factor, 1.0, static_cast<double>(kMaxImageDownsample)));
}

LinearImage DownsampleBlocks(const LinearImage& full, int factor) {
  if (factor == 1) return full;
  LinearImage small;
  small.width_px = DownsampledSize(full.width_px, factor);
  small.height_px = DownsampledSize(full.height_px, factor);
  small.rgb = PickedPixels(full.rgb, full.width_px, full.height_px, factor);
  small.saturated.assign(small.PixelCount(), 0);
  for (int y = 0; y < small.height_px * factor; ++y) {
    const std::uint8_t* row = full.saturated.data() + full.PixelIndex(0, y);
    std::uint8_t* out = small.saturated.data() + small.PixelIndex(0, y / factor);
    for (int x = 0; x < small.width_px * factor; ++x) out[x / factor] |= row[x];
  }
  return small;
}

FlatField DownsampleBlocks(const FlatField& full, int factor) {
  if (factor == 1) return full;
  FlatField small;
  small.width_px = DownsampledSize(full.width_px, factor);
  small.height_px = DownsampledSize(full.height_px, factor);
  small.rgb = PickedPixels(full.rgb, full.width_px, full.height_px, factor);
  small.source = full.source;
  return small;
}

std::vector<std::uint8_t> UpsampleLabels(const std::vector<std::uint8_t>& labels, int factor, int full_width_px,
                                         int full_height_px) {
  const int w = DownsampledSize(full_width_px, factor);
  const int h = DownsampledSize(full_height_px, factor);
  if (labels.size() != static_cast<std::size_t>(w) * h) {
    throw std::invalid_argument("UpsampleLabels: " + std::to_string(labels.size()) + " labels for a " +
                                std::to_string(w) + " x " + std::to_string(h) + " image");
  }
  std::vector<std::uint8_t> full(static_cast<std::size_t>(full_width_px) * full_height_px, 0);
  for (int y = 0; y < h * factor; ++y) {
    const std::uint8_t* in = labels.data() + static_cast<std::size_t>(y / factor) * w;
    std::uint8_t* out = full.data() + static_cast<std::size_t>(y) * full_width_px;
    for (int x = 0; x < w * factor; ++x) out[x] = in[x / factor];
  }
  return full;
}

}  // namespace skydome
