#pragma once
// Internal to reconstruction.cpp: the per-image work of a run. Phase one (every image): radiance,
// world rays, labels, counts, the fit's subsampled samples and the raw dome accumulation. Phase
// two (images affected by the sun, after the model): the veil offset and the corrected
// accumulation. The labels are kept between the phases; the radiance is read again.
#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "skydome/core/camera.hpp"
#include "skydome/core/radiometry.hpp"
#include "skydome/core/segment_manifest.hpp"
#include "skydome/fusion/image_mask.hpp"
#include "skydome/fusion/reconstruction_report.hpp"
#include "skydome/sky/dome_aggregation.hpp"
#include "skydome/sky/dome_subsampling.hpp"
#include "skydome/sky/sky_radiance_function.hpp"

namespace skydome::fusion_internal {

/// A camera's rays in its own frame and pixel solid angles (both independent of the pose), and
/// its flat-field: computed once per camera. The rays are kept in double, as the geometry labels
/// take them (the world rays of the colour tests are their float casts, as before).
/// With --image-downsample F > 1 every image is processed at 1/F of its size: `spec` and
/// `camera` are then those of the downsampled image (image_downsample.hpp).
struct CameraRays {
  std::vector<Eigen::Vector3d> rays_camera;
  std::vector<std::uint8_t> valid;
  std::vector<float> solid_angle_sr;
};
/// The rays and the flat-field are shared by the cameras that have the same (a rig's cameras of
/// one lens, one flat-field file named by several cameras): made and held once.
struct CameraData {
  CameraData(CameraSpec s, Camera c) : spec(std::move(s)), camera(std::move(c)) {}
  CameraSpec spec;  ///< the manifest's, with the intrinsics of the processed image
  Camera camera;
  int downsample = 1;
  std::shared_ptr<const CameraRays> rays;
  std::shared_ptr<const FlatField> flat_field;  ///< at the processed size; null: none
};
using CameraTable = std::map<std::string, std::unique_ptr<CameraData>>;

/// Loads the flat-fields (InputError naming the camera on a bad one) and computes the rays, at
/// 1/F of each camera's size, F its entry in `downsample` (1 where it has none). Cameras that
/// name the same flat-field file share its decode; with `share_same_flat_bytes` so do cameras
/// whose files hold the same bytes (SameFileBytes: copies of one file decode to the same values).
CameraTable PrepareCameras(const SegmentManifest& manifest, const std::map<std::string, int>& downsample = {},
                           bool share_same_flat_bytes = true);

struct ImageStageSettings {
  MaskSettings mask;
  int stride_px = 1;
  DomeGrid grid;
  DomeSubsamplingOptions subsampling;
  int min_veil_samples = 50;
  /// The sky samples' dome weight ramps up over this many pixels from the edge of each image's
  /// measured sky (SkyEdgeWeights); 0: every sky pixel at its full weight. The fit and the veil
  /// take their samples at full weight.
  int sky_edge_ramp_px = 0;
  /// Keep every image's own dome accumulation for the overlap weighting (--overlap-scale).
  bool keep_image_accumulators = false;
  /// Keep each image's geometry labels (ImageResult::geometry_pass), for a second pass with
  /// other colour options that fuses them again instead of casting again.
  bool keep_geometry = false;
  /// Keep the processed radiance of the images affected by the sun (ImageResult::radiance) for
  /// the veil pass, instead of reading and decoding them again. The run sets it when all its
  /// processed images together stay within kKeptRadianceBudgetBytes.
  bool keep_affected_radiance = false;
  /// The images (and the veil pass) in a pipeline rather than batches (ReconstructOptions::
  /// image_pipeline).
  bool pipeline = true;
  /// Measure each image's vertical smear on its sky and take it out where significant
  /// (ReconstructOptions::smear_correction).
  bool smear_correction = true;
  double smear_min_significance = 3.5;
};

/// What keeping every image's processed radiance may cost (13 bytes per pixel: R, G, B in float
/// and the saturation byte). The full-size segment's 12 images of 2048 x 1536 take 490 MB, half
/// their size 123 MB.
inline constexpr std::size_t kKeptRadianceBudgetBytes = std::size_t{256} << 20;

/// The bytes that keeping the processed radiance of every image of `manifest` takes.
std::size_t ProcessedRadianceBytes(const SegmentManifest& manifest, const CameraTable& cameras);

/// What keeping every image's own dome accumulation for the overlap weighting (--overlap-scale)
/// may cost: 4 doubles per upper-hemisphere dome pixel per image, 8.4 MB at 512 rows, so a
/// segment of hundreds of images would hold gigabytes. Over it the overlaps are merged as their
/// plain weighted mean and the report says so. 1 GiB: 128 images at 512 rows.
inline constexpr std::size_t kKeptAccumulatorsBudgetBytes = std::size_t{1} << 30;

/// The bytes that keeping `images` dome accumulators on `grid` takes (DomeAccumulator's storage).
std::size_t ImageAccumulatorsBytes(std::size_t images, const DomeGrid& grid);

struct ImageResult {
  ImageReport report;
  std::vector<std::uint8_t> labels;  ///< at the processed size (CameraData::spec)
  int labels_downsample = 1;         ///< the image's size over the labels' (CameraData::downsample)
  long long lit_pixels = 0;         ///< for the colour regime switch (SkyMask)
  long long blue_light_pixels = 0;
  long long overexposed_above_horizon = 0;  ///< for the failure line when no sky is left
  std::vector<SkySample> blue_fit;  ///< blue sky, reliable and affected subsampled apart
  std::vector<SkySample> sky_fit;   ///< every sky label, subsampled
  /// Fused masks: open-sky pixels, the clipped ones, and those as lower-bound samples (their
  /// stored radiance), subsampled over the dome.
  long long open_sky_pixels = 0;
  long long clipped_open_sky_pixels = 0;
  std::vector<SkySample> clipped_sky;
  std::optional<DomeAccumulator> raw;
  /// keep_geometry: the mask's geometry part (labels, counts, warnings), no colour mask.
  std::optional<ImageMask> geometry_pass;
  /// keep_affected_radiance and the image affected: its processed radiance, for the veil pass.
  std::optional<LinearImage> radiance;
};

/// An image read before its processing (ReadImagesAhead): its processed radiance and stored
/// type, or why it could not be read (the InputError's text, which ProcessImage then reports as
/// it would its own read's). The world rays are not kept: ProcessImage makes them (1 ms).
struct ImageReadAhead {
  std::optional<LinearImage> radiance;
  StoredType stored_type = StoredType::kUint16;
  std::string error;
};

/// What the images read ahead of their processing may hold together (radiance and saturation
/// flags, 13 bytes per processed pixel). Under it every image of the full-size segment at 1/3 of
/// its size (12 x 4.5 MB) or of twelve 640 x 480 ones (48 MB); at full size the first three of
/// 2048 x 1536. The veil pass keeps the affected images' radiance anyway (kKeptRadianceBudgetBytes).
inline constexpr std::size_t kReadAheadBudgetBytes = std::size_t{128} << 20;

/// How many images, from the first, can be read ahead within kReadAheadBudgetBytes.
std::size_t ImagesToReadAhead(const SegmentManifest& manifest, const CameraTable& cameras);

/// Reads images [0, count) on the arena's threads, each on its own: the same radiance and rays
/// as ProcessImage's own read, whatever the threads. Run beside the geometry load, which does not
/// keep both cores busy (its tree build and BVH commit are serial).
std::vector<ImageReadAhead> ReadImagesAhead(const SegmentManifest& manifest, const CameraTable& cameras,
                                            std::size_t count);

/// `earlier`: this image's geometry_pass from a first pass (nullptr: cast). `ahead`: the image
/// read already (ReadImagesAhead; taken from), or nullptr to read it here.
ImageResult ProcessImage(std::size_t index, const SegmentManifest& manifest,
                         const CameraTable& cameras, const ImageStageSettings& settings,
                         const ImageMask* earlier = nullptr, ImageReadAhead* ahead = nullptr);

struct VeilResult {
  VeilReport veil;
  std::optional<DomeAccumulator> corrected;  ///< its sky samples, shifted when applied
  std::string warning;
};

/// The veil offset of an affected image from its blue-sky samples against `model`, and its sky
/// samples shifted by it (unshifted when too few blue-sky samples). ProcessingError when the
/// image, read in phase one, cannot be read again.
VeilResult CorrectImageVeil(std::size_t index, const SegmentManifest& manifest,
                            const CameraTable& cameras, const ImageStageSettings& settings,
                            const ImageResult& phase_one, const SkyModelRgb& model);

}  // namespace skydome::fusion_internal
