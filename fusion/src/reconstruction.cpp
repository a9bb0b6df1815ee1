// The stages of a run (docs/pipeline.md): sun, images, fit, veil, aggregate.
#include "skydome/fusion/reconstruction.hpp"

#include <map>
#include <optional>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "image_stage.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/image_downsample.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/fusion/mask_rays_reach.hpp"
#include "skydome/fusion/sky_model_choice.hpp"
#include "skydome/segmentation/sky_regime.hpp"
#include "skydome/sky/clipped_sky.hpp"
#include "skydome/sky/dome_aggregation.hpp"
#include "skydome/sky/dome_seams.hpp"
#include "skydome/sky/dome_subsampling.hpp"
#include "skydome/sky/veil_refit.hpp"

#ifndef SKYDOME_VERSION
#define SKYDOME_VERSION "unknown"
#endif

namespace skydome {
namespace {

using fusion_internal::CameraTable;
using fusion_internal::ImageResult;
using fusion_internal::ImageStageSettings;
using fusion_internal::VeilResult;

class Stage {
 public:
  Stage(std::string name, ReconstructionReport& report, const ProgressCallback& progress)
      : name_(std::move(name)), report_(report), progress_(progress),
        start_(std::chrono::steady_clock::now()) {}
  /// Records the time and prints "[name] what (N ms)".
  void Done(const std::string& what) {
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    report_.timings.push_back({name_, ms});
    if (progress_) {
      std::ostringstream line;
      line << "[" << name_ << "] " << what << " (" << static_cast<long long>(std::llround(ms))
           << " ms)";
      progress_(line.str());
    }
  }

