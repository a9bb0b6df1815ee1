// The per-image work of a run (image_stage.hpp).
#include "image_stage.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <span>
#include <utility>

#include <tbb/parallel_for.h>

#include "skydome/core/error.hpp"
#include "skydome/core/image_downsample.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/segment_images.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/core/vertical_smear.hpp"
#include "skydome/fusion/image_sky_samples.hpp"
#include "skydome/fusion/sky_edge_weights.hpp"
#include "skydome/segmentation/horizon.hpp"
#include "skydome/segmentation/mask_labels.hpp"
#include "skydome/sky/veil_correction.hpp"
#include "same_file_bytes.hpp"

namespace skydome::fusion_internal {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct ImageWorld {
  LinearImage radiance;
  StoredType stored_type = StoredType::kUint16;
  std::vector<Eigen::Vector3f> rays_world;
};

const CameraData& CameraOf(const CameraTable& cameras, const ImageEntry& image) {
  return *cameras.at(image.camera);
}

// The processed radiance: throws InputError when the file cannot be read. `stored` is the
// manifest's camera, whose size the file has.
LinearImage ReadRadiance(const ImageEntry& image, const CameraSpec& stored, const CameraData& cam) {
  return ReadRelativeRadiance(image, stored, cam.flat_field.get(), cam.downsample);
}

// The pixels' rays in the world for the image's pose; NaN where the lens gives none.
std::vector<Eigen::Vector3f> WorldRays(const ImageEntry& image, const CameraData& cam) {
  const Eigen::Matrix3f R = image.pose.R_world_from_camera.toRotationMatrix().cast<float>();
  const CameraRays& camera_rays = *cam.rays;
  std::vector<Eigen::Vector3f> rays(camera_rays.rays_camera.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    rays[i] = camera_rays.valid[i] ? Eigen::Vector3f(R * camera_rays.rays_camera[i].cast<float>())
                           : Eigen::Vector3f::Constant(std::nanf(""));
  }
  return rays;
}

// Throws InputError (the image is then skipped) when the file cannot be read.
ImageWorld ReadImageWorld(const ImageEntry& image, const CameraSpec& stored, const CameraData& cam,
                          ImageReadAhead* ahead) {
  ImageWorld w;
  if (ahead == nullptr) {
    w.stored_type = ReadImageInfo(image.path).stored_type;
    w.radiance = ReadRadiance(image, stored, cam);
  } else if (ahead->radiance) {
    w.stored_type = ahead->stored_type;
    w.radiance = std::move(*ahead->radiance);
    ahead->radiance.reset();
  } else {
    throw InputError(ahead->error);
  }
  w.rays_world = WorldRays(image, cam);
  return w;
}

ImageSampling SamplingOf(std::size_t index, const ImageReport& report,
                         const ImageStageSettings& settings, const CameraSpec& spec) {
  ImageSampling s;
  s.source_id = static_cast<std::uint32_t>(index);
  s.stride_px = settings.stride_px;
  s.sun_dir_enu = report.sun_direction_enu;
  s.per_direction_reliability = spec.intrinsics.model == CameraModel::kEquirectangular;
  s.image_reliable = report.reliable;
  return s;
}

// The dome weights' factors by the distance to the edge of the image's sky; empty (all 1) when
// the ramp is off.
std::vector<float> EdgeFactors(std::span<const std::uint8_t> labels, int w, int h, int ramp_px) {
  if (ramp_px == 0) return {};
  return SkyEdgeWeights(labels, w, h, ramp_px);
}

// The clipped open-sky pixels as samples of their stored radiance: a lower bound per channel.
std::vector<SkySample> ClippedSkySamples(const LinearImage& radiance, std::span<const std::uint32_t> pixels,
                                         std::span<const Eigen::Vector3f> rays_world,
                                         std::span<const float> solid_angle_sr) {
  std::vector<SkySample> samples;
  samples.reserve(pixels.size());
  for (std::uint32_t i : pixels) {
    if (!rays_world[i].allFinite() || !(solid_angle_sr[i] > 0.0f)) continue;
    SkySample s;
    s.dir_enu = rays_world[i].cast<double>();
    s.rgb = Eigen::Vector3f(radiance.rgb[3 * i], radiance.rgb[3 * i + 1], radiance.rgb[3 * i + 2]);
    if (!s.rgb.allFinite()) continue;
    s.weight = solid_angle_sr[i];
    samples.push_back(s);
  }
  return samples;
}

void CountLabels(const SkyMask& mask, const LinearImage& radiance, ImageReport& r) {
  r.blue_sky_pixels = static_cast<long long>(mask.label_counts[static_cast<int>(MaskLabel::kBlueSky)]);
  r.cloud_pixels = static_cast<long long>(mask.label_counts[static_cast<int>(MaskLabel::kCloud)]);
  r.sky_pixels = r.blue_sky_pixels + r.cloud_pixels;
  r.sky_not_measured_pixels =
      static_cast<long long>(mask.label_counts[static_cast<int>(MaskLabel::kSkyNotMeasured)]);
  r.below_horizon_pixels =
      static_cast<long long>(mask.reason_counts[static_cast<int>(MaskReason::kBelowHorizon)]);
  long long over = 0;
  for (std::uint8_t s : radiance.saturated) over += s != 0;
  r.overexposed_pixels = over;
}

// The sun at the image's own time, its angle to the optical axis, and the reliability rule
// (paper section 3.3: reliable images do not have the sun in the hemisphere in front).
void SunFacts(const SegmentManifest& manifest, const ImageEntry& image, const CameraSpec& spec,
              ImageReport& r) {
  const SolarPosition sun = ComputeSolarPosition(image.time, manifest.origin);
  r.time_utc = image.time.ToIso8601();
  r.sun_direction_enu = SunDirectionEnu(sun);
  const Eigen::Vector3d axis = image.pose.WorldFromCameraDirection(Eigen::Vector3d::UnitZ());
  const double cos_angle = std::clamp(axis.normalized().dot(r.sun_direction_enu), -1.0, 1.0);
  r.sun_angle_to_axis_deg = std::acos(cos_angle) * kRadToDeg;
  if (spec.intrinsics.model == CameraModel::kEquirectangular) {
    r.reliable = false;  // per direction; the whole image sees the sun
    r.affected = true;
  } else {
    r.reliable = r.sun_angle_to_axis_deg > 90.0;
    r.affected = !r.reliable;
  }
}

// The colour tests' radii are the paper's, in pixels of the stored image: at 1/F of its size
// they cover the same angles at 1/F of the pixels (at least one where they were on).
MaskSettings MaskSettingsAt(const MaskSettings& stored_size, int downsample) {
  MaskSettings s = stored_size;
  if (downsample == 1) return s;
  const auto scaled = [downsample](int radius_px) {
    return radius_px > 0 ? std::max(1, static_cast<int>(std::lround(static_cast<double>(radius_px) / downsample))) : 0;
  };
  s.colour.bloom_radius_px = scaled(s.colour.bloom_radius_px);
  s.colour.morphology.opening_radius_px = scaled(s.colour.morphology.opening_radius_px);
  s.colour.morphology.closing_radius_px = scaled(s.colour.morphology.closing_radius_px);
  return s;
}

// The geometry part of `mask` (its labels moved out), for a second pass.
ImageMask GeometryPart(ImageMask& mask) {
  ImageMask kept;
  CopyCastFacts(mask, kept);
  kept.geometry = std::move(mask.geometry);
  return kept;
}

}  // namespace

