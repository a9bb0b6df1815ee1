#pragma once
// What `skydome synth` makes: the options of a synthetic segment, gathered from a named preset
// (clear, cloudy, overcast, low-sun, high-sun, canyon, worn-sensor, glass-facades), a size (small
// for tests, full for benchmarks), a seed and the user's overrides. docs/synth.md describes the
// presets.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "skydome/core/geodesy.hpp"
#include "skydome/core/time.hpp"
#include "skydome/simulation/given_geometry.hpp"
#include "skydome/simulation/lidar_scanner.hpp"
#include "skydome/simulation/rig.hpp"
#include "skydome/simulation/sensor_model.hpp"
#include "skydome/simulation/street_scene.hpp"
#include "skydome/simulation/trajectory.hpp"
#include "skydome/simulation/true_sky.hpp"

namespace skydome {

enum class SynthSize {
  kSmall,  ///< 6 images of 640 x 480, a light lidar, a 512 x 256 truth dome: seconds, for tests
  kFull,   ///< 12 images of 2048 x 1536 (3.1 MP), the full lidar, a 1024 x 512 truth dome
  /// A segment light enough to commit (samples/): 6 images of 480 x 360, a lidar of ~40 k points
  /// in LAS only, one shared half-float flat-field, a 256 x 128 truth dome, no previews.
  kSample,
};

/// "small", "full", "sample".
std::string ToString(SynthSize size);
/// The inverse; throws InputError naming the text and the valid names.
SynthSize ParseSynthSize(const std::string& text);

/// The preset names, in the contract's order.
const std::vector<std::string>& SynthPresetNames();

struct SynthOptions {
  std::string preset = "clear";
  SynthSize size = SynthSize::kSmall;
  std::uint64_t seed = 1;            ///< every random choice derives from it: the same seed, the same files
  std::string name = "synth-clear";  ///< the manifest's `name`

  Geodetic origin{48.8443, 2.4237, 35.0};  ///< ENU origin: the street's centre on the ground
  UtcTime time;                            ///< the segment's time (the first image's)
  /// Optional inputs. city_file: a CityGML/OBJ model (ENU, or georeferenced with an EPSG srsName)
  /// whose buildings replace the procedural ones, in the world and as the given model.
  /// sky_exr: a lat-long sky on the contract's dome grid, the true sky instead of the atmosphere.
  std::filesystem::path city_file;
  std::filesystem::path sky_exr;

  StreetSceneOptions street;
  TrajectoryOptions trajectory;
  RigOptions rig;
  ShotOptions shots;
  LidarOptions lidar;
  GivenGeometryOptions given;
  TrueSkyOptions sky;
  SensorOptions sensor;
  int samples_per_pixel = 4;  ///< of the renderer
  /// The glass's Schlick reflectance at normal incidence (RenderOptions::window_normal_reflectance):
  /// 0.15, double glazing of clear float glass, except glass-facades' 0.35, reflective coated glass.
  double window_normal_reflectance = 0.15;
  int bounces = 1;
  /// Auto-exposure: the `exposure_quantile` of an image's green radiance lands at `target_dn`.
  double exposure_quantile = 0.5;
  double exposure_target_dn = 1200.0;
  double gain = 1.0;
  int threads = 0;  ///< 0: TBB's default; the files do not depend on it
  /// What is written besides the contract's files (true for small and full, false for sample):
  /// the lidar again as PLY (lidar/segment.ply), tone-mapped previews (truth/previews/).
  bool write_ply = true;
  bool write_previews = true;
  /// false: a float32 flat-field per camera (calib/<camera>_flat.exr), the sensor's very factors.
  /// true (sample): one half-float, ZIP-compressed calib/flat_<W>x<H>.exr that every camera of that
  /// size names (the rig shares one vignetting), exact to half's rounding (relative <= 2^-11).
  bool compact_flat_field = false;

  /// The options of a preset at a size and seed. Throws InputError naming the preset and listing
  /// the valid ones for an unknown name.
  static SynthOptions FromPreset(const std::string& preset, SynthSize size = SynthSize::kSmall, std::uint64_t seed = 1);

  /// Overrides the site; throws InputError for |lat| > 90, |lon| > 180 or non-finite numbers.
  void SetSite(double lat_deg, double lon_deg);
  /// Throws InputError naming the option for anything out of range (also the sub-options).
  void Check() const;
};

}  // namespace skydome
