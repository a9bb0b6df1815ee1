#pragma once
// Measuring masks against a synthetic segment's truth (docs/synth.md): false sky and missed sky
// over the pixels above the horizon per the TRUE pose and not overexposed (CONTRACT.md,
// "Measures"), and the colour mask of one manifest image as the paper's pipeline makes it, so
// colour-only and fused masks can be compared before and besides `skydome eval`.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "skydome/core/pose.hpp"
#include "skydome/core/radiometry.hpp"
#include "skydome/core/segment_manifest.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome {

struct MaskScore {
  std::size_t evaluated = 0;   ///< above the true horizon, not overexposed
  std::size_t truth_sky = 0;
  std::size_t false_sky = 0;   ///< taken as sky, truth not sky
  std::size_t missed_sky = 0;  ///< truth sky, not taken as sky

  double FalseSkyRate() const { return evaluated ? static_cast<double>(false_sky) / evaluated : 0.0; }
  double MissedSkyRate() const { return evaluated ? static_cast<double>(missed_sky) / evaluated : 0.0; }
  /// Missed sky as a share of the true sky (what coverage the margins cost).
  double MissedOfTruthSky() const { return truth_sky ? static_cast<double>(missed_sky) / truth_sky : 0.0; }
  MaskScore& operator+=(const MaskScore& o);
};

/// Scores `labels` (MaskLabel values: non-zero is sky) against `truth_sky` (non-zero is sky)
/// over the pixels where `evaluate` is non-zero. The three spans have one size (else
/// InputError).
MaskScore ScoreSkyMask(std::span<const std::uint8_t> labels, std::span<const std::uint8_t> truth_sky,
                       std::span<const std::uint8_t> evaluate);

/// One image of truth/truth.json.
struct SyntheticTruthImage {
  std::string file;
  Pose true_pose;
  std::filesystem::path labels_sky;  ///< resolved
};

/// Reads truth/truth.json of a synthetic segment folder. InputError naming the file and key.
std::vector<SyntheticTruthImage> ReadSyntheticTruth(const std::filesystem::path& segment_folder);

/// The colour mask of one manifest image, as the paper's pipeline makes it: relative radiance,
/// the horizon cut from the image's given pose. `overexposed` (1 per pixel) comes back too.
SkyMask ComputeImageColourMask(const SegmentManifest& manifest, const ImageEntry& image,
                               const FlatField* flat_field, const SkyMaskOptions& options,
                               std::vector<std::uint8_t>* overexposed = nullptr,
                               LinearImage* radiance_out = nullptr);

/// 1 where the pixel's ray at `pose` is at or above `horizon_deg`, 0 else (and outside the lens).
std::vector<std::uint8_t> AboveHorizon(const CameraSpec& camera, const Pose& pose, double horizon_deg = 0.0);

/// Reads an 8-bit single-channel PNG of the given size (truth labels). InputError naming the file.
std::vector<std::uint8_t> ReadLabelPng(const std::filesystem::path& path, int width_px, int height_px);

}  // namespace skydome
