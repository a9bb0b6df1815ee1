// `skydome run`: one segment end to end (docs/pipeline.md); the stages live in fusion/.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/reconstruction.hpp"

namespace skydome::cli {
namespace {

struct RunArgs {
  std::string manifest;
  std::string out;
  std::string preset = "balanced";
  std::string masks;
  std::string geometry = "both";
  int threads = 0;
  std::optional<int> dome_height_px;
};

void Run(const RunArgs& a) {
  ReconstructOptions options = ReconstructOptions::FromPreset(ParsePreset(a.preset));
  // Unset: the run resolves the contract's default (fused where the manifest lists geometry).
  if (!a.masks.empty()) options.masks = ParseMaskSource(a.masks);
  options.geometry = ParseGeometrySources(a.geometry, "--geometry");
  options.threads = a.threads;
  if (a.dome_height_px) options.dome_height_px = *a.dome_height_px;
  options.Check();
  const auto progress = [](const std::string& line) { std::cerr << line << "\n"; };
  Reconstruction rec = ReconstructSegment(a.manifest, options, progress);
  WriteReconstruction(a.out, rec, progress);
  if (!rec.ok()) throw ProcessingError(rec.report.failure + " (report: " + a.out + "/report.json)");
  std::cout << "wrote " << a.out << "/dome.exr (" << rec.report.dome_width_px << " x "
            << rec.report.dome_height_px << "), sky model " << rec.report.model.name << "; "
            << a.out << "/report.json\n";
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Reconstruct the sky dome of a segment: dome.exr, coverage.exr, report.json, masks/");
  cmd->add_option("segment", args->manifest, "The segment manifest (segment.json)")->required();
  cmd->add_option("-o,--out", args->out, "Output folder (created; same-named entries replaced)")
      ->required();
  cmd->add_option("--preset", args->preset, "fast, balanced (default) or accurate");
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores); outputs do not depend on it");
  cmd->add_option("--masks", args->masks,
                  "colour (the colour tests alone) or fused (with geometry; default where the "
                  "manifest lists geometry)");
  cmd->add_option("--geometry", args->geometry,
                  "with fused masks: lidar (point clouds), city (meshes) or both (default)")
      ->check(CLI::IsMember({"lidar", "city", "both"}));
  cmd->add_option("--dome-height", args->dome_height_px,
                  "Dome height, px (width 2 x height); default: the preset's (balanced 256)");
  cmd->callback([args] { Run(*args); });
}

}  // namespace skydome::cli