 private:
  std::string name_;
  ReconstructionReport& report_;
  const ProgressCallback& progress_;
  std::chrono::steady_clock::time_point start_;
};

std::string Fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

void StartReport(const SegmentManifest& m, const ReconstructOptions& o, int threads,
                 ReconstructionReport& r) {
  r.version = SKYDOME_VERSION;
  r.segment = m.name;
  r.preset = ToString(o.preset);
  r.threads = threads;
  const MaskSource requested = ResolvedMaskSource(o, !m.geometry.empty());
  r.masks_requested = ToString(requested);
  r.masks_used = ToString(MaskSource::kColour);
  r.dome_width_px = 2 * o.dome_height_px;
  r.dome_height_px = o.dome_height_px;
  r.pixel_stride_px = o.pixel_stride_px;
  r.knobs = {o.dome_height_px,  o.pixel_stride_px, o.fit_max_per_cell,   o.fit_all_starts,
             o.rays_per_pixel,  o.coarse_step_px,  o.cast_below_horizon, o.cast_skyless_images,
             o.coarse_miss_rules, o.lidar_voxel_m,     ImageDownsampleText(o.image_downsample), {}};
  r.knobs.discs_out_of_reach = o.discs_out_of_reach;
  r.knobs.edge_rays = o.edge_rays;
  r.knobs.unknown_growth = o.unknown_growth;
  r.knobs.unknown_growth_bloom = o.unknown_growth_bloom;
  r.knobs.unknown_growth_dim = o.unknown_growth_dim;
  r.knobs.unknown_growth_dim_max_spread = o.unknown_growth_dim_max_spread;
  r.knobs.fit_sparse_samples = o.fit_sparse_samples;
  r.knobs.city_dark_max_spread = o.city_dark_max_spread;
  r.knobs.margin_colour_sky = o.margin_colour_sky;
  r.knobs.margin_colour_sky_city = o.margin_colour_sky_city;
  r.knobs.growth_city = o.growth_city;
  r.knobs.colour_sky_segment_share = o.colour_sky_segment_share;
  r.knobs.colour_sky_max_spread = o.colour_sky_max_spread;
  r.knobs.few_reliable_stand_in = o.stand_in_few_reliable;
  r.knobs.thin_blue_stand_in = o.stand_in_thin_reliable_blue;
  r.knobs.thin_blue_min_cells = o.thin_blue_min_cells;
  r.knobs.thin_blue_keep_reliable = o.thin_blue_keep_reliable;
  r.knobs.thin_blue_min_blue_share = o.thin_blue_min_blue_share;
  r.knobs.pale_cloud = o.pale_cloud;
  r.knobs.pale_cloud_depth_px = o.pale_cloud_depth_px;
  r.knobs.pale_cloud_max_warmth = o.pale_cloud_max_warmth;
  r.knobs.growth_pale = o.growth_pale;
  r.knobs.growth_pale_band = o.growth_pale_band;
  r.knobs.dark_blue_with_lidar = o.dark_blue_with_lidar;
  r.knobs.sky_ring = o.sky_ring;
  r.knobs.sky_ring_margin = o.sky_ring_margin;
  r.knobs.sky_ring_measured = o.sky_ring_measured;
  r.knobs.sky_ring_max_step = o.sky_ring_max_step;
  r.knobs.thin_dark_lines = o.thin_dark_lines;
  r.knobs.thin_dark_min_contrast = o.thin_dark_min_contrast;
  r.knobs.margin_growth = o.margin_growth;
  r.knobs.margin_growth_bloom = o.margin_growth_bloom;
  r.knobs.sky_speckles = o.sky_speckles;
  r.knobs.sky_speckles_max_px = o.sky_speckles_max_px;
  r.knobs.solid_edge_growth = o.solid_edge_growth;
  r.knobs.solid_edge_max_depth_px = o.solid_edge_max_depth_px;
  r.knobs.city_bloom_needs_source = o.city_bloom_needs_source;
  r.knobs.unobserved_with_city = o.unobserved_with_city;
  r.knobs.unobserved_city_allowance_m = o.unobserved_city_allowance_m;
  r.knobs.unscanned_city_band = o.unscanned_city_band;
  r.knobs.unscanned_city_band_m = o.unscanned_city_band_m;
  r.knobs.volume_hulls = o.volume_hulls;
  r.knobs.volume_hull_tolerance_m = o.volume_hull_tolerance_m;
  r.knobs.city_bloom_clipped_sky = o.city_bloom_clipped_sky;
  r.knobs.city_sun_glare_colour_sky = o.city_sun_glare_colour_sky;
  r.knobs.city_sun_disc_must_clip = o.city_sun_disc_must_clip;
  r.knobs.city_dark_blue_sky = o.city_dark_blue_sky;
  r.knobs.selection_folds = o.selection_folds;
  r.knobs.selection_min_heldout = o.selection_min_heldout;
  r.knobs.fit_bags = o.fit_bags;
  r.knobs.fit_bags_start = o.fit_bags_from_fit ? "fit" : "starts";
  r.knobs.veil_refits = o.veil_refits;
  r.knobs.veil_refit_warm = o.veil_refit_warm;
  r.knobs.select_bags = o.select_bags;
  r.knobs.selection_by_cell = o.selection_by_cell;
  r.knobs.min_covered_share = o.min_covered_share;
  r.knobs.fill_scale_to_observed = o.fill_scale_to_observed;
  r.knobs.fill_blend = ToString(o.fill_blend);
  r.knobs.fill_agrees_within = o.fill_agrees_within;
  r.knobs.fill_disagrees_beyond = o.fill_disagrees_beyond;
  r.knobs.sky_edge_ramp_px = o.sky_edge_ramp_px;
  r.knobs.overlap_scale = o.overlap_scale;
  r.knobs.uncorrected_images_yield = o.uncorrected_images_yield;
  r.knobs.clear_without_perez = o.clear_without_perez;
  r.knobs.perez_a_box = o.perez_a_box;
  r.knobs.smear_correction = o.smear_correction;
  r.knobs.perez_samples_within_cells_cap = o.perez_samples_within_cells_cap;
  r.knobs.smear_min_significance = o.smear_min_significance;
  for (const std::string& w : m.warnings) r.warnings.push_back("manifest: " + w);
}

// Phase one over all images: `threads` images at a time, each on one thread, in a pipeline that
// starts the next image as soon as one is done (batches waited for their slowest image); the raw
// accumulators are merged in image order, whatever the order the images finish in. At most
// 2 x `threads` images are in flight, the finished ones holding only their results.
struct PhaseOne {
  std::vector<ImageResult> images;
  std::optional<DomeAccumulator> raw_total;
  std::optional<DomeAccumulator> reliable_total;  ///< the images not affected, in image order
  std::optional<DomeSeamAccumulator> raw_seams;       ///< every image's raw accumulation
  std::optional<DomeSeamAccumulator> reliable_seams;  ///< the images not affected
  /// With --overlap-scale: the reliable images' own accumulators, in image order.
  std::vector<DomeAccumulator> reliable_parts;
};

void MergeImage(ImageResult& image, const ImageStageSettings& settings, PhaseOne& out) {
  if (!image.raw) return;
  out.raw_total->Merge(*image.raw);
  out.raw_seams->AddImage(*image.raw);
  if (!image.report.affected) {
    out.reliable_total->Merge(*image.raw);
    out.reliable_seams->AddImage(*image.raw);
    if (settings.keep_image_accumulators) out.reliable_parts.push_back(std::move(*image.raw));
  }
  image.raw.reset();  // phase two reads the image again
}

// Runs work(k) for k in [0, n), up to 2 x `threads` at a time, then merge(k) in k order (a serial
// stage: each merge after the one before, as a loop would). Without `pipeline`, in batches of
// `threads`: each batch's work side by side, then its merges (ReconstructOptions::image_pipeline).
template <class Work, class Merge>
void InOrderPipeline(std::size_t n, int threads, bool pipeline, const Work& work, const Merge& merge) {
  if (!pipeline) {
    const std::size_t batch = static_cast<std::size_t>(std::max(1, threads));
    for (std::size_t begin = 0; begin < n; begin += batch) {
      const std::size_t end = std::min(n, begin + batch);
      tbb::parallel_for(begin, end, [&](std::size_t k) { work(k); });
      for (std::size_t k = begin; k < end; ++k) merge(k);
    }
    return;
  }
  std::size_t next = 0;
  const std::size_t tokens = 2 * static_cast<std::size_t>(std::max(1, threads));
  tbb::parallel_pipeline(
      tokens, tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order,
                                                  [&](tbb::flow_control& control) -> std::size_t {
                                                    if (next == n) control.stop();
                                                    return next++;
                                                  }) &
                  tbb::make_filter<std::size_t, std::size_t>(tbb::filter_mode::parallel,
                                                             [&](std::size_t k) {
                                                               work(k);
                                                               return k;
                                                             }) &
                  tbb::make_filter<std::size_t, void>(tbb::filter_mode::serial_in_order,
                                                      [&](std::size_t k) { merge(k); }));
}

// `earlier`: a first pass whose geometry labels (kept) are fused again instead of cast again.
// `ahead`: images read already (ReadImagesAhead, from the first; taken from).
PhaseOne RunImages(const SegmentManifest& m, const CameraTable& cameras,
                   const ImageStageSettings& settings, int threads, const PhaseOne* earlier = nullptr,
                   std::vector<fusion_internal::ImageReadAhead>* ahead = nullptr) {
  PhaseOne out;
  out.images.resize(m.images.size());
  out.raw_total.emplace(settings.grid);
  out.reliable_total.emplace(settings.grid);
  out.raw_seams.emplace(settings.grid);
  out.reliable_seams.emplace(settings.grid);
  InOrderPipeline(
      m.images.size(), threads, settings.pipeline,
      [&](std::size_t i) {
        const ImageResult* first = earlier != nullptr ? &earlier->images[i] : nullptr;
        fusion_internal::ImageReadAhead* read = ahead != nullptr && i < ahead->size() ? &(*ahead)[i] : nullptr;
        out.images[i] = fusion_internal::ProcessImage(
            i, m, cameras, settings, first != nullptr && first->geometry_pass ? &*first->geometry_pass : nullptr,
            read);
      },
      [&](std::size_t i) { MergeImage(out.images[i], settings, out); });
  return out;
}

// The segment's sky brightness after a first pass (FusionOptions::segment_sky_brightness): the
// median brightest channel of every image's sky samples; NaN with fewer than 100 of them.
double SegmentSkyBrightness(const PhaseOne& first) {
  std::vector<double> brightest;
  for (const ImageResult& image : first.images)
    for (const SkySample& s : image.sky_fit) brightest.push_back(s.rgb.cast<double>().maxCoeff());
  constexpr std::size_t kMinSamples = 100;
  if (brightest.size() < kMinSamples) return std::nan("");
  const auto middle = brightest.begin() + static_cast<std::ptrdiff_t>(brightest.size() / 2);
  std::nth_element(brightest.begin(), middle, brightest.end());
  return *middle > 0.0 ? *middle : std::nan("");
}

void RequireFiniteNonNegative(const Dome& dome, const std::string& name) {
  for (float v : dome.rgb) {
    if (!std::isfinite(v) || v < 0) {
      throw ProcessingError(name + ": a value is not finite or negative (" + std::to_string(v) + ")");
    }
  }
}

constexpr double kCivilTwilightDeg = 6.0;
// The evaluation's sun cap (docs/evaluation.md): the circumsolar sky no camera sees unclipped.
constexpr double kSeamSunExclusionDeg = 3.0;

void Fail(Reconstruction& rec, const std::string& why) {
  rec.report.status = "failed";
  rec.report.failure = why;
}

// The stages in order, sharing what they make. Each method is one stage of docs/pipeline.md.
class Pipeline {
 public:
  Pipeline(const SegmentManifest& manifest, const ReconstructOptions& options, int threads,
           const ProgressCallback& progress, Reconstruction& rec)
      : m_(manifest), o_(options), fit_o_(options), threads_(threads), progress_(progress), rec_(rec),
        report_(rec.report) {
    settings_.mask.source = ResolvedMaskSource(o_, !m_.geometry.empty());
    settings_.stride_px = o_.pixel_stride_px;
    settings_.pipeline = o_.image_pipeline;
    settings_.smear_correction = o_.smear_correction;
    settings_.smear_min_significance = o_.smear_min_significance;
    settings_.grid = DomeGrid::FromHeight(o_.dome_height_px);
    settings_.subsampling.max_per_cell = PerImageMaxPerCell(o_);
    settings_.min_veil_samples = o_.min_veil_samples;
    settings_.sky_edge_ramp_px = o_.sky_edge_ramp_px;
    settings_.keep_image_accumulators = o_.overlap_scale > 0 && AccumulatorsWithinBudget();
    settings_.mask.geometry_labels.rays_per_pixel = o_.rays_per_pixel;
    settings_.mask.geometry_labels.coarse_step_px = o_.coarse_step_px;
    settings_.mask.geometry_labels.coarse_miss_rules = o_.coarse_miss_rules;
    settings_.mask.geometry_labels.edge_rays = o_.edge_rays;
    settings_.mask.geometry_labels.lidar_unobserved_with_city = o_.unobserved_with_city;
    settings_.mask.geometry_labels.lidar_unobserved_city_allowance_m = o_.unobserved_city_allowance_m;
    settings_.mask.geometry_labels.lidar_unscanned_city_band = o_.unscanned_city_band;
    settings_.mask.geometry_labels.lidar_unscanned_city_band_m = o_.unscanned_city_band_m;
    settings_.mask.geometry_labels.lidar_volume_hulls = o_.volume_hulls;
    settings_.mask.geometry_labels.lidar_volume_hull_tolerance_m = o_.volume_hull_tolerance_m;
    settings_.mask.cast_below_horizon = o_.cast_below_horizon;
    settings_.mask.cast_skyless_images = o_.cast_skyless_images;
    settings_.mask.fusion.unknown_growth = o_.unknown_growth;
    settings_.mask.fusion.unknown_growth_bloom = o_.unknown_growth_bloom;
    settings_.mask.fusion.unknown_growth_dim = o_.unknown_growth_dim;
    settings_.mask.fusion.unknown_growth_dim_max_spread = o_.unknown_growth_dim_max_spread;
    settings_.mask.fusion.city_only.dark_max_spread = o_.city_dark_max_spread;
    settings_.mask.fusion.margin_colour_sky_not_measured = o_.margin_colour_sky;
    settings_.mask.fusion.city_only.margin_colour_sky = o_.margin_colour_sky_city;
    settings_.mask.fusion.city_only.unknown_growth = o_.growth_city;
    settings_.mask.fusion.colour_sky_min_segment_share = o_.colour_sky_segment_share;
    settings_.mask.fusion.colour_sky_max_spread = o_.colour_sky_max_spread;
    settings_.mask.fusion.open_sky_pale_ratio_failures = o_.pale_cloud;
    settings_.mask.fusion.open_sky_pale_min_depth_px = o_.pale_cloud_depth_px;
    settings_.mask.fusion.open_sky_pale_max_warmth = o_.pale_cloud_max_warmth;
    settings_.mask.fusion.unknown_growth_pale = o_.growth_pale;
    settings_.mask.fusion.unknown_growth_pale_band = o_.growth_pale_band;
    settings_.mask.fusion.dark_blue_with_lidar = o_.dark_blue_with_lidar;
    settings_.mask.fusion.sky_ring = o_.sky_ring;
    settings_.mask.fusion.sky_ring_margin = o_.sky_ring_margin;
    settings_.mask.fusion.sky_ring_measured = o_.sky_ring_measured;
    settings_.mask.fusion.sky_ring_max_step = o_.sky_ring_max_step;
    settings_.mask.fusion.thin_dark_lines = o_.thin_dark_lines;
    settings_.mask.fusion.thin_dark_min_contrast = o_.thin_dark_min_contrast;
    settings_.mask.fusion.margin_growth = o_.margin_growth;
    settings_.mask.fusion.margin_growth_bloom = o_.margin_growth_bloom;
    settings_.mask.fusion.sky_speckles = o_.sky_speckles;
    settings_.mask.fusion.sky_speckles_max_px = o_.sky_speckles_max_px;
    settings_.mask.fusion.solid_edge_growth = o_.solid_edge_growth;
    settings_.mask.fusion.solid_edge_max_depth_px = o_.solid_edge_max_depth_px;
    settings_.mask.fusion.city_only.bloom_needs_source = o_.city_bloom_needs_source;
    settings_.mask.fusion.city_only.bloom_sky_surround = o_.city_bloom_clipped_sky;
    settings_.mask.fusion.city_only.sun_glare_colour_sky = o_.city_sun_glare_colour_sky;
    settings_.mask.fusion.city_only.sun_disc_must_clip = o_.city_sun_disc_must_clip;
    settings_.mask.fusion.city_only.dark_blue_sky = o_.city_dark_blue_sky;
  }

