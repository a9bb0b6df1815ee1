#pragma once
// Pictures of the geometry labels for people (docs/geometry_masks.md has the legend).
#include <cstdint>
#include <filesystem>
#include <span>

#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome {

/// Writes a PNG of `labels` in the legend's colours; with `truth_sky` (non-zero sky, one per
/// pixel) and `fused`, the pixels where the fused mask is wrong are painted over: false sky red,
/// missed sky yellow, only where `evaluate` is non-zero (empty: everywhere). ProcessingError
/// naming the file on failure.
void WriteGeometryLabelsPng(const std::filesystem::path& path, const GeometryLabels& labels,
                            const SkyMask* fused = nullptr, std::span<const std::uint8_t> truth_sky = {},
                            std::span<const std::uint8_t> evaluate = {});

}  // namespace skydome
