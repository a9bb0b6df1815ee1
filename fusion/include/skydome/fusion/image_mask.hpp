#pragma once
// The sky labels of one image of a segment: the one place where the label source is chosen, so
// that the geometry-fused masks (next issue) slot in here. Today: the colour mask.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "skydome/core/image_io.hpp"
#include "skydome/core/linear_image.hpp"
#include "skydome/core/radiometry.hpp"
#include "skydome/core/segment_manifest.hpp"
#include "skydome/fusion/geometry_fusion.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/fusion/reconstruct_options.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome {

/// Everything known about one image when its mask is made. Pointers and spans refer to the
/// caller's data and must outlive the call.
struct ImageContext {
  std::size_t index = 0;  ///< in the manifest's images
  const ImageEntry* image = nullptr;
  const CameraSpec* camera = nullptr;
  const LinearImage* radiance = nullptr;  ///< relative radiance with saturation flags
  StoredType stored_type = StoredType::kUint16;
  const FlatField* flat_field = nullptr;  ///< nullptr: none
  /// Unit ray per pixel in ENU (row-major), NaN where the camera has none, and its flag.
  std::span<const Eigen::Vector3f> rays_world;
  std::span<const std::uint8_t> ray_valid;
  std::span<const float> elevation_deg;  ///< per pixel, NaN where no ray
  /// The camera's pixel-centre rays in its frame (double, Camera::UnprojectImage's), made once
  /// per camera; empty: the fused masks make them again.
  std::span<const Eigen::Vector3d> rays_camera;
  /// This image's mask from an earlier pass with other colour options (the first pass of a run
  /// whose colour regime turned out overcast): its geometry is fused again, not cast again.
  const struct ImageMask* earlier = nullptr;
  /// The sun at the image's time (unit, ENU); NaN: unknown (the fusion's bloom-source rule is off).
  Eigen::Vector3d sun_direction_enu = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

struct MaskSettings {
  MaskSource source = MaskSource::kColour;
  /// The colour tests' options (segmentation/: defaults provisional, docs/colour_masks.md).
  SkyMaskOptions colour;
  /// kFused: the segment's geometry, loaded once (nullptr or empty: colour masks) and the
  /// options of its labels (docs/geometry_masks.md).
  const SegmentGeometry* geometry = nullptr;
  GeometryLabelOptions geometry_labels;
  /// The savings' switches (ReconstructOptions): cast the pixels below the horizon too; cast
  /// images with no sky in view too (sky_in_view.hpp).
  bool cast_below_horizon = false;
  bool cast_skyless_images = false;
  /// The fusion's options (the run sets the segment's sky brightness for a second pass).
  FusionOptions fusion;
};

struct ImageMask {
  SkyMask mask;
  MaskSource used = MaskSource::kColour;
  std::vector<std::string> warnings;
  std::size_t geometry_rays = 0;      ///< rays cast for the geometry labels
  double geometry_cast_seconds = 0;   ///< their casting time
  /// Rays not cast, per saving: pixels below the horizon (sub-rays of pixels with a ray below
  /// it), an image with no sky in view (those it would have cast), hits copied by the
  /// coarse-to-fine casting.
  std::size_t rays_skipped_below_horizon = 0;
  std::size_t rays_skipped_no_sky_in_view = 0;
  std::size_t rays_copied_coarse_to_fine = 0;
  std::size_t rays_edge = 0;  ///< of geometry_rays, the edge rays' (GeometryLabelOptions::edge_rays)
  bool no_sky_in_view = false;
  /// Fused masks: the pixels the geometry sees as open sky, and those of them that clipped (their
  /// indices, row-major): lower bounds on the sky (skydome/sky/clipped_sky.hpp).
  std::size_t open_sky_pixels = 0;
  std::vector<std::uint32_t> clipped_open_sky_px;
  /// kFused, when cast: the geometry labels that were fused (for a later pass: ImageContext::
  /// earlier), without their sky coverage.
  std::optional<GeometryLabels> geometry;
};

/// Copies what `from` says about its casting (source used, warnings, ray counts, no sky in view)
/// into `to`, not its colour mask, geometry labels or clipped pixels: what a second pass over
/// the same geometry reports as its own.
void CopyCastFacts(const ImageMask& from, ImageMask& to);

/// The labels of `context`'s image. kFused falls back to the colour mask with the warning
/// "geometry masks not available yet". Throws InputError on a context whose sizes disagree.
ImageMask ComputeImageMask(const ImageContext& context, const MaskSettings& settings);

}  // namespace skydome
