// `skydome eval --truth DIR/truth --result OUT [--json]`: a result of `skydome run` against the
// truth of a synthetic segment (CONTRACT.md, "Measures"; docs/evaluation.md).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eval_light.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/fusion/evaluation.hpp"
#include "skydome/simulation/dome_previews.hpp"
#include "skydome/simulation/truth_files.hpp"
#include "skydome/sky/dome_io.hpp"

namespace skydome::cli {
namespace {

struct EvalArgs {
  std::string truth;
  std::string result;
  bool json = false;
  bool no_light = false;
  std::string previews;
  int light_paths = 1 << 16;
  int threads = 0;
};

std::string Percent(const std::optional<double>& value) {
  if (!value) return "     -";
  char text[32];
  std::snprintf(text, sizeof text, "%6.2f", 100.0 * *value);
  return text;
}

std::string Percent(double value) { return Percent(std::optional<double>(value)); }

void PrintMaskRow(const std::string& name, const MaskCounts& counts) {
  const MaskRates r = RatesOf(counts);
  char line[256];
  std::snprintf(line, sizeof line, "  %-28s %9lld %s %s %s   %s %s\n", name.c_str(),
                static_cast<long long>(counts.counted), Percent(r.error_rate).c_str(),
                Percent(r.false_sky).c_str(), Percent(r.missed_sky).c_str(),
                Percent(r.false_sky_within_truth_not_sky).c_str(),
                Percent(r.missed_sky_within_truth_sky).c_str());
  std::cout << line;
}

void PrintMasks(const MaskEvaluation& masks) {
  std::cout << "Masks (%, over pixels above the true horizon and not overexposed)\n"
            << "  image                          counted  error  false missed   false|not missed|sky\n";
  for (const ImageMaskEvaluation& image : masks.images) PrintMaskRow(image.file, image.counts);
  PrintMaskRow("pooled", masks.pooled);
  std::cout << "  confusion (pooled counted pixels): truth label -> taken sky / taken not sky\n";
  for (int label = 0; label < kTruthLabelCount; ++label) {
    const auto& c = masks.pooled.confusion[label];
    if (c[0] + c[1] == 0) continue;
    char line[160];
    std::snprintf(line, sizeof line, "    %-12s %-8s %10lld %10lld\n", TruthLabelName(label).c_str(),
                  TruthLabelIsSky(label) ? "(sky)" : "", static_cast<long long>(c[1]),
                  static_cast<long long>(c[0]));
    std::cout << line;
  }
}

std::string Rmse(const std::optional<RelativeRmse>& rmse) {
  if (!rmse) return "     -      -      -      -";
  char text[96];
  std::snprintf(text, sizeof text, "%6.2f %6.2f %6.2f %6.2f", 100 * rmse->joint,
                100 * rmse->per_channel[0], 100 * rmse->per_channel[1],
                100 * rmse->per_channel[2]);
  return text;
}

void PrintDomes(const Evaluation& e) {
  std::cout << "\nDomes: relative RMSE (%), sun cap " << e.sun_exclusion_deg
            << " deg left out; joint, R, G, B\n"
            << "  dome           observed                     hemisphere\n";
  for (const auto* dome : {&e.corrected, &e.model, &e.uncorrected}) {
    if (!*dome) continue;
    const DomeMeasures& m = (*dome)->measures;
    std::cout << "  " << (*dome)->name << std::string(13 - (*dome)->name.size(), ' ')
              << Rmse(m.observed) << "   " << Rmse(m.hemisphere)
              << (m.resampled ? "  (resampled to the truth's grid)" : "") << "\n";
  }
  std::cout << "\nIrradiance: relative error (%) of the channel mean [R G B]\n";
  for (const auto* dome : {&e.corrected, &e.model, &e.uncorrected}) {
    if (!*dome) continue;
    const IrradianceErrors& i = (*dome)->measures.irradiance;
    std::cout << "  " << (*dome)->name << "\n";
    for (const auto& [name, plane] :
         {std::pair{"horizontal", &i.horizontal}, std::pair{"north", &i.north},
          std::pair{"east", &i.east}, std::pair{"south", &i.south}, std::pair{"west", &i.west}}) {
      char line[160];
      std::snprintf(line, sizeof line, "    %-11s %s  [%s %s %s]\n", name,
                    Percent(plane->rel_err).c_str(), Percent(plane->rel_err_per_channel[0]).c_str(),
                    Percent(plane->rel_err_per_channel[1]).c_str(),
                    Percent(plane->rel_err_per_channel[2]).c_str());
      std::cout << line;
    }
  }
}

void PrintSeams(const SeamEvaluation& s) {
  const auto value = [](const std::optional<double>& v) {
    return v ? Percent(*v) : std::string("     -");
  };
  char line[200];
  std::snprintf(line, sizeof line,
                "\nSeams (report.json, truth-free): RMS relative disagreement of the images where two "
                "or more overlap (%%), over %lld dome pixels (%.3f sr)\n  uncorrected %s\n  "
                "corrected   %s\n",
                s.pixels, s.solid_angle_sr, value(s.uncorrected).c_str(), value(s.corrected).c_str());
  std::cout << line;
}

/// The light simulation (paper section 4.2) when the truth folder holds truth.json and a result
/// dome; a segment whose world cannot be rebuilt from it (not made by synth) is a warning.
void AddLight(const EvalArgs& args, Evaluation& evaluation) {
  if (args.no_light || !std::filesystem::is_regular_file(evaluation.truth_dir / "truth.json")) return;
  if (!evaluation.corrected && !evaluation.model && !evaluation.uncorrected) return;
  if (args.light_paths < 32 || args.light_paths % 32 != 0) {
    throw InputError("--light-paths " + std::to_string(args.light_paths) + ": must be a positive multiple of 32");
  }
  EvalLightOptions options;
  options.paths_per_probe = args.light_paths;
  options.threads = args.threads;
  evaluation.light = EvaluateLight(evaluation.truth_dir, evaluation.result_dir, evaluation.relative_to_truth, options,
                                   evaluation.warnings);
}

/// `--previews DIR`: truth.png, then per result dome NAME.png (truth units, the truth's white) and
/// NAME_diff.png (RelativeDifferenceRgb), all on the truth's grid.
void WritePreviews(const std::filesystem::path& dir, const Evaluation& evaluation) {
  namespace fs = std::filesystem;
  std::string truth_file = "dome.exr";
  std::ifstream in(evaluation.truth_dir / "truth.json");
  const nlohmann::json root = nlohmann::json::parse(in, nullptr, false);
  if (root.is_object() && root.contains("dome") && root["dome"].is_object() && root["dome"].contains("file") &&
      root["dome"]["file"].is_string()) {
    truth_file = root["dome"]["file"].get<std::string>();
  }
  const Dome truth = ReadDomeExr(evaluation.truth_dir / truth_file);
  const DomeGrid& grid = truth.grid;
  const double white = PreviewWhite(truth);
  fs::create_directories(dir);
  WritePreviewPng(dir / "truth.png", grid.width_px, grid.height_px, truth.rgb, white);
  DifferenceMapInputs inputs;
  inputs.sun_dir_enu = evaluation.sun_dir_enu;
  inputs.sun_exclusion_deg = evaluation.sun_exclusion_deg;
  const fs::path coverage_file = evaluation.result_dir / "coverage.exr";
  if (fs::is_regular_file(coverage_file)) {
    DomeGrid coverage_grid;
    const std::vector<float> coverage =
        ReadExrChannel(coverage_file, "Y", &coverage_grid.width_px, &coverage_grid.height_px);
    inputs.observed = ObservedOnGrid(coverage, coverage_grid, grid);
  }
  for (const auto* dome : {&evaluation.corrected, &evaluation.model, &evaluation.uncorrected}) {
    if (!*dome) continue;
    const Dome result =
        ResampleDome(ScaleChannels(ReadDomeExr((*dome)->file), evaluation.relative_to_truth), grid);
    WritePreviewPng(dir / ((*dome)->name + ".png"), grid.width_px, grid.height_px, result.rgb, white);
    WritePreviewPng(dir / ((*dome)->name + "_diff.png"), grid.width_px, grid.height_px,
                    RelativeDifferenceRgb(result, truth, inputs), 1.0);
  }
}

void Run(const EvalArgs& args) {
  if (args.threads < 0) throw InputError("--threads must be >= 0");
  Evaluation evaluation = EvaluateResult(args.truth, args.result);
  AddLight(args, evaluation);
  if (!args.previews.empty()) WritePreviews(args.previews, evaluation);
  for (const std::string& warning : evaluation.warnings) std::cerr << "warning: " << warning << "\n";
  if (args.json) {
    std::cout << EvaluationToJson(evaluation) << "\n";
    return;
  }
  std::cout << "skydome eval: " << args.result << " against " << args.truth << "\n\n";
  if (evaluation.masks) PrintMasks(*evaluation.masks);
  if (evaluation.corrected || evaluation.model || evaluation.uncorrected) PrintDomes(evaluation);
  if (evaluation.seams) PrintSeams(*evaluation.seams);
  if (evaluation.light) {
    std::cout << FormatLight(*evaluation.light);
  } else {
    std::cout << "\nLight simulation (paper section 4.2): not run" << (args.no_light ? " (--no-light)" : "") << "\n";
  }
}

}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  auto* cmd = app.add_subcommand(
      "eval",
      "Score a result folder of `skydome run` against the truth of a synthetic segment "
      "(mask error rates, dome relative RMSE, irradiance errors; docs/evaluation.md)");
  cmd->add_option("--truth", args->truth, "the segment's truth folder, DIR/truth")->required();
  cmd->add_option("--result", args->result, "the result folder of skydome run")->required();
  cmd->add_flag("--json", args->json, "print one JSON object on stdout instead of the tables");
  cmd->add_flag("--no-light", args->no_light,
                "skip the light simulation of the street (paper section 4.2; docs/light_simulation.md)");
  cmd->add_option("--light-paths", args->light_paths,
                  "Monte Carlo paths per probe of the light simulation, a multiple of 32 (default 65536)");
  cmd->add_option("--previews", args->previews,
                  "write tone-mapped PNGs of the truth and result domes and their relative difference "
                  "(red: result brighter, blue: darker, 50 % saturates; yellow: sun cap; dim: unobserved)");
  cmd->add_option("--threads", args->threads, "worker threads of the light simulation (0: all); no effect on results");
  cmd->callback([args] { Run(*args); });
}

}  // namespace skydome::cli