  /// False at night: the sun more than 6 deg below the horizon (beyond civil twilight) lights no
  /// sky that the images could show, so no dome is made (the report says why).
  bool Sun() {
    Stage stage("sun", report_, progress_);
    const SolarPosition sun = ComputeSolarPosition(m_.time, m_.origin);
    report_.sun.time_utc = rec_.time_utc;
    report_.sun.zenith_deg = sun.zenith_deg;
    report_.sun.azimuth_deg = sun.azimuth_deg;
    report_.sun.direction_enu = SunDirectionEnu(sun);
    stage.Done("SPA: zenith " + Fixed(sun.zenith_deg, 3) + " deg, azimuth " +
               Fixed(sun.azimuth_deg, 3) + " deg at " + rec_.time_utc);
    if (sun.zenith_deg > 90.0 + kCivilTwilightDeg) {
      Fail(rec_, "night: the sun is " + Fixed(sun.zenith_deg - 90.0, 2) + " deg below the horizon at " +
                     rec_.time_utc + " (more than " + Fixed(kCivilTwilightDeg, 0) +
                     " deg: beyond civil twilight), so there is no daylit sky to reconstruct");
      return false;
    }
    return true;
  }

  /// Fused masks: the segment's geometry, once for all images (docs/geometry_masks.md). A
  /// source that cannot be used is exit 2 when --masks fused was asked for, else a warning;
  /// with no usable source the masks are the colour masks.
  void LoadGeometry() {
    if (settings_.mask.source != MaskSource::kFused) return;
    SegmentGeometryOptions go;
    go.sources = o_.geometry;
    go.required = o_.masks.has_value();
    go.build_threads = threads_;
    go.lidar_voxel_m = o_.lidar_voxel_m;
    if (!o_.discs_out_of_reach) go.cast_rays = MaskRaysReach(m_, settings_.mask, ProcessedIntrinsics());
    geometry_.emplace(LoadSegmentGeometry(m_, go));
    for (const std::string& w : geometry_->warnings) report_.warnings.push_back("geometry: " + w);
    if (geometry_->empty()) {
      report_.warnings.push_back("--masks fused: no usable " + ToString(o_.geometry) +
                                 " geometry in the manifest; colour masks used");
      settings_.mask.source = MaskSource::kColour;
      return;
    }
    settings_.mask.geometry = &*geometry_;
    settings_.mask.geometry_labels.threads = 1;  // images already run in parallel
    report_.masks_used = ToString(MaskSource::kFused);
    report_.geometry.sources = ToString(o_.geometry);
    report_.geometry.points = static_cast<long long>(geometry_->points);
    report_.geometry.points_read = static_cast<long long>(geometry_->points_read);
    report_.geometry.points_unreached = static_cast<long long>(geometry_->points_unreached);
    report_.geometry.triangles = static_cast<long long>(geometry_->triangles);
    report_.geometry.load_s = geometry_->load_seconds;
  }

