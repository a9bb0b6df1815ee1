// The outputs of `skydome run` (CONTRACT.md), staged and moved into place when whole.
#include <sys/resource.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <exception>
#include <fstream>
#include <functional>
#include <sstream>
#include <system_error>

#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/staged_folder.hpp"
#include "skydome/fusion/reconstruction.hpp"
#include "skydome/segmentation/sky_mask.hpp"
#include "skydome/sky/dome_io.hpp"

namespace skydome {
namespace {

ResourcesReport OwnResources() {
  ResourcesReport r;
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return r;
  r.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
  r.cpu_user_s = static_cast<double>(usage.ru_utime.tv_sec) + 1e-6 * static_cast<double>(usage.ru_utime.tv_usec);
  r.cpu_system_s = static_cast<double>(usage.ru_stime.tv_sec) + 1e-6 * static_cast<double>(usage.ru_stime.tv_usec);
  return r;
}

namespace fs = std::filesystem;

constexpr const char* kUnits =
    "relative radiance: DN / (white_balance * exposure_s * gain * flat_field)";
constexpr const char* kDomeNames[] = {"dome.exr", "dome_model.exr", "dome_uncorrected.exr",
                                      "coverage.exr"};

// masks/<image path with .png>; a path that would leave OUT (absolute, or climbing with ..) is
// put under masks/_outside/ by its file name.
fs::path MaskPath(const std::string& file) {
  fs::path relative = fs::path(file).lexically_normal();
  relative.replace_extension(".png");
  const bool escapes = relative.is_absolute() || relative.empty() || *relative.begin() == "..";
  return escapes ? fs::path("masks") / "_outside" / relative.filename() : fs::path("masks") / relative;
}

std::vector<float> Floats(const std::vector<double>& values) {
  return std::vector<float>(values.begin(), values.end());
}

DomeAttributes DomeHeader(const Reconstruction& rec, const std::string& kind) {
  const ReconstructionReport& r = rec.report;
  DomeAttributes h;
  h["sunDirectionEnu"] = r.sun.direction_enu;
  h["sunZenithDeg"] = r.sun.zenith_deg;
  h["sunAzimuthDeg"] = r.sun.azimuth_deg;
  h["timeUtc"] = rec.time_utc;
  h["originLatLonHeight"] =
      Eigen::Vector3d(rec.origin.lat_deg, rec.origin.lon_deg, rec.origin.height_m);
  h["skyModel"] = r.model.name;
  h["skyModelDescription"] = r.model.description;
  std::string names;
  for (const std::string& n : r.model.channels[0].names) names += (names.empty() ? "" : " ") + n;
  h["skyModelParameterNames"] = names;
  h["skyModelParametersR"] = Floats(r.model.channels[0].values);
  h["skyModelParametersG"] = Floats(r.model.channels[1].values);
  h["skyModelParametersB"] = Floats(r.model.channels[2].values);
  h["units"] = std::string(kUnits);
  h["domeKind"] = kind;
  h["skydomeVersion"] = r.version;
  return h;
}

// RLE: the same values as ZIP for a fraction of its time (image_io.hpp's ExrCompression).
constexpr ExrCompression kCompression = ExrCompression::kRle;

void RunInParallel(const std::vector<std::function<void()>>& jobs, int threads) {
  std::vector<std::exception_ptr> errors(jobs.size());
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t k) {
      try {
        jobs[k]();
      } catch (...) {
        errors[k] = std::current_exception();
      }
    });
  });
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

void WriteText(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw ProcessingError(path.string() + ": cannot write");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw ProcessingError(path.string() + ": cannot write: " + ec.message());
}

}  // namespace

void WriteReconstruction(const fs::path& out_dir, Reconstruction& rec,
                         const ProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  ReconstructionReport& report = rec.report;
  StagedFolder staged(out_dir, "-o");
  const fs::path& partial = staged.partial_dir();
  report.outputs.clear();

  // The files are independent: written in parallel (on the run's thread count), the first
  // failure in the serial order of the files thrown.
  std::vector<std::function<void()>> writes;
  for (std::size_t i = 0, m = 0; i < report.images.size(); ++i) {
    ImageReport& image = report.images[i];
    if (!image.processed) {
      image.mask_file.clear();
      continue;
    }
    const ImageLabels& labels = rec.masks.at(m++);
    const fs::path relative = MaskPath(labels.file);
    fs::create_directories((partial / relative).parent_path());
    writes.push_back([&labels, path = partial / relative] {
      SkyMask mask;
      mask.width_px = labels.width_px;
      mask.height_px = labels.height_px;
      mask.labels = labels.labels;
      WriteMaskPng(path, mask);
    });
    image.mask_file = relative.generic_string();
    report.outputs.push_back(image.mask_file);
  }

  if (rec.ok()) {
    writes.push_back([&] {
      WriteDomeExr(partial / "dome.exr", *rec.dome, DomeHeader(rec, "corrected"), kCompression);
    });
    writes.push_back([&] {
      WriteDomeExr(partial / "dome_model.exr", *rec.dome_model, DomeHeader(rec, "model"), kCompression);
    });
    writes.push_back([&] {
      WriteDomeExr(partial / "dome_uncorrected.exr", *rec.dome_uncorrected,
                   DomeHeader(rec, "uncorrected"), kCompression);
    });
    writes.push_back([&] {
      ExrAttributes coverage_header{
          {"envmap", ExrEnvmap::kLatLong},
          {"units", std::string("sr: summed solid angle of the sky samples splatted into the "
                                "pixel (0: not observed, filled from the model)")},
          {"sunDirectionEnu", report.sun.direction_enu},
          {"timeUtc", rec.time_utc}};
      WriteExrSingleChannel(partial / "coverage.exr", rec.dome->grid.width_px,
                            rec.dome->grid.height_px, rec.coverage, coverage_header, "Y", kCompression);
    });
    for (const char* name : kDomeNames) report.outputs.push_back(name);
  }
  RunInParallel(writes, report.threads);
  report.outputs.push_back("report.json");
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  report.timings.push_back({"write", ms});
  report.resources = OwnResources();
  WriteText(partial / "report.json", ReportJson(report));
  if (!rec.ok()) {
    // A failed run leaves no dome of an earlier run beside its report.
    std::error_code ec;
    for (const char* name : kDomeNames) fs::remove(out_dir / name, ec);
  }
  staged.Commit("report.json");
  if (progress) {
    std::ostringstream line;
    line << "[write] " << report.outputs.size() << " files into " << out_dir.string() << " ("
         << static_cast<long long>(ms + 0.5) << " ms)";
    progress(line.str());
  }
}

}  // namespace skydome
