// The per-image label source: the colour mask, fused with the geometry labels for --masks fused.
#include "skydome/fusion/image_mask.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_image_mask.hpp"
#include "skydome/fusion/sky_in_view.hpp"
#include "skydome/segmentation/camera_mask_inputs.hpp"

namespace skydome {
namespace {

SkyMask ColourMask(const ImageContext& context, const SkyMaskOptions& options) {
  MaskInputs inputs = MaskInputsFor(*context.camera, *context.image, context.stored_type,
                                    context.flat_field);
  inputs.elevation_deg = context.elevation_deg;
  return ComputeColourSkyMask(*context.radiance, inputs, options);
}

// Pixels with a ray below (`below`) or at and above the horizon.
std::size_t PixelsWithRay(const ImageContext& context, double horizon_deg, bool below) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < context.elevation_deg.size(); ++i) {
    const float e = context.elevation_deg[i];
    if (!context.ray_valid[i] || !std::isfinite(e)) continue;
    n += below ? e < horizon_deg : e >= horizon_deg;
  }
  return n;
}

// Per pixel, the angle between its ray and the sun, degrees (180 where the camera has no ray),
// for the city-alone bloom rule and the silhouette's overhang near the sun (both sources); empty
// where the sun is unknown or neither rule can apply (off, or not its sources).
std::vector<float> SunAnglesDeg(const ImageContext& context, const MaskSettings& settings) {
  const FusionOptions::CityOnly& city_only = settings.fusion.city_only;
  const bool city_rule = city_only.on && city_only.bloom_needs_source && settings.geometry != nullptr &&
                         settings.geometry->has_city && !settings.geometry->has_lidar;
  const bool edge_rule = settings.fusion.solid_edge_growth && settings.fusion.solid_edge_min_sun_deg > 0.0 &&
                         settings.geometry != nullptr && settings.geometry->has_lidar;
  const bool rule_applies = city_rule || edge_rule;
  const Eigen::Vector3d& sun = context.sun_direction_enu;
  if (!rule_applies || !sun.allFinite()) return {};
  const Eigen::Vector3f s = sun.normalized().cast<float>();
  std::vector<float> deg(context.rays_world.size(), 180.0f);
  for (std::size_t i = 0; i < deg.size(); ++i) {
    if (!context.ray_valid[i]) continue;
    const float c = std::clamp(context.rays_world[i].dot(s), -1.0f, 1.0f);
    deg[i] = static_cast<float>(std::acos(c) * 180.0 / std::numbers::pi);
  }
  return deg;
}

// The fusion's options for this image: the sun's angles and the colour's bloom radius.
FusionOptions FusionFor(const MaskSettings& settings, std::span<const float> sun_angle_deg) {
  FusionOptions o = settings.fusion;
  o.sun_angle_deg = sun_angle_deg;
  o.bloom_radius_px = settings.colour.bloom_radius_px;
  return o;
}

// The open sky of the geometry, and where it clipped: the reasons are the fused mask's.
void CountClippedOpenSky(const GeometryLabels& geometry, ImageMask& result) {
  const std::vector<std::uint8_t>& reasons = result.mask.reasons;
  for (std::size_t i = 0; i < geometry.labels.size(); ++i) {
    if (static_cast<GeometryLabel>(geometry.labels[i]) != GeometryLabel::kOpenSky) continue;
    ++result.open_sky_pixels;
    if (static_cast<MaskReason>(reasons[i]) == MaskReason::kOverexposed) {
      result.clipped_open_sky_px.push_back(static_cast<std::uint32_t>(i));
    }
  }
}

// The fused mask from an earlier pass's geometry: what casting again would give.
void FuseAgain(const ImageContext& context, const MaskSettings& settings, const ImageMask& earlier,
               ImageMask& result) {
  CopyCastFacts(earlier, result);
  if (!earlier.geometry) return;  // no sky in view: the colour mask alone
  const std::vector<float> sun_deg = SunAnglesDeg(context, settings);
  FusedImageMask fused = FuseWithGeometryLabels(result.mask, context.radiance, *context.camera, *earlier.geometry,
                                                FusionFor(settings, sun_deg));
  result.mask = std::move(fused.mask);
  result.geometry = std::move(fused.geometry);
  CountClippedOpenSky(*result.geometry, result);
}

