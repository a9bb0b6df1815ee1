#pragma once
// Small image files of the synthetic segments' truth: 8-bit label maps and tone-mapped previews.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace skydome {

/// An 8-bit single-channel PNG of `values` (row-major, width * height). Throws ProcessingError
/// naming the file when it cannot be written, InputError on a size mismatch.
void WriteLabelPng(const std::filesystem::path& path, int width_px, int height_px,
                   const std::vector<std::uint8_t>& values);

/// An 8-bit RGB PNG of linear `rgb` (interleaved, row-major): value / white, clipped to 1, sRGB
/// gamma. For looking at, not for measuring.
void WritePreviewPng(const std::filesystem::path& path, int width_px, int height_px, const std::vector<float>& rgb,
                     double white);

}  // namespace skydome
