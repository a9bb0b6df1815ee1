// `skydome synth`: a complete synthetic segment with its ground truth (docs/synth.md).
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/time.hpp"
#include "skydome/simulation/segment_synthesizer.hpp"

namespace skydome::cli {
namespace {

struct SynthArgs {
  std::string out;
  std::string preset = "clear";
  std::string size = "small";
  std::uint64_t seed = 1;
  std::string time;
  std::optional<double> lat_deg, lon_deg;
  std::string city;
  std::string sky_exr;
  int threads = 0;
  std::optional<int> samples_per_pixel;
};

void Run(const SynthArgs& a) {
  SynthOptions options = SynthOptions::FromPreset(a.preset, ParseSynthSize(a.size), a.seed);
  if (a.lat_deg.has_value() != a.lon_deg.has_value()) throw InputError("--lat and --lon go together");
  if (a.lat_deg) options.SetSite(*a.lat_deg, *a.lon_deg);
  if (!a.time.empty()) options.time = ParseIso8601(a.time);
  options.city_file = a.city;
  options.sky_exr = a.sky_exr;
  if (a.threads < 0) throw InputError("--threads must be >= 0");
  options.threads = a.threads;
  if (a.samples_per_pixel) {
    if (*a.samples_per_pixel < 1 || *a.samples_per_pixel > 64) {
      throw InputError("--spp " + std::to_string(*a.samples_per_pixel) + " is outside 1..64");
    }
    options.samples_per_pixel = *a.samples_per_pixel;
  }
  const SynthSummary s = SynthesizeSegment(options, a.out);
  std::cout << "wrote " << a.out << "/segment.json: " << s.images << " images, " << s.lidar_points << " lidar points ("
            << s.crs << "), " << s.city_buildings << " buildings in the city model; sun zenith " << s.sun_zenith_deg
            << " deg, azimuth " << s.sun_azimuth_deg << " deg; truth in " << a.out << "/truth\n";
}

}  // namespace

void AddSynthCommand(CLI::App& app) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* cmd = app.add_subcommand("synth",
                                     "Write a synthetic segment (images, calibration, lidar, city model) "
                                     "and its ground truth (DIR/truth)");
  cmd->add_option("--out", args->out, "Output folder (created; made whole or not at all)")->required();
  cmd->add_option("--preset", args->preset,
                  "clear, cloudy, overcast, low-sun, high-sun, canyon, worn-sensor or glass-facades (default clear)");
  cmd->add_option("--size", args->size,
                  "small (seconds, for tests), full (benchmarks) or sample (a few MB, to commit); default small");
  cmd->add_option("--seed", args->seed, "Seed of every random choice; the same seed gives the same files");
  cmd->add_option("--time", args->time, "UTC instant, ISO 8601 with a zone (default: the preset's)");
  cmd->add_option("--lat", args->lat_deg, "Site latitude, degrees (with --lon)");
  cmd->add_option("--lon", args->lon_deg, "Site longitude, degrees (with --lat)");
  cmd->add_option("--city", args->city, "City model (CityGML/OBJ) whose buildings replace the procedural ones");
  cmd->add_option("--sky-exr", args->sky_exr, "A lat-long sky on the contract's dome grid");
  cmd->add_option("--spp", args->samples_per_pixel,
                  "Render samples per pixel, 1..64 (default: the size's: sample and small 2, full 4); "
                  "fewer are faster and noisier (timing segments)");
  cmd->add_option("--threads", args->threads, "Worker threads (0: all); the files do not depend on it");
  cmd->callback([args] { Run(*args); });
}

}  // namespace skydome::cli
