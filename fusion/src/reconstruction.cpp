// The stages of a run (docs/pipeline.md): sun, images, fit, veil, aggregate.
#include "skydome/fusion/reconstruction.hpp"

#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <sstream>

#include "image_stage.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/fusion/sky_model_choice.hpp"
#include "skydome/sky/dome_aggregation.hpp"
#include "skydome/sky/dome_subsampling.hpp"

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
  r.masks_requested = ToString(o.masks);
  r.masks_used = ToString(MaskSource::kColour);
  r.dome_width_px = 2 * o.dome_height_px;
  r.dome_height_px = o.dome_height_px;
  r.pixel_stride_px = o.pixel_stride_px;
  for (const std::string& w : m.warnings) r.warnings.push_back("manifest: " + w);
  if (o.masks == MaskSource::kFused) {
    r.warnings.push_back("--masks fused: geometry masks not available yet; colour masks used");
  }
}

// Phase one over all images, in batches of `threads` images so that memory holds one batch's
// images at a time; the raw accumulators are merged in image order, whatever the batching.
struct PhaseOne {
  std::vector<ImageResult> images;
  std::optional<DomeAccumulator> raw_total;
  std::optional<DomeAccumulator> reliable_total;  ///< the images not affected, in image order
};

PhaseOne RunImages(const SegmentManifest& m, const CameraTable& cameras,
                   const ImageStageSettings& settings, int threads) {
  PhaseOne out;
  out.images.resize(m.images.size());
  out.raw_total.emplace(settings.grid);
  out.reliable_total.emplace(settings.grid);
  const std::size_t batch = static_cast<std::size_t>(std::max(1, threads));
  for (std::size_t begin = 0; begin < m.images.size(); begin += batch) {
    const std::size_t end = std::min(m.images.size(), begin + batch);
    tbb::parallel_for(begin, end, [&](std::size_t i) {
      out.images[i] = fusion_internal::ProcessImage(i, m, cameras, settings);
    });
    for (std::size_t i = begin; i < end; ++i) {
      ImageResult& image = out.images[i];
      if (!image.raw) continue;
      out.raw_total->Merge(*image.raw);
      if (!image.report.affected) {
        out.reliable_total->Merge(*image.raw);
      }
      image.raw.reset();  // phase two reads the image again
    }
  }
  return out;
}

Dome RenderModel(const SkyModelRgb& model, const DomeGrid& grid) {
  Dome dome(grid);
  for (int y = 0; y < grid.height_px; ++y) {
    if (grid.LatitudeRad(y) < 0) continue;
    for (int x = 0; x < grid.width_px; ++x) {
      dome.Set(x, y, model(grid.DirectionEnu(x, y)).cast<float>());
    }
  }
  return dome;
}

void RequireFiniteNonNegative(const Dome& dome, const std::string& name) {
  for (float v : dome.rgb) {
    if (!std::isfinite(v) || v < 0) {
      throw ProcessingError(name + ": a value is not finite or negative (" + std::to_string(v) + ")");
    }
  }
}

void Fail(Reconstruction& rec, const std::string& why) {
  rec.report.status = "failed";
  rec.report.failure = why;
}

}  // namespace