// The fused mask, or the colour mask alone when the image can see no sky (no rays then).
void FuseWithGeometry(const ImageContext& context, const MaskSettings& settings, ImageMask& result) {
  if (context.earlier != nullptr) return FuseAgain(context, settings, *context.earlier, result);
  GeometryLabelOptions options = settings.geometry_labels;
  const double horizon_deg = settings.colour.horizon_deg;
  options.horizon_deg = settings.cast_below_horizon ? -90.0 : horizon_deg;
  const auto per_pixel = static_cast<std::size_t>(options.rays_per_pixel);
  if (!settings.cast_below_horizon) {
    result.rays_skipped_below_horizon = per_pixel * PixelsWithRay(context, horizon_deg, true);
  }
  result.used = MaskSource::kFused;
  if (!settings.cast_skyless_images) {
    const SkyInView view = ImageSkyInView(*settings.geometry, context.image->pose.C_world, context.rays_world,
                                          context.camera->intrinsics.width_px, horizon_deg, options);
    result.geometry_rays += view.probe_rays;
    if (!view.possible) {
      result.no_sky_in_view = true;
      result.rays_skipped_no_sky_in_view = per_pixel * PixelsWithRay(context, options.horizon_deg, false);
      result.warnings.push_back(context.image->file + ": no sky in view (" + view.why +
                                "): no geometry rays, the colour mask alone");
      return;
    }
  }
  const std::vector<float> sun_deg = SunAnglesDeg(context, settings);
  FusedImageMask fused = ComputeFusedImageMask(result.mask, context.radiance, *settings.geometry,
                                               *context.camera, *context.image, options, FusionFor(settings, sun_deg),
                                               {context.rays_camera, context.ray_valid});
  result.mask = std::move(fused.mask);
  result.warnings = std::move(fused.warnings);
  if (fused.changes.city_only_darker_than_walls) {
    char share[32];
    std::snprintf(share, sizeof share, "%.2f", settings.fusion.city_only.min_sky_to_wall);
    result.warnings.push_back(context.image->file + ": the city model's open sky is far darker than its walls (below " +
                              share + " of their median): taken for a building the model lacks, the colour mask "
                              "decides there");
  }
  result.geometry_rays += fused.geometry.rays_cast + fused.geometry.probe_rays;
  result.geometry_cast_seconds = fused.geometry.cast_seconds;
  result.rays_copied_coarse_to_fine = fused.geometry.rays_copied;
  result.rays_edge = fused.geometry.rays_edge;
  CountClippedOpenSky(fused.geometry, result);
  result.geometry = std::move(fused.geometry);
  std::vector<float>().swap(result.geometry->sky_coverage);  // the fusion does not read it
}

}  // namespace

void CopyCastFacts(const ImageMask& from, ImageMask& to) {
  to.used = from.used;
  to.warnings = from.warnings;
  to.geometry_rays = from.geometry_rays;
  to.geometry_cast_seconds = from.geometry_cast_seconds;
  to.rays_skipped_below_horizon = from.rays_skipped_below_horizon;
  to.rays_skipped_no_sky_in_view = from.rays_skipped_no_sky_in_view;
  to.rays_copied_coarse_to_fine = from.rays_copied_coarse_to_fine;
  to.rays_edge = from.rays_edge;
  to.no_sky_in_view = from.no_sky_in_view;
}

ImageMask ComputeImageMask(const ImageContext& context, const MaskSettings& settings) {
  if (context.image == nullptr || context.camera == nullptr || context.radiance == nullptr) {
    throw InputError("ComputeImageMask: the context needs its image, camera and radiance");
  }
  const std::size_t pixels = context.radiance->PixelCount();
  if (context.elevation_deg.size() != pixels) {
    throw InputError("ComputeImageMask: " + context.image->file + ": " +
                     std::to_string(context.elevation_deg.size()) + " elevations for " +
                     std::to_string(pixels) + " pixels");
  }
  ImageMask result;
  result.mask = ColourMask(context, settings.colour);
  result.used = MaskSource::kColour;
  if (settings.source == MaskSource::kFused && settings.geometry != nullptr && !settings.geometry->empty()) {
    FuseWithGeometry(context, settings, result);
  }
  return result;
}

}  // namespace skydome
