// Presets and the checks of the reconstruction's options.
#include "skydome/fusion/reconstruct_options.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "skydome/core/error.hpp"
#include "skydome/core/image_downsample.hpp"
#include "skydome/lidar/point_thinning.hpp"

namespace skydome {

std::string ToString(MaskSource source) {
  return source == MaskSource::kColour ? "colour" : "fused";
}

MaskSource ParseMaskSource(const std::string& text) {
  if (text == "colour") return MaskSource::kColour;
  if (text == "fused") return MaskSource::kFused;
  throw InputError("--masks '" + text + "' is not one of: colour, fused");
}

std::string ToString(Preset preset) {
  switch (preset) {
    case Preset::kFast: return "fast";
    case Preset::kBalanced: return "balanced";
    case Preset::kAccurate: return "accurate";
  }
  return "balanced";
}

std::string ToString(FillBlend blend) {
  switch (blend) {
    case FillBlend::kBoth: return "both";
    case FillBlend::kOutside: return "outside";
    case FillBlend::kAdaptive: return "adaptive";
  }
  return "?";
}

FillBlend ParseFillBlend(const std::string& text) {
  if (text == "both") return FillBlend::kBoth;
  if (text == "outside") return FillBlend::kOutside;
  if (text == "adaptive") return FillBlend::kAdaptive;
  throw InputError("--fill-blend '" + text + "' is not one of: both, outside, adaptive");
}

Preset ParsePreset(const std::string& text) {
  if (text == "fast") return Preset::kFast;
  if (text == "balanced") return Preset::kBalanced;
  if (text == "accurate") return Preset::kAccurate;
  throw InputError("--preset '" + text + "' is not one of: fast, balanced, accurate");
}

int ImageDownsampleFor(const CameraIntrinsics& camera, const ReconstructOptions& options) {
  if (camera.model == CameraModel::kEquirectangular) return 1;
  if (options.image_downsample != kAutoImageDownsample) return options.image_downsample;
  const double dome_row_rad = std::numbers::pi / options.dome_height_px;
  return DownsampleForPixelAngle(camera, dome_row_rad / kProcessedPixelsPerDomeRow);
}

std::string ImageDownsampleText(int image_downsample) {
  return image_downsample == kAutoImageDownsample ? "auto" : std::to_string(image_downsample);
}

MaskSource ResolvedMaskSource(const ReconstructOptions& options, bool has_geometry) {
  if (options.masks) return *options.masks;
  return has_geometry ? MaskSource::kFused : MaskSource::kColour;
}

ReconstructOptions ReconstructOptions::FromPreset(Preset preset) {
  ReconstructOptions o;
  o.preset = preset;
  switch (preset) {
    case Preset::kFast:
      // Fast saves on the fit (one Perez fit, no bags, on 4 samples per cell) and the rays; the
      // overlaps weighed by the model, the warm veil rounds, every pixel as a sample and the 16
      // starts cost it about 5 % of CPU and bring its dome to accurate's (docs/performance.md,
      // "Fast takes balanced's aggregation, session 18").
      o.fit_max_per_cell = 4;
      o.fit_sparse_samples = 1024;
      o.rays_per_pixel = 1;
      o.coarse_step_px = 8;
      o.lidar_voxel_m = 0.1;
      o.image_downsample = kAutoImageDownsample;
      o.overlap_scale = kPresetOverlapScale;
      o.veil_refits = kPresetVeilRefits;
      o.veil_refit_warm = true;
      break;
    case Preset::kBalanced:
      o.edge_rays = true;
      o.lidar_voxel_m = 0.05;
      o.image_downsample = kAutoImageDownsample;
      o.overlap_scale = kPresetOverlapScale;
      o.fit_bags = kPresetFitBags;
      o.veil_refits = kPresetVeilRefits;
      o.veil_refit_warm = true;
      break;
    case Preset::kAccurate:
      o.pixel_stride_px = 1;
      o.fit_max_per_cell = 16;
      o.fit_all_starts = true;
      o.fit_bags = kPresetFitBags;
      o.veil_refits = kPresetVeilRefits;
      o.rays_per_pixel = 4;
      o.coarse_step_px = 1;
      o.image_downsample = 1;
      o.overlap_scale = kPresetOverlapScale;
      break;
  }
  return o;
}

void ReconstructOptions::Check() const {
  if (threads < 0) {
    throw InputError("--threads " + std::to_string(threads) + " must be >= 0 (0: all cores)");
  }
  if (dome_height_px < 8 || dome_height_px > 8192) {
    throw InputError("--dome-height " + std::to_string(dome_height_px) + " is outside 8..8192");
  }
  if (pixel_stride_px < 1 || pixel_stride_px > 64) {
    throw InputError("--pixel-stride " + std::to_string(pixel_stride_px) + " is outside 1..64");
  }
  if (fit_sparse_samples < 0 || fit_sparse_samples > 65536) {
    throw InputError("--fit-sparse-samples " + std::to_string(fit_sparse_samples) + " is outside 0..65536");
  }
  if (fit_max_per_cell < 1 || fit_max_per_cell > 4096) {
    throw InputError("--fit-per-cell " + std::to_string(fit_max_per_cell) + " is outside 1..4096");
  }
  if (fit_bags < 1 || fit_bags > 16) {
    throw InputError("--fit-bags " + std::to_string(fit_bags) + " is outside 1..16");
  }
  if (veil_refits < 0 || veil_refits > 16) {
    throw InputError("--veil-refits " + std::to_string(veil_refits) + " is outside 0..16");
  }
  if (selection_min_heldout < 0 || selection_min_heldout > 100000) {
    throw InputError("--selection-min-heldout " + std::to_string(selection_min_heldout) +
                     " is outside 0..100000 (0: one split whatever it holds back)");
  }
  if (selection_folds != 1 && selection_folds != 4) {
    throw InputError("--selection-folds " + std::to_string(selection_folds) + " is not one of: 1, 4");
  }
  if (rays_per_pixel != 1 && rays_per_pixel != 4 && rays_per_pixel != 9) {
    throw InputError("--rays-per-pixel " + std::to_string(rays_per_pixel) + " is not one of: 1, 4, 9");
  }
  if (coarse_step_px < 1 || coarse_step_px > 32) {
    throw InputError("--coarse-step " + std::to_string(coarse_step_px) +
                     " is outside 1..32 (1: every pixel cast)");
  }
  if (!std::isfinite(lidar_voxel_m) || lidar_voxel_m < 0 || lidar_voxel_m > kMaxThinVoxelM) {
    std::ostringstream s;
    s << "--lidar-voxel " << lidar_voxel_m << " is outside 0.." << kMaxThinVoxelM << " m (0: every lidar point kept)";
    throw InputError(s.str());
  }
  if (!std::isfinite(unobserved_city_allowance_m) || unobserved_city_allowance_m < 0 ||
      unobserved_city_allowance_m > 200) {
    std::ostringstream s;
    s << "--unobserved-city-allowance-m " << unobserved_city_allowance_m << " is outside 0..200 m";
    throw InputError(s.str());
  }
  if (!(thin_dark_min_contrast > 0.0 && thin_dark_min_contrast < 1.0)) {
    throw InputError("--thin-dark-contrast " + std::to_string(thin_dark_min_contrast) + " is outside (0, 1)");
  }
  if (solid_edge_max_depth_px < 0 || solid_edge_max_depth_px > 255) {
    throw InputError("--solid-edge-depth " + std::to_string(solid_edge_max_depth_px) + " is outside 0..255");
  }
  if (sky_speckles_max_px < 1 || sky_speckles_max_px > 1024) {
    throw InputError("--sky-speckles-px " + std::to_string(sky_speckles_max_px) + " is outside 1..1024");
  }
  if (!(sky_ring_max_step >= 0.0 && sky_ring_max_step <= 1.0)) {
    throw InputError("--sky-ring-max-step " + std::to_string(sky_ring_max_step) + " is outside 0..1");
  }
  if (!(pale_cloud_max_warmth >= -1.0 && pale_cloud_max_warmth <= 1.0)) {
    throw InputError("--pale-cloud-max-warmth " + std::to_string(pale_cloud_max_warmth) + " is outside -1..1");
  }
  if (pale_cloud_depth_px < 0 || pale_cloud_depth_px > 1024) {
    throw InputError("--pale-cloud-depth-px " + std::to_string(pale_cloud_depth_px) + " is outside 0..1024");
  }
  if (!std::isfinite(unscanned_city_band_m) || unscanned_city_band_m < 0 || unscanned_city_band_m > 20) {
    std::ostringstream s;
    s << "--unscanned-city-band-m " << unscanned_city_band_m << " is outside 0..20 m";
    throw InputError(s.str());
  }
  if (!(volume_hull_tolerance_m >= 0 && volume_hull_tolerance_m <= 1)) {
    std::ostringstream s;
    s << "--volume-hull-tolerance-m " << volume_hull_tolerance_m << " is outside 0..1 m";
    throw InputError(s.str());
  }
  if (image_downsample != kAutoImageDownsample && (image_downsample < 1 || image_downsample > kMaxImageDownsample)) {
    throw InputError("--image-downsample " + std::to_string(image_downsample) + " is not auto or in 1.." +
                     std::to_string(kMaxImageDownsample) + " (1: every image at its own size)");
  }
  if (min_fit_samples < 6) {
    throw InputError("min_fit_samples must be >= 6 (the Perez model's parameters per channel)");
  }
  if (min_veil_samples < 2) throw InputError("min_veil_samples must be >= 2");
  if (min_fit_cells < 1) throw InputError("min_fit_cells must be >= 1");
  if (!std::isfinite(thin_blue_min_blue_share) || thin_blue_min_blue_share < 0 || thin_blue_min_blue_share > 1) {
    throw InputError("--thin-blue-min-share " + std::to_string(thin_blue_min_blue_share) + " is outside 0..1");
  }
  if (thin_blue_min_cells < 1 || thin_blue_min_cells > 512) {
    throw InputError("--thin-blue-min-cells " + std::to_string(thin_blue_min_cells) + " is outside 1..512");
  }
  if (!std::isfinite(min_blue_share) || min_blue_share < 0 || min_blue_share > 1) {
    throw InputError("--min-blue-share " + std::to_string(min_blue_share) + " is outside 0..1");
  }
  if (!std::isfinite(smear_min_significance) || smear_min_significance < 1 || smear_min_significance > 100) {
    throw InputError("--smear-min-z " + std::to_string(smear_min_significance) + " is outside 1..100");
  }
  if (!std::isfinite(clear_without_perez_min_blue_share) || clear_without_perez_min_blue_share < 0 ||
      clear_without_perez_min_blue_share > 1) {
    throw InputError("clear_without_perez_min_blue_share must be in [0, 1]");
  }
  if (!(fill_agrees_within > 1) || !(fill_disagrees_beyond > fill_agrees_within) || !std::isfinite(fill_disagrees_beyond)) {
    throw InputError("--fill-agree-within and --fill-disagree-beyond need 1 < A < B, not " +
                     std::to_string(fill_agrees_within) + " and " + std::to_string(fill_disagrees_beyond));
  }
  if (!std::isfinite(city_dark_max_spread) || city_dark_max_spread < 0 || city_dark_max_spread > 1) {
    throw InputError("--city-dark-max-spread must be in [0, 1] (0: off), not " + std::to_string(city_dark_max_spread));
  }
  if (!std::isfinite(unknown_growth_dim_max_spread) || unknown_growth_dim_max_spread < 0 ||
      unknown_growth_dim_max_spread > 1) {
    throw InputError("--growth-dim-max-spread must be in [0, 1], not " + std::to_string(unknown_growth_dim_max_spread));
  }
  if (!std::isfinite(colour_sky_max_spread) || colour_sky_max_spread < 0 || colour_sky_max_spread > 1) {
    throw InputError("--overcast-sky-max-spread must be in [0, 1] (0: off), not " + std::to_string(colour_sky_max_spread));
  }
  if (!std::isfinite(min_covered_share) || min_covered_share < 0 || min_covered_share > 1) {
    throw InputError("min_covered_share must be in [0, 1]");
  }
  if (sky_edge_ramp_px < 0 || sky_edge_ramp_px > kMaxSkyEdgeRampPx) {
    throw InputError("--sky-edge-ramp " + std::to_string(sky_edge_ramp_px) + " is outside 0.." +
                     std::to_string(kMaxSkyEdgeRampPx) + " px (0: every sky pixel at its full weight)");
  }
  if (!std::isfinite(overlap_scale) || overlap_scale < 0 || overlap_scale > 1) {
    std::ostringstream s;
    s << "--overlap-scale " << overlap_scale << " is outside 0..1 (0: the images' plain weighted mean)";
    throw InputError(s.str());
  }
  if (!std::isfinite(blend_width_deg) || blend_width_deg < 0 || blend_width_deg > 45) {
    throw InputError("blend_width_deg must be in [0, 45]");
  }
}

}  // namespace skydome