Reconstruction Reconstruct(const SegmentManifest& manifest, const ReconstructOptions& options,
                           const ProgressCallback& progress) {
  options.Check();
  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  Reconstruction rec;
  ReconstructionReport& report = rec.report;
  StartReport(manifest, options, threads, report);
  rec.time_utc = manifest.time.ToIso8601();
  rec.origin = manifest.origin;

  Stage sun_stage("sun", report, progress);
  const SolarPosition sun = ComputeSolarPosition(manifest.time, manifest.origin);
  report.sun.time_utc = rec.time_utc;
  report.sun.zenith_deg = sun.zenith_deg;
  report.sun.azimuth_deg = sun.azimuth_deg;
  report.sun.direction_enu = SunDirectionEnu(sun);
  sun_stage.Done("SPA: zenith " + Fixed(sun.zenith_deg, 3) + " deg, azimuth " +
                 Fixed(sun.azimuth_deg, 3) + " deg at " + rec.time_utc);

  tbb::task_arena arena(threads);
  arena.execute([&] {
    ImageStageSettings settings;
    settings.mask.source = options.masks;
    settings.stride_px = options.pixel_stride_px;
    settings.grid = DomeGrid::FromHeight(options.dome_height_px);
    settings.subsampling.max_per_cell = options.fit_max_per_cell;
    settings.min_veil_samples = options.min_veil_samples;

    Stage images_stage("images", report, progress);
    const CameraTable cameras = fusion_internal::PrepareCameras(manifest);
    PhaseOne one = RunImages(manifest, cameras, settings, threads);
    ModelChoiceInputs choice;
    choice.sun_dir_enu = report.sun.direction_enu;
    int processed = 0;
    for (ImageResult& image : one.images) {
      ImageReport& r = image.report;
      if (r.processed && !r.affected) r.veil.note = "reliable: not corrected";
      if (r.processed) {
        ++processed;
        r.mask_file = "masks/" + r.file;  // final name set by WriteReconstruction
        rec.masks.push_back({r.file, r.width_px, r.height_px, image.labels});
      }
      choice.sky_pixels += r.sky_pixels;
      choice.blue_sky_pixels += r.blue_sky_pixels;
      choice.blue_fit_samples.insert(choice.blue_fit_samples.end(), image.blue_fit.begin(),
                                     image.blue_fit.end());
      choice.sky_fit_samples.insert(choice.sky_fit_samples.end(), image.sky_fit.begin(),
                                    image.sky_fit.end());
      report.images.push_back(r);
    }
    images_stage.Done(std::to_string(processed) + " of " + std::to_string(manifest.images.size()) +
                      " images read, " + std::to_string(choice.sky_pixels) + " sky pixels, " +
                      std::to_string(choice.blue_sky_pixels) + " blue sky");
    if (processed == 0) {
      Fail(rec, "no image could be read (" + std::to_string(manifest.images.size()) +
                    " skipped: see images[].warnings)");
      return;
    }
    if (choice.sky_pixels == 0) {
      Fail(rec, "no sky pixel in any image: no dome can be made (" + std::to_string(processed) +
                    " images read; see images[] for the counts)");
      return;
    }

    Stage fit_stage("fit", report, progress);
    choice.blue_fit_samples = SubsampleEvenlyOverDome(choice.blue_fit_samples, settings.subsampling);
    choice.sky_fit_samples = SubsampleEvenlyOverDome(choice.sky_fit_samples, settings.subsampling);
    ChosenSkyModel model = ChooseSkyModel(choice, options);
    report.model = model.report;
    fit_stage.Done(report.model.name + ": " + report.model.reason);

    Stage veil_stage("veil", report, progress);
    std::vector<std::size_t> affected;
    for (std::size_t i = 0; i < one.images.size(); ++i) {
      if (one.images[i].report.processed && one.images[i].report.affected) affected.push_back(i);
    }
    std::vector<VeilResult> veils(affected.size());
    std::optional<DomeAccumulator> corrected_total = std::move(one.reliable_total);
    const std::size_t batch = static_cast<std::size_t>(threads);
    for (std::size_t begin = 0; begin < affected.size(); begin += batch) {
      const std::size_t end = std::min(affected.size(), begin + batch);
      tbb::parallel_for(begin, end, [&](std::size_t k) {
        const std::size_t i = affected[k];
        ImageResult& image = one.images[i];
        veils[k] = fusion_internal::CorrectImageVeil(i, manifest, cameras, settings, image,
                                                     model.radiance);
      });
      for (std::size_t k = begin; k < end; ++k) {
        if (veils[k].corrected) corrected_total->Merge(*veils[k].corrected);
        veils[k].corrected.reset();
      }
    }
    int applied = 0;
    for (std::size_t k = 0; k < affected.size(); ++k) {
      ImageReport& r = report.images[affected[k]];
      r.veil = veils[k].veil;
      if (!veils[k].warning.empty()) r.warnings.push_back(veils[k].warning);
      applied += r.veil.applied;
    }
    veil_stage.Done(std::to_string(applied) + " of " + std::to_string(affected.size()) +
                    " affected images corrected");

    Stage aggregate_stage("aggregate", report, progress);
    HoleFillingOptions filling;
    filling.blend_width_deg = options.blend_width_deg;
    AggregatedDome uncorrected = FillHolesFromModel(*one.raw_total, model.radiance, filling);
    AggregatedDome corrected = FillHolesFromModel(*corrected_total, model.radiance, filling);
    Dome model_dome = RenderModel(model.radiance, settings.grid);
    RequireFiniteNonNegative(corrected.dome, "dome");
    RequireFiniteNonNegative(uncorrected.dome, "dome_uncorrected");
    RequireFiniteNonNegative(model_dome, "dome_model");
    report.observed_dome_pixels = static_cast<long long>(corrected.observed_pixels);
    report.filled_dome_pixels = static_cast<long long>(corrected.filled_pixels);
    rec.coverage = std::move(corrected.coverage);
    for (int y = 0; y < settings.grid.height_px; ++y) {
      if (settings.grid.LatitudeRad(y) >= 0) continue;
      std::fill_n(rec.coverage.begin() + static_cast<std::ptrdiff_t>(y) * settings.grid.width_px,
                  settings.grid.width_px, 0.0f);
    }
    rec.dome = std::move(corrected.dome);
    rec.dome_uncorrected = std::move(uncorrected.dome);
    rec.dome_model = std::move(model_dome);
    aggregate_stage.Done(std::to_string(settings.grid.width_px) + " x " +
                         std::to_string(settings.grid.height_px) + ": " +
                         std::to_string(report.observed_dome_pixels) + " observed, " +
                         std::to_string(report.filled_dome_pixels) + " filled from the model");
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