namespace {

bool SameIntrinsics(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  return a.model == b.model && a.width_px == b.width_px && a.height_px == b.height_px &&
         a.fx_px == b.fx_px && a.fy_px == b.fy_px && a.cx_px == b.cx_px && a.cy_px == b.cy_px &&
         a.distortion == b.distortion;
}

// The rays and solid angles depend on the intrinsics alone: a rig's cameras share them.
std::shared_ptr<const CameraRays> ComputeRays(const CameraData& data) {
  auto rays = std::make_shared<CameraRays>();
  data.camera.UnprojectImage(rays->rays_camera, rays->valid);
  std::vector<Eigen::Vector3f> rays_float(rays->rays_camera.size());
  for (std::size_t i = 0; i < rays_float.size(); ++i) rays_float[i] = rays->rays_camera[i].cast<float>();
  rays->solid_angle_sr = PixelSolidAnglesSr(rays_float, data.spec.intrinsics.width_px,
                                            data.spec.intrinsics.height_px, rays->valid);
  return rays;
}

std::shared_ptr<const FlatField> LoadCameraFlatField(const std::string& where, const CameraSpec& stored, int factor) {
  FlatField flat = LoadFlatField(stored.flat_field);
  if (flat.width_px != stored.intrinsics.width_px || flat.height_px != stored.intrinsics.height_px) {
    throw InputError(where + ".flat_field: " + stored.flat_field.string() + " is " +
                     std::to_string(flat.width_px) + " x " + std::to_string(flat.height_px) +
                     " but the camera is " + std::to_string(stored.intrinsics.width_px) + " x " +
                     std::to_string(stored.intrinsics.height_px));
  }
  if (factor == 1) return std::make_shared<const FlatField>(std::move(flat));
  return std::make_shared<const FlatField>(DownsampleBlocks(flat, factor));
}

// Runs work(k) for k in [0, n) on the arena's threads; the first failing k's exception (in k
// order, as a serial loop would throw it) is rethrown, whatever the thread count.
template <class Work>
void ForEachInOrderOfErrors(std::size_t n, std::vector<std::exception_ptr>& errors, const Work& work) {
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t k) {
    if (errors[k]) return;
    try {
      work(k);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  });
}

}  // namespace