  /// Each camera's intrinsics as the masks process them (at its --image-downsample factor).
  std::map<std::string, CameraIntrinsics> ProcessedIntrinsics() const {
    std::map<std::string, CameraIntrinsics> processed;
    for (const auto& [name, camera] : m_.cameras) {
      processed[name] = DownsampledIntrinsics(camera.intrinsics, ImageDownsampleFor(camera.intrinsics, o_), "cameras." + name);
    }
    return processed;
  }

  /// Each camera's --image-downsample factor, in the report.
  std::map<std::string, int> ImageDownsampleByCamera() {
    std::map<std::string, int> factors;
    for (const auto& [name, camera] : m_.cameras) {
      const int f = ImageDownsampleFor(camera.intrinsics, o_);
      factors[name] = f;
      report_.knobs.image_downsample_by_camera[name] = f;
      if (camera.intrinsics.model == CameraModel::kEquirectangular && o_.image_downsample > 1) {
        report_.warnings.push_back("--image-downsample " + std::to_string(o_.image_downsample) + ": cameras." + name +
                                   " is equirectangular and is processed at its own size");
      }
    }
    return factors;
  }

  /// The cameras (flat-fields, rays), then the first images read ahead, beside the geometry load
  /// (--read-ahead; one after the other without it). Errors are thrown in the serial order: the
  /// cameras', the geometry's, then the reads' (a read's InputError is kept for its image).
  std::vector<fusion_internal::ImageReadAhead> CamerasAndGeometry() {
    const std::map<std::string, int> factors = ImageDownsampleByCamera();
    std::vector<fusion_internal::ImageReadAhead> ahead;
    std::exception_ptr cameras_error, geometry_error, read_error;
    const auto cameras_and_reads = [&] {
      try {
        cameras_ = fusion_internal::PrepareCameras(m_, factors, o_.share_flat_fields);
        settings_.keep_affected_radiance =
            fusion_internal::ProcessedRadianceBytes(m_, cameras_) <= fusion_internal::kKeptRadianceBudgetBytes;
      } catch (...) {
        cameras_error = std::current_exception();
        return;
      }
      if (!o_.read_ahead) return;
      try {
        ahead = fusion_internal::ReadImagesAhead(m_, cameras_, fusion_internal::ImagesToReadAhead(m_, cameras_));
      } catch (...) {
        read_error = std::current_exception();
      }
    };
    const auto geometry = [&] {
      try {
        LoadGeometry();
      } catch (...) {
        geometry_error = std::current_exception();
      }
    };
    if (o_.read_ahead) {
      tbb::parallel_invoke(cameras_and_reads, geometry);
    } else {
      cameras_and_reads();
      if (!cameras_error) geometry();
    }
    for (const std::exception_ptr& e : {cameras_error, geometry_error, read_error}) {
      if (e) std::rethrow_exception(e);
    }
    return ahead;
  }

