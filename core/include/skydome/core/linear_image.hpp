#pragma once
// A linear RGB image in float with per-pixel, per-channel saturation flags (CONTRACT.md: pixel
// values). Pixel (x, y) follows OpenCV's convention: row-major, row 0 at the top.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace skydome {

/// Bit c of LinearImage::saturated is set where channel c (0 R, 1 G, 2 B) was clipped.
inline constexpr std::uint8_t kSaturatedR = 1u << 0;
inline constexpr std::uint8_t kSaturatedG = 1u << 1;
inline constexpr std::uint8_t kSaturatedB = 1u << 2;

struct LinearImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<float> rgb;               ///< interleaved R, G, B, row-major: 3 * width * height
  std::vector<std::uint8_t> saturated;  ///< one byte per pixel, bits kSaturatedR/G/B

  LinearImage() = default;
  /// A black image without saturated pixels.
  LinearImage(int width, int height)
      : width_px(width),
        height_px(height),
        rgb(static_cast<std::size_t>(width) * height * 3, 0.0f),
        saturated(static_cast<std::size_t>(width) * height, 0) {}

  std::size_t PixelCount() const { return static_cast<std::size_t>(width_px) * height_px; }
  std::size_t PixelIndex(int x, int y) const { return static_cast<std::size_t>(y) * width_px + x; }
  float& At(int x, int y, int channel) { return rgb[PixelIndex(x, y) * 3 + channel]; }
  float At(int x, int y, int channel) const { return rgb[PixelIndex(x, y) * 3 + channel]; }
  /// The contract's overexposed pixel: any channel clipped.
  bool IsOverexposed(int x, int y) const { return saturated[PixelIndex(x, y)] != 0; }
  bool IsChannelSaturated(int x, int y, int channel) const {
    return (saturated[PixelIndex(x, y)] >> channel) & 1u;
  }
};

}  // namespace skydome