// The cameras in parallel (the flat-fields' decoding was most of a small segment's serial
// start), each camera's steps in the serial order, and the error of the first camera in the
// manifest's order that has one: the table and the error are those of a serial loop.
CameraTable PrepareCameras(const SegmentManifest& manifest, const std::map<std::string, int>& downsample,
                           bool share_same_flat_bytes) {
  std::vector<std::pair<const std::string*, const CameraSpec*>> stored;
  for (const auto& [name, spec] : manifest.cameras) stored.emplace_back(&name, &spec);
  const std::size_t n = stored.size();
  std::vector<std::unique_ptr<CameraData>> data(n);
  std::vector<int> factors(n, 1);
  std::vector<std::exception_ptr> errors(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::string where = "cameras." + *stored[k].first;
    const auto given = downsample.find(*stored[k].first);
    factors[k] = given == downsample.end() ? 1 : given->second;
    try {
      CameraSpec spec = *stored[k].second;
      spec.intrinsics = DownsampledIntrinsics(stored[k].second->intrinsics, factors[k], where);
      Camera camera = Camera::Create(spec.intrinsics, where);
      data[k] = std::make_unique<CameraData>(std::move(spec), std::move(camera));
      data[k]->downsample = factors[k];
    } catch (...) {
      errors[k] = std::current_exception();
    }
  }
  // Each camera takes the rays of the first with the same processed intrinsics.
  std::vector<std::size_t> source(n);
  std::vector<std::size_t> firsts;
  for (std::size_t k = 0; k < n; ++k) {
    source[k] = k;
    if (errors[k]) continue;
    for (std::size_t f : firsts) {
      if (SameIntrinsics(data[f]->spec.intrinsics, data[k]->spec.intrinsics)) {
        source[k] = f;
        break;
      }
    }
    if (source[k] == k) firsts.push_back(k);
  }
  // And the flat-field of the first camera that names the same file at the same size and
  // factor; else, with share_same_flat_bytes, a copy of the first decoded one of a file of the
  // same bytes (the same decode), under its own name (a failing first camera's error is thrown
  // before any later one's matters).
  std::vector<std::size_t> flat_source(n), same_name(n);
  const auto compatible = [&](std::size_t f, std::size_t k) {
    const CameraSpec &a = *stored[k].second, &b = *stored[f].second;
    return !b.flat_field.empty() && factors[f] == factors[k] && b.intrinsics.width_px == a.intrinsics.width_px &&
           b.intrinsics.height_px == a.intrinsics.height_px;
  };
  for (std::size_t k = 0; k < n; ++k) {
    flat_source[k] = same_name[k] = k;
    const std::filesystem::path& file = stored[k].second->flat_field;
    if (file.empty()) continue;
    for (std::size_t f = 0; f < k; ++f) {
      if (compatible(f, k) && stored[f].second->flat_field == file) {
        same_name[k] = f;
        flat_source[k] = flat_source[f];
        break;
      }
    }
    for (std::size_t f = 0; f < k && share_same_flat_bytes && same_name[k] == k; ++f) {
      if (flat_source[f] == f && compatible(f, k) && SameFileBytes(stored[f].second->flat_field, file)) {
        flat_source[k] = f;
        break;
      }
    }
  }
  ForEachInOrderOfErrors(n, errors, [&](std::size_t k) {
    if (source[k] == k) data[k]->rays = ComputeRays(*data[k]);
    const CameraSpec& spec = *stored[k].second;
    if (!spec.flat_field.empty() && flat_source[k] == k) {
      data[k]->flat_field = LoadCameraFlatField("cameras." + *stored[k].first, spec, factors[k]);
    }
  });
  for (std::size_t k = 0; k < n; ++k) {
    if (errors[k]) std::rethrow_exception(errors[k]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (source[k] != k) data[k]->rays = data[source[k]]->rays;
    if (same_name[k] != k) {  // in camera order: the twin's is set already
      data[k]->flat_field = data[same_name[k]]->flat_field;
    } else if (flat_source[k] != k) {  // a file of the same bytes: the values, its own name (messages)
      auto own = std::make_shared<FlatField>(*data[flat_source[k]]->flat_field);
      own->source = stored[k].second->flat_field;
      data[k]->flat_field = std::move(own);
    }
  }
  CameraTable table;
  for (std::size_t k = 0; k < n; ++k) table.emplace(*stored[k].first, std::move(data[k]));
  return table;
}

std::size_t ImagesToReadAhead(const SegmentManifest& manifest, const CameraTable& cameras) {
  constexpr std::size_t kBytesPerPixel = 3 * sizeof(float) + sizeof(std::uint8_t);
  std::size_t bytes = 0, count = 0;
  for (const ImageEntry& image : manifest.images) {
    const CameraIntrinsics& in = CameraOf(cameras, image).spec.intrinsics;
    bytes += static_cast<std::size_t>(in.width_px) * static_cast<std::size_t>(in.height_px) * kBytesPerPixel;
    if (bytes > kReadAheadBudgetBytes) break;
    ++count;
  }
  return count;
}

std::vector<ImageReadAhead> ReadImagesAhead(const SegmentManifest& manifest, const CameraTable& cameras,
                                            std::size_t count) {
  std::vector<ImageReadAhead> ahead(std::min(count, manifest.images.size()));
  tbb::parallel_for(std::size_t{0}, ahead.size(), [&](std::size_t i) {
    const ImageEntry& image = manifest.images[i];
    try {  // the order of ReadImageWorld's own read: the stored type first
      ahead[i].stored_type = ReadImageInfo(image.path).stored_type;
      ahead[i].radiance = ReadRadiance(image, manifest.cameras.at(image.camera), CameraOf(cameras, image));
    } catch (const InputError& e) {
      ahead[i].error = e.what();
    }
  });
  return ahead;
}

// The vertical smear measured on the image's measured sky (blue sky and cloud) and, where
// significant, taken out of its radiance before any sample is taken (docs/images.md).
void TakeOutSmear(LinearImage& radiance, const FlatField* flat, std::span<const std::uint8_t> labels,
                  double min_significance, SmearReport& report) {
  std::vector<std::uint8_t> sky(labels.size());
  for (std::size_t p = 0; p < labels.size(); ++p) {
    sky[p] = labels[p] == static_cast<std::uint8_t>(MaskLabel::kBlueSky) ||
             labels[p] == static_cast<std::uint8_t>(MaskLabel::kCloud);
  }
  VerticalSmearOptions options;
  options.min_significance = min_significance;
  const VerticalSmearEstimate smear = EstimateVerticalSmear(radiance, flat, sky, options);
  report.estimated = smear.column_pairs > 0;
  report.per_column_sum = smear.per_column_sum;
  report.standard_error = smear.standard_error;
  report.column_pairs = smear.column_pairs;
  report.applied = smear.significant;
  if (report.applied) report.clamped_values = RemoveVerticalSmear(radiance, flat, smear.per_column_sum);
}

ImageResult ProcessImage(std::size_t index, const SegmentManifest& manifest,
                         const CameraTable& cameras, const ImageStageSettings& settings,
                         const ImageMask* earlier, ImageReadAhead* ahead) {
  const ImageEntry& image = manifest.images[index];
  const CameraSpec& stored = manifest.cameras.at(image.camera);
  const CameraData& cam = CameraOf(cameras, image);
  const CameraSpec& spec = cam.spec;
  ImageResult result;
  ImageReport& r = result.report;
  r.file = image.file;
  r.camera = image.camera;
  r.width_px = stored.intrinsics.width_px;
  r.height_px = stored.intrinsics.height_px;
  SunFacts(manifest, image, spec, r);

  ImageWorld world;
  try {
    world = ReadImageWorld(image, stored, cam, ahead);
  } catch (const InputError& e) {
    r.warnings.push_back(std::string("skipped: cannot be read: ") + e.what());
    return result;
  }
  r.processed = true;
  const std::vector<float> elevation = ElevationsDeg(world.rays_world, cam.rays->valid);
  ImageContext context;
  context.index = index;
  context.image = &image;
  context.camera = &spec;
  context.radiance = &world.radiance;
  context.stored_type = world.stored_type;
  context.flat_field = cam.flat_field.get();
  context.rays_world = world.rays_world;
  context.ray_valid = cam.rays->valid;
  context.rays_camera = cam.rays->rays_camera;
  context.elevation_deg = elevation;
  context.earlier = earlier;
  context.sun_direction_enu = r.sun_direction_enu;
  ImageMask mask = ComputeImageMask(context, MaskSettingsAt(settings.mask, cam.downsample));
  if (settings.keep_geometry && mask.used == MaskSource::kFused) result.geometry_pass = GeometryPart(mask);
  // The fused -> colour fallback is the whole run's, said once in the report's warnings.
  if (mask.used == settings.mask.source) {
    for (std::string& w : mask.warnings) r.warnings.push_back(std::move(w));
  }
  if (settings.smear_correction) TakeOutSmear(world.radiance, cam.flat_field.get(), mask.mask.labels, settings.smear_min_significance, r.smear);
  r.geometry_rays = static_cast<long long>(mask.geometry_rays);
  r.geometry_cast_s = mask.geometry_cast_seconds;
  r.geometry_rays_skipped_below_horizon = static_cast<long long>(mask.rays_skipped_below_horizon);
  r.geometry_rays_skipped_no_sky_in_view = static_cast<long long>(mask.rays_skipped_no_sky_in_view);
  r.geometry_rays_copied_coarse_to_fine = static_cast<long long>(mask.rays_copied_coarse_to_fine);
  r.geometry_rays_edge = static_cast<long long>(mask.rays_edge);
  r.no_sky_in_view = mask.no_sky_in_view;
  CountLabels(mask.mask, world.radiance, r);
  result.lit_pixels = static_cast<long long>(mask.mask.lit_pixels);
  result.blue_light_pixels = static_cast<long long>(mask.mask.blue_light_pixels);
  // Reasons are exclusive and tested in order: overexposed means above the horizon.
  result.overexposed_above_horizon = static_cast<long long>(
      mask.mask.reason_counts[static_cast<int>(MaskReason::kOverexposed)]);
  result.labels = std::move(mask.mask.labels);
  result.labels_downsample = cam.downsample;
  result.open_sky_pixels = static_cast<long long>(mask.open_sky_pixels);
  result.clipped_open_sky_pixels = static_cast<long long>(mask.clipped_open_sky_px.size());
  result.clipped_sky = SubsampleEvenlyOverDome(
      ClippedSkySamples(world.radiance, mask.clipped_open_sky_px, world.rays_world, cam.rays->solid_angle_sr),
      settings.subsampling);

  const ImageSampling sampling = SamplingOf(index, r, settings, spec);
  const std::vector<float> edge = EdgeFactors(result.labels, world.radiance.width_px,
                                              world.radiance.height_px, settings.sky_edge_ramp_px);
  const std::vector<SkySample> samples =
      ImageSkySamples(world.radiance, result.labels, world.rays_world, cam.rays->solid_angle_sr, sampling);
  r.samples = static_cast<long long>(samples.size());
  result.raw.emplace(settings.grid);
  if (edge.empty()) {
    result.raw->Add(samples);
  } else {  // the ramp weighs the dome's samples only: the fit takes every sky pixel at full weight
    ImageSampling dome_sampling = sampling;
    dome_sampling.weight_scale = edge;
    result.raw->Add(ImageSkySamples(world.radiance, result.labels, world.rays_world,
                                    cam.rays->solid_angle_sr, dome_sampling));
  }

  ImageSampling blue_sampling = sampling;
  blue_sampling.only_label = static_cast<std::uint8_t>(MaskLabel::kBlueSky);
  // Reliable and affected directions apart, so that neither crowds the other out of a dome cell:
  // the fit takes the reliable ones, the model selection scores the veil on the affected ones.
  std::vector<SkySample> blue = ImageSkySamples(world.radiance, result.labels, world.rays_world,
                                                cam.rays->solid_angle_sr, blue_sampling);
  result.blue_fit = SubsampleKeepingReliabilityApart(blue, settings.subsampling);
  result.sky_fit = SubsampleEvenlyOverDome(samples, settings.subsampling);
  if (settings.keep_affected_radiance && r.affected) result.radiance = std::move(world.radiance);
  return result;
}

std::size_t ProcessedRadianceBytes(const SegmentManifest& manifest, const CameraTable& cameras) {
  std::size_t bytes = 0;
  for (const ImageEntry& image : manifest.images) {
    const CameraIntrinsics& in = CameraOf(cameras, image).spec.intrinsics;
    bytes += static_cast<std::size_t>(in.width_px) * static_cast<std::size_t>(in.height_px) *
             (3 * sizeof(float) + sizeof(std::uint8_t));
  }
  return bytes;
}

std::size_t ImageAccumulatorsBytes(std::size_t images, const DomeGrid& grid) {
  const std::size_t upper_rows = static_cast<std::size_t>((grid.height_px - 1) / 2 + 1);
  return images * upper_rows * static_cast<std::size_t>(grid.width_px) * 4 * sizeof(double);
}

VeilResult CorrectImageVeil(std::size_t index, const SegmentManifest& manifest,
                            const CameraTable& cameras, const ImageStageSettings& settings,
                            const ImageResult& phase_one, const SkyModelRgb& model) {
  const ImageEntry& image = manifest.images[index];
  const CameraData& cam = CameraOf(cameras, image);
  const CameraSpec& spec = cam.spec;
  VeilResult result;
  std::optional<LinearImage> read_again;
  if (!phase_one.radiance) {
    try {
      read_again = ReadRadiance(image, manifest.cameras.at(image.camera), cam);
      if (phase_one.report.smear.applied) {  // as the first pass took it out
        RemoveVerticalSmear(*read_again, cam.flat_field.get(), phase_one.report.smear.per_column_sum);
      }
    } catch (const InputError& e) {
      throw ProcessingError(image.file + ": read in the first pass, not in the veil pass (was it "
                            "changed during the run?): " + e.what());
    }
  }
  const LinearImage& radiance = phase_one.radiance ? *phase_one.radiance : *read_again;
  const std::vector<Eigen::Vector3f> rays_world = WorldRays(image, cam);
  ImageSampling sampling = SamplingOf(index, phase_one.report, settings, spec);
  const std::vector<float> edge = EdgeFactors(phase_one.labels, radiance.width_px, radiance.height_px,
                                              settings.sky_edge_ramp_px);
  sampling.only_label = static_cast<std::uint8_t>(MaskLabel::kBlueSky);
  const std::vector<SkySample> blue = ImageSkySamples(radiance, phase_one.labels,
                                                      rays_world, cam.rays->solid_angle_sr, sampling);
  const VeilCorrectionResult veil = CorrectVeil(blue, model, {sampling.source_id});
  const int n = veil.offsets.empty() ? 0 : veil.offsets.front().sample_count;
  result.veil.sample_count = n;
  if (n >= settings.min_veil_samples) {
    const VeilOffset& offset = veil.offsets.front();
    result.veil.applied = true;
    // A channel whose blue sky is darker than the model is left as measured (PhysicalVeil).
    result.veil.offset = PhysicalVeil(offset.offset, &result.veil.negative_channels);
    result.veil.standard_error = offset.standard_error;
    sampling.shift = -result.veil.offset.cast<float>();
  } else {
    result.veil.note = "not applied: " + std::to_string(n) +
                       " blue-sky samples above the horizon in this image (need " +
                       std::to_string(settings.min_veil_samples) + ")";
  }
  sampling.only_label = 0;
  sampling.weight_scale = edge;  // the dome's samples; the veil above was estimated at full weight
  const std::vector<SkySample> shifted = ImageSkySamples(radiance, phase_one.labels, rays_world,
                                                         cam.rays->solid_angle_sr, sampling, &result.veil.clamped_values);
  if (result.veil.applied && result.veil.clamped_values > 0) {
    result.warning = "veil correction: " + std::to_string(result.veil.clamped_values) + " of " +
                     std::to_string(3 * shifted.size()) +
                     " corrected sample values fell below zero and were read as zero (the offset is above the "
                     "image's darkest sky)";
  }
  result.corrected.emplace(settings.grid);
  result.corrected->Add(shifted);
  return result;
}

}  // namespace skydome::fusion_internal