  /// False when no dome can be made (the report says why).
  bool Images() {
    Stage stage("images", report_, progress_);
    std::vector<fusion_internal::ImageReadAhead> ahead = CamerasAndGeometry();
    settings_.keep_geometry = settings_.mask.source == MaskSource::kFused;
    one_ = RunImages(m_, cameras_, settings_, threads_, nullptr, &ahead);
    ahead.clear();
    settings_.keep_geometry = false;
    choice_.overcast_regime = ChooseColourRegime() == SkyRegime::kOvercast;
    if (choice_.overcast_regime) {
      // The masks again, cloud-accepting; the geometry does not depend on the colour options.
      const PhaseOne first = std::move(one_);
      settings_.mask.fusion.segment_sky_brightness = SegmentSkyBrightness(first);
      one_ = RunImages(m_, cameras_, settings_, threads_, &first);
    }
    for (ImageResult& image : one_.images) image.geometry_pass.reset();
    for (const ImageResult& image : one_.images) {
      const ImageReport& r = image.report;
      report_.geometry.rays += r.geometry_rays;
      report_.geometry.cast_s += r.geometry_cast_s;
      report_.geometry.rays_skipped_below_horizon += r.geometry_rays_skipped_below_horizon;
      report_.geometry.rays_skipped_no_sky_in_view += r.geometry_rays_skipped_no_sky_in_view;
      report_.geometry.rays_copied_coarse_to_fine += r.geometry_rays_copied_coarse_to_fine;
      report_.geometry.rays_edge += r.geometry_rays_edge;
      report_.geometry.images_no_sky_in_view += r.no_sky_in_view;
    }
    choice_.sun_dir_enu = report_.sun.direction_enu;
    int processed = 0;
    for (ImageResult& image : one_.images) {
      ImageReport& r = image.report;
      if (r.processed) {
        ++processed;
        if (!r.affected) r.veil.note = "reliable: not corrected";
        rec_.masks.push_back({r.file, r.width_px, r.height_px,
                              image.labels_downsample == 1
                                  ? image.labels
                                  : UpsampleLabels(image.labels, image.labels_downsample, r.width_px, r.height_px)});
      }
      choice_.sky_pixels += r.sky_pixels;
      choice_.blue_sky_pixels += r.blue_sky_pixels;
      Append(choice_.blue_fit_samples, image.blue_fit);
      Append(choice_.sky_fit_samples, image.sky_fit);
      Append(clipped_sky_, image.clipped_sky);
      open_sky_pixels_ += image.open_sky_pixels;
      clipped_open_sky_pixels_ += image.clipped_open_sky_pixels;
      report_.images.push_back(r);
    }
    stage.Done(std::to_string(processed) + " of " + std::to_string(m_.images.size()) +
               " images read, " + std::to_string(choice_.sky_pixels) + " sky pixels, " +
               std::to_string(choice_.blue_sky_pixels) + " blue sky; colour regime " +
               report_.colour_regime.name);
    if (processed == 0) {
      Fail(rec_, "no image could be read (" + std::to_string(m_.images.size()) +
                     " skipped: see images[].warnings)");
      return false;
    }
    if (choice_.sky_pixels == 0) {
      long long lit = 0, clipped = 0;
      for (const ImageResult& image : one_.images) {
        lit += image.lit_pixels;
        clipped += image.overexposed_above_horizon;
      }
      const long long above = lit + clipped;
      const double share = above > 0 ? double(clipped) / double(above) : 0.0;
      Fail(rec_, "no sky pixel in any image: no dome can be made (" + std::to_string(processed) +
                     " images read, colour regime " + report_.colour_regime.name + "; " +
                     std::to_string(clipped) + " of " + std::to_string(above) +
                     " pixels above the horizon overexposed (" + Fixed(100.0 * share, 1) +
                     " %)" + (share > 0.2 ? ": the sky is likely clipped, the exposure too long for it" : "") +
                     "; see images[] for the counts)");
      return false;
    }
    return true;
  }

  /// The colour masks' regime (docs/colour_masks.md, "Sky regimes"), decided on the first pass's
  /// clear-set masks; with kOvercast the caller runs the images again with the overcast set.
  SkyRegime ChooseColourRegime() {
    const SkyRegimeOptions regimes;
    BlueSkyCount count;
    for (const ImageResult& image : one_.images) {
      if (!image.report.processed) continue;
      count.blue_light_pixels += image.blue_light_pixels;
      count.lit_pixels += image.lit_pixels;
    }
    ColourRegimeReport& r = report_.colour_regime;
    r.blue_share = count.Share();
    r.overcast_below = regimes.overcast_below_blue_share;
    SkyRegime regime = ChooseSkyRegime(count, regimes);
    const std::string share = "blue light (eq. 2, above " +
                              Fixed(100.0 * settings_.mask.colour.blue_light_floor_fraction, 0) +
                              " % of full scale) in " + std::to_string(count.blue_light_pixels) +
                              " of " + std::to_string(count.lit_pixels) +
                              " pixels above the horizon and not overexposed (" +
                              Fixed(100.0 * r.blue_share, 3) + " %)";
    const std::string below = " the switch at " + Fixed(100.0 * r.overcast_below, 3) + " %";
    if (regime == SkyRegime::kOvercast) {
      r.reason = share + ", below" + below + ": overcast regime, eq. 1 with the cloud-accepting set";
    } else {
      r.reason = share + ", at or above" + below + ": clear regime";
    }
    r.name = ToString(regime);
    const SkyColourOptions& sky = ColourOptionsFor(regime, regimes);
    r.c_b = sky.c_b;
    r.c_min_fraction = sky.c_min_fraction;
    r.grey_noise_fraction = sky.grey_noise_fraction;
    settings_.mask.colour.sky = sky;
    return regime;
  }

