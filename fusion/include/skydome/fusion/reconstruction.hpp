#pragma once
// One segment end to end (the paper's section 3 and figure 7): per image the relative radiance,
// world rays, sky labels and sky samples; the sky model fitted on the blue sky of the reliable
// images; the veil correction of the others; the aggregated domes with their holes filled from
// the model. docs/pipeline.md describes the stages, their inputs and outputs.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "skydome/core/segment_manifest.hpp"
#include "skydome/fusion/reconstruct_options.hpp"
#include "skydome/fusion/reconstruction_report.hpp"
#include "skydome/sky/dome_grid.hpp"

namespace skydome {

/// Called once per finished stage with a line such as "[images] 6 of 6 read (812 ms)".
using ProgressCallback = std::function<void(const std::string& line)>;

/// The labels of one image (MaskLabel values, the image's size, row-major).
struct ImageLabels {
  std::string file;  ///< as the manifest writes it
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> labels;
};

/// The domes exist only when report.status is "ok".
struct Reconstruction {
  ReconstructionReport report;
  std::optional<Dome> dome;              ///< after the veil correction, holes filled
  std::optional<Dome> dome_uncorrected;  ///< raw samples, holes filled
  std::optional<Dome> dome_model;        ///< the model alone
  std::vector<float> coverage;           ///< summed sample weight per dome pixel (sr)
  std::vector<ImageLabels> masks;        ///< one per processed image, in manifest order
  /// Header facts of the domes.
  std::string time_utc;
  Geodetic origin;

  bool ok() const { return report.status == "ok"; }
};

/// Loads and checks a manifest for a run: LoadSegmentManifest without its image checks, then
/// every file must exist and every image whose header can be read must have its camera's size
/// (InputError naming the key, exit 2). An image whose header cannot be read is not an error here:
/// Reconstruct skips it with a warning.
SegmentManifest LoadSegmentForRun(const std::filesystem::path& manifest_json);

/// Runs the stages on a loaded manifest. Bad options or calibration files: InputError. A
/// segment that cannot give a dome (no image readable, no sky pixel in any image) does not throw:
/// the result has report.status "failed" and report.failure saying why, and no dome.
Reconstruction Reconstruct(const SegmentManifest& manifest, const ReconstructOptions& options,
                           const ProgressCallback& progress = {});

/// LoadSegmentForRun (timed as the stage "manifest"), then Reconstruct.
Reconstruction ReconstructSegment(const std::filesystem::path& manifest_json,
                                  const ReconstructOptions& options,
                                  const ProgressCallback& progress = {});

/// Writes the outputs of CONTRACT.md into `out_dir` (created if needed; same-named entries
/// replaced, others kept): dome.exr, dome_model.exr, dome_uncorrected.exr, coverage.exr (only when
/// ok), report.json, masks/<image path>.png. Everything is made under out_dir/.partial-<pid>/ and
/// moved into place when whole. Adds the stage "write" to the report's timings and the outputs'
/// names. ProcessingError when a file cannot be written.
void WriteReconstruction(const std::filesystem::path& out_dir, Reconstruction& reconstruction,
                         const ProgressCallback& progress = {});

/// report.json's text (pretty-printed JSON).
std::string ReportJson(const ReconstructionReport& report);

}  // namespace skydome