  /// False when no model can be made from the sky samples (the report says why).
  bool Fit() {
    Stage stage("fit", report_, progress_);
    // Subsampled per image already; again over all images (the same as once over all samples),
    // at the cap the sky's coverage gives (fit_sparse_samples).
    fit_o_ = o_;
    fit_o_.fit_max_per_cell = FitMaxPerCell(o_, CoveredDomeCells(choice_.sky_fit_samples));
    settings_.subsampling.max_per_cell = fit_o_.fit_max_per_cell;
    choice_.blue_fit_samples = SubsampleKeepingReliabilityApart(choice_.blue_fit_samples, settings_.subsampling);
    choice_.sky_fit_samples = SubsampleEvenlyOverDome(choice_.sky_fit_samples, settings_.subsampling);
    try {
      model_ = ChooseSkyModel(choice_, fit_o_);
      if (o_.veil_refits > 0 && FitTakesAffectedSamples()) FitWithVeilOffsets();
    } catch (const ProcessingError& e) {
      stage.Done("failed: " + std::string(e.what()));
      Fail(rec_, e.what());
      return false;
    }
    report_.model = model_.report;
    report_.model.fit_per_cell = fit_o_.fit_max_per_cell;
    if (settings_.mask.source == MaskSource::kFused && !MeetClippedSky()) {
      stage.Done("failed: " + report_.failure);
      return false;
    }
    stage.Done(report_.model.name + ": " + report_.model.reason);
    return true;
  }

  // The fit stood the affected images' samples in (no reliable one, or the reliable blue sky too
  // thin to carry the dome): their veil is in the model unless the two are fitted together.
  bool FitTakesAffectedSamples() const {
    const auto none_reliable = [](const std::vector<SkySample>& v) {
      return !v.empty() && std::none_of(v.begin(), v.end(), [](const SkySample& s) { return s.reliable; });
    };
    return none_reliable(choice_.blue_fit_samples) || none_reliable(choice_.sky_fit_samples) ||
           ThinReliableBlueStandsIn(choice_, fit_o_);
  }

  /// The model and the affected images' veil offsets in turn (skydome/sky/veil_refit.hpp), each
  /// fit the whole model choice on the fit samples less the offsets, or with veil_refit_warm the
  /// chosen Perez sky from its previous parameters (RefitPerezWarm; the full choice where it
  /// cannot).
  void FitWithVeilOffsets() {
    std::vector<std::uint32_t> affected;
    for (std::size_t i = 0; i < one_.images.size(); ++i) {
      const ImageReport& r = one_.images[i].report;
      if (r.processed && r.affected) affected.push_back(static_cast<std::uint32_t>(i));
    }
    VeilRefitOptions options;
    options.rounds = o_.veil_refits;
    options.min_samples = settings_.min_veil_samples;
    ChosenSkyModel last = model_;
    ModelChoiceInputs last_inputs;
    bool last_warm = false;
    const VeilRefitResult refit = RefitWithoutVeil(
        choice_.blue_fit_samples, choice_.sky_fit_samples, affected, model_.radiance, options,
        [&](const std::vector<SkySample>& blue, const std::vector<SkySample>& sky) {
          ModelChoiceInputs in = choice_;
          in.blue_fit_samples = blue;
          in.sky_fit_samples = sky;
          std::optional<ChosenSkyModel> warm;
          if (o_.veil_refit_warm) warm = RefitPerezWarm(last, in, fit_o_, /*check_grid=*/false);
          last_warm = warm.has_value();
          last = warm ? std::move(*warm) : ChooseSkyModel(in, fit_o_);
          last_inputs = std::move(in);
          return last.radiance;
        });
    // The warm rounds' grid check on the last model alone; refused, the full choice decides.
    if (last_warm && !PassesWarmGridCheck(last, fit_o_)) last = ChooseSkyModel(last_inputs, fit_o_);
    model_ = std::move(last);
    model_.report.veil_refits_run = refit.rounds_run;
    for (const auto& [image, offset] : refit.offsets)
      model_.report.veil_refit_offsets[static_cast<int>(image)] = {offset[0], offset[1], offset[2]};
  }

  /// Fused masks: the model against the clipped open sky's lower bounds; raised to meet them when
  /// most of the open sky clipped (skydome/sky/clipped_sky.hpp). False when it cannot be.
  bool MeetClippedSky() {
    const std::vector<SkySample> bounds = SubsampleEvenlyOverDome(clipped_sky_, settings_.subsampling);
    const ClippedSkyOptions options;
    ClippedSkyCheck check;
    try {
      check = CheckAgainstClippedSky(model_.radiance, bounds, open_sky_pixels_, clipped_open_sky_pixels_, options);
    } catch (const ProcessingError& e) {
      Fail(rec_, std::string("the sky clipped: ") + e.what());
      return false;
    }
    ClippedSkyReport& r = report_.model.guards.clipped_sky;
    r.checked = true;
    r.open_sky_pixels = check.open_sky_pixels;
    r.clipped_pixels = check.clipped_pixels;
    r.clipped_share = check.clipped_share;
    r.samples = check.samples;
    r.below_share = check.below_share;
    if (report_.model.scored_on != "all sky") {
      r.note = "not applied: the model stands for the blue sky (scored on blue sky), which bright clouds outshine";
      return true;
    }
    if (!check.lifted) {
      r.note = check.clipped_share < options.min_clipped_share
                   ? "not applied: under " + Fixed(100.0 * options.min_clipped_share, 0) + " % of the open sky clipped"
                   : "not needed: the model meets the clipped values";
      return true;
    }
    r.lift = check.lift;
    r.lifted = true;
    r.note = "raised to meet the clipped values at " + Fixed(100.0 * options.met_share, 0) +
             " % of them: the dome is a lower bound";
    model_.radiance = ScaledSkyModel(model_.radiance, check.lift);
    report_.warnings.push_back(
        "the sky clipped in " + std::to_string(check.clipped_pixels) + " of the " +
        std::to_string(check.open_sky_pixels) + " pixels the geometry sees as open sky (" +
        Fixed(100.0 * check.clipped_share, 1) + " %); the " + report_.model.name +
        " model from the unclipped rest lay below their stored values at " +
        Fixed(100.0 * check.below_share.maxCoeff(), 1) + " % of them and was raised x" + Fixed(check.lift[0], 2) +
        " / " + Fixed(check.lift[1], 2) + " / " + Fixed(check.lift[2], 2) +
        " (R / G / B) to meet them: the dome is a lower bound (a shorter exposure would measure the sky)");
    return true;
  }

  void Veil() {
    Stage stage("veil", report_, progress_);
    std::vector<std::size_t> affected;
    for (std::size_t i = 0; i < one_.images.size(); ++i) {
      if (one_.images[i].report.processed && one_.images[i].report.affected) affected.push_back(i);
    }
    std::vector<VeilResult> veils(affected.size());
    corrected_total_ = std::move(one_.reliable_total);
    corrected_seams_ = std::move(one_.reliable_seams);
    InOrderPipeline(
        affected.size(), threads_, settings_.pipeline,
        [&](std::size_t k) {
          veils[k] = fusion_internal::CorrectImageVeil(affected[k], m_, cameras_, settings_,
                                                       one_.images[affected[k]], model_.radiance);
        },
        [&](std::size_t k) {  // image order, whatever the order they finish in
          corrected_seams_->AddImage(*veils[k].corrected);
          if (o_.uncorrected_images_yield && !veils[k].veil.applied) {
            YieldingImage(std::move(*veils[k].corrected));
          } else {
            corrected_total_->Merge(*veils[k].corrected);
            if (settings_.keep_image_accumulators) corrected_parts_.push_back(std::move(*veils[k].corrected));
          }
          veils[k].corrected.reset();
          one_.images[affected[k]].radiance.reset();
        });
    int applied = 0;
    for (std::size_t k = 0; k < affected.size(); ++k) {
      ImageReport& r = report_.images[affected[k]];
      r.veil = veils[k].veil;
      if (!veils[k].warning.empty()) r.warnings.push_back(veils[k].warning);
      applied += r.veil.applied;
    }
    stage.Done(std::to_string(applied) + " of " + std::to_string(affected.size()) +
               " affected images corrected");
  }

  // An affected image whose veil could not be estimated (no blue sky of its own: all cloud, or
  // under a deck) carries an unknown additive veil: it fills only the dome pixels that no reliable
  // or corrected image sees (uncorrected_images_yield; docs/dome_aggregation.md).
  void YieldingImage(DomeAccumulator image) {
    if (yielding_total_) yielding_total_->Merge(image);
    else yielding_total_.emplace(std::move(image));
  }

  // False, with a warning, when the images' own accumulators for --overlap-scale would take more
  // than their budget: the overlaps are then merged as the plain weighted mean.
  bool AccumulatorsWithinBudget() {
    const std::size_t bytes = fusion_internal::ImageAccumulatorsBytes(m_.images.size(), settings_.grid);
    if (bytes <= fusion_internal::kKeptAccumulatorsBudgetBytes) return true;
    report_.warnings.push_back("--overlap-scale: the " + std::to_string(m_.images.size()) + " images' own dome accumulators would take " +
                               std::to_string(bytes >> 20) + " MB, over the " +
                               std::to_string(fusion_internal::kKeptAccumulatorsBudgetBytes >> 20) +
                               " MB budget; the overlaps are merged as their plain weighted mean");
    return false;
  }

  // The corrected accumulation again from the images' own: the reliable ones raw, the affected
  // ones corrected, in the order of corrected_total_'s merges.
  void MergeNearModel(const ModelOnDome& model_on_dome) {
    std::vector<const DomeAccumulator*> parts;
    for (const DomeAccumulator& a : one_.reliable_parts) parts.push_back(&a);
    for (const DomeAccumulator& a : corrected_parts_) parts.push_back(&a);
    corrected_total_ = DomeAccumulator::MergeNearModel(parts, model_on_dome, o_.overlap_scale);
    one_.reliable_parts.clear();
    corrected_parts_.clear();
  }

  void Aggregate() {
    Stage stage("aggregate", report_, progress_);
    HoleFillingOptions filling;
    filling.blend_width_deg = o_.blend_width_deg;
    filling.min_covered_share = o_.min_covered_share;
    filling.scale_model_to_observed = o_.fill_scale_to_observed;
    filling.blend = o_.fill_blend;
    filling.model_agrees_within = o_.fill_agrees_within;
    filling.model_disagrees_beyond = o_.fill_disagrees_beyond;
    // The model on the grid once for both domes and the model dome (the same values as three
    // evaluations); the uncorrected and corrected domes side by side.
    const ModelOnDome model_on_dome = EvaluateModelOnDome(settings_.grid, model_.radiance);
    if (settings_.keep_image_accumulators) MergeNearModel(model_on_dome);
    if (yielding_total_) corrected_total_->MergeWhereUnseen(*yielding_total_);
    yielding_total_.reset();
    std::vector<AggregatedDome> domes =
        FillHolesFromModel({&*one_.raw_total, &*corrected_total_}, model_on_dome, filling);
    AggregatedDome& uncorrected = domes[0];
    AggregatedDome& corrected = domes[1];
    Dome model_dome = ModelDome(model_on_dome, model_.radiance);
    RequireFiniteNonNegative(corrected.dome, "dome");
    RequireFiniteNonNegative(uncorrected.dome, "dome_uncorrected");
    RequireFiniteNonNegative(model_dome, "dome_model");
    report_.observed_dome_pixels = static_cast<long long>(corrected.observed_pixels);
    report_.filled_dome_pixels = static_cast<long long>(corrected.filled_pixels);
    report_.fill_scale = corrected.fill_scale;
    rec_.coverage = std::move(corrected.coverage);
    ZeroBelowHorizon(settings_.grid, rec_.coverage);
    rec_.dome = std::move(corrected.dome);
    rec_.dome_uncorrected = std::move(uncorrected.dome);
    rec_.dome_model = std::move(model_dome);
    MeasureSeams();
    stage.Done(std::to_string(settings_.grid.width_px) + " x " +
               std::to_string(settings_.grid.height_px) + ": " +
               std::to_string(report_.observed_dome_pixels) + " observed, " +
               std::to_string(report_.filled_dome_pixels) + " filled from the model; seams " +
               SeamText(report_.seams.uncorrected) + " uncorrected, " +
               SeamText(report_.seams.corrected) + " corrected");
  }

 private:
  // The images' disagreement where two or more observe a pixel, before and after the veil
  // correction (docs/dome_aggregation.md, "Seams"), the sun's cap left out as in the evaluation.
  void MeasureSeams() {
    SeamOptions options;
    options.sun_dir_enu = report_.sun.direction_enu;
    options.sun_exclusion_deg = kSeamSunExclusionDeg;
    report_.seams.computed = true;
    report_.seams.sun_exclusion_deg = options.sun_exclusion_deg;
    report_.seams.uncorrected = ToReport(one_.raw_seams->Measure(options));
    report_.seams.corrected = ToReport(corrected_seams_->Measure(options));
  }
  static SeamReport ToReport(const SeamMeasure& m) {
    SeamReport r;
    r.measured = m.pixels > 0;
    r.rms_relative = m.rms_relative;
    r.pixels = static_cast<long long>(m.pixels);
    r.solid_angle_sr = m.solid_angle_sr;
    r.images = m.images;
    return r;
  }
  static std::string SeamText(const SeamReport& s) {
    return s.measured ? Fixed(100.0 * s.rms_relative, 2) + " %" : "-";
  }
  static void Append(std::vector<SkySample>& to, const std::vector<SkySample>& from) {
    to.insert(to.end(), from.begin(), from.end());
  }
  static void ZeroBelowHorizon(const DomeGrid& grid, std::vector<float>& values) {
    for (int y = 0; y < grid.height_px; ++y) {
      if (grid.LatitudeRad(y) >= 0) continue;
      std::fill_n(values.begin() + static_cast<std::ptrdiff_t>(y) * grid.width_px, grid.width_px,
                  0.0f);
    }
  }

  const SegmentManifest& m_;
  const ReconstructOptions& o_;
  ReconstructOptions fit_o_;  ///< o_ with the fit's cap per cell (Fit: FitMaxPerCell)
  const int threads_;
  const ProgressCallback& progress_;
  Reconstruction& rec_;
  ReconstructionReport& report_;
  ImageStageSettings settings_;
  std::optional<SegmentGeometry> geometry_;  ///< fused masks: loaded once, read-only
  CameraTable cameras_;
  PhaseOne one_;
  ModelChoiceInputs choice_;
  ChosenSkyModel model_;
  std::vector<SkySample> clipped_sky_;  ///< fused masks: clipped open sky, lower bounds
  long long open_sky_pixels_ = 0;
  long long clipped_open_sky_pixels_ = 0;
  std::optional<DomeAccumulator> corrected_total_;
  std::vector<DomeAccumulator> corrected_parts_;  ///< with --overlap-scale: the affected images', corrected
  std::optional<DomeAccumulator> yielding_total_;  ///< affected images left uncorrected (YieldingImage)
  std::optional<DomeSeamAccumulator> corrected_seams_;
};

}  // namespace

Reconstruction Reconstruct(const SegmentManifest& manifest, const ReconstructOptions& options,
                           const ProgressCallback& progress) {
  options.Check();
  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  Reconstruction rec;
  StartReport(manifest, options, threads, rec.report);
  rec.time_utc = manifest.time.ToIso8601();
  rec.origin = manifest.origin;
  Pipeline pipeline(manifest, options, threads, progress, rec);
  if (!pipeline.Sun()) return rec;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    if (!pipeline.Images() || !pipeline.Fit()) return;
    pipeline.Veil();
    pipeline.Aggregate();
  });
  return rec;
}

Reconstruction ReconstructSegment(const std::filesystem::path& manifest_json,
                                  const ReconstructOptions& options,
                                  const ProgressCallback& progress) {
  options.Check();
  ReconstructionReport timing;
  Stage manifest_stage("manifest", timing, progress);
  const SegmentManifest manifest = LoadSegmentForRun(manifest_json);
  manifest_stage.Done(manifest.name + ": " + std::to_string(manifest.images.size()) + " images, " +
                      std::to_string(manifest.cameras.size()) + " cameras, " +
                      std::to_string(manifest.geometry.size()) + " geometry sources");
  Reconstruction rec = Reconstruct(manifest, options, progress);
  rec.report.manifest = manifest_json.string();
  rec.report.timings.insert(rec.report.timings.begin(), timing.timings.begin(),
                            timing.timings.end());
  return rec;
}

}  // namespace skydome
