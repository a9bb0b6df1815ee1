// The presets of `skydome synth`: one base (a Paris street on a July morning) and what each
// preset changes. Every seed of a sub-model is derived from the segment's seed.
#include "skydome/simulation/synth_presets.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "skydome/core/error.hpp"
#include "skydome/core/solar_position.hpp"

namespace skydome {
namespace {

constexpr double kResponseScale = 2000.0;
/// Reflective solar-control glass, as curtain walls are glazed: a metal-oxide coating raises the
/// outside visible reflectance from clear glass's 0.04 per face (0.15 for a double-glazed unit's
/// four faces) to 0.2-0.45 (docs/synth.md, "glass-facades").
constexpr double kCoatedGlassNormalReflectance = 0.35;
/// Lowest sun accepted: a sun just under the horizon still gives a twilight sky.
constexpr double kMinSunElevation_deg = -2.0;

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// A distinct, well-mixed seed per sub-model (SplitMix64's finaliser of seed and a salt).
std::uint64_t SubSeed(std::uint64_t seed, std::uint64_t salt) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + salt * 0xBF58476D1CE4E5B9ull + 0x94D049BB133111EBull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

void ApplySize(SynthOptions& o) {
  if (o.size == SynthSize::kSmall) {
    o.rig.width_px = 640;
    o.rig.height_px = 480;
    o.shots.max_epochs = 1;
    o.trajectory.start_along_m = -10.0;
    o.trajectory.length_m = 20.0;
    o.lidar = LidarOptions::Light();
    o.sky.grid = DomeGrid::FromHeight(256);
    o.samples_per_pixel = 2;
  } else if (o.size == SynthSize::kSample) {
    o.rig.width_px = 480;
    o.rig.height_px = 360;
    o.shots.max_epochs = 1;
    o.trajectory.start_along_m = -10.0;
    o.trajectory.length_m = 20.0;
    o.lidar = LidarOptions::Light();
    o.lidar.multi_beam.azimuth_step_deg = 4.0;
    o.lidar.profiler.line_rate_hz = 20.0;
    o.lidar.profiler.angle_step_deg = 1.0;
    o.sky.grid = DomeGrid::FromHeight(128);
    o.samples_per_pixel = 2;
    o.write_ply = false;
    o.write_previews = false;
    o.compact_flat_field = true;
  } else {
    o.rig.width_px = 2048;
    o.rig.height_px = 1536;
    o.shots.max_epochs = 2;
    o.shots.interval_s = 3.0;
    o.trajectory.start_along_m = -30.0;
    o.trajectory.length_m = 60.0;
    o.sky.grid = DomeGrid::FromHeight(512);
    o.samples_per_pixel = 4;
  }
}

void ApplySeeds(SynthOptions& o) {
  o.street.seed = SubSeed(o.seed, 1);
  o.trajectory.seed = SubSeed(o.seed, 2);
  o.shots.seed = SubSeed(o.seed, 3);
  o.shots.pose_errors.seed = SubSeed(o.seed, 4);
  o.lidar.seed = SubSeed(o.seed, 5);
  o.given.seed = SubSeed(o.seed, 6);
  if (o.sky.clouds) o.sky.clouds->seed = SubSeed(o.seed, 7);
}

CloudParams Cumulus() {
  CloudParams c;
  c.cover = 0.45;
  c.height_m = 1500;
  return c;
}

CloudParams Overcast() {
  CloudParams c;
  c.cover = 1.0;
  c.height_m = 800;
  c.optical_depth_floor = 15;
  c.optical_depth_max = 40;
  return c;
}

}  // namespace

std::string ToString(SynthSize size) {
  switch (size) {
    case SynthSize::kSmall:
      return "small";
    case SynthSize::kSample:
      return "sample";
    case SynthSize::kFull:
      break;
  }
  return "full";
}

SynthSize ParseSynthSize(const std::string& text) {
  if (text == "small") return SynthSize::kSmall;
  if (text == "full") return SynthSize::kFull;
  if (text == "sample") return SynthSize::kSample;
  throw InputError("unknown size '" + text + "' (valid: small, full, sample)");
}

const std::vector<std::string>& SynthPresetNames() {
  static const std::vector<std::string> names{"clear",  "cloudy", "overcast",    "low-sun",
                                              "high-sun", "canyon", "worn-sensor", "glass-facades"};
  return names;
}

SynthOptions SynthOptions::FromPreset(const std::string& preset, SynthSize size, std::uint64_t seed) {
  const auto& names = SynthPresetNames();
  if (std::find(names.begin(), names.end(), preset) == names.end()) {
    throw InputError("unknown preset '" + preset + "' (valid: " + JoinNames(names) + ")");
  }
  SynthOptions o;
  o.preset = preset;
  o.size = size;
  o.seed = seed;
  o.name = "synth-" + preset + "-" + ToString(size);
  o.time = ParseIso8601("2011-07-19T09:12:31Z");  // sun ~40 deg up, in the east-south-east
  o.street.street_heading_deg = 20.0;             // not along a grid axis: catches swapped axes
  // The true sky's units (camera RGB of W m-2 sr-1 nm-1) are ~0.05 for a blue sky: a response
  // 2000 times the sensor model's generic one gives the milliseconds of a real street camera.
  for (auto& k : o.sensor.radiance_to_electrons) k *= kResponseScale;
  ApplySize(o);
  if (preset == "cloudy") o.sky.clouds = Cumulus();
  if (preset == "overcast") o.sky.clouds = Overcast();
  if (preset == "low-sun") o.time = ParseIso8601("2011-07-19T18:40:00Z");   // ~10 deg up, west
  if (preset == "high-sun") o.time = ParseIso8601("2011-06-21T11:50:00Z");  // ~64 deg, south
  if (preset == "canyon") {
    const double heading = o.street.street_heading_deg;
    o.street = StreetSceneOptions::Canyon();
    o.street.street_heading_deg = heading;
  }
  if (preset == "glass-facades") {
    const double heading = o.street.street_heading_deg;
    o.street = StreetSceneOptions::GlassFacades();
    o.street.street_heading_deg = heading;
    o.window_normal_reflectance = kCoatedGlassNormalReflectance;
  }
  if (preset == "worn-sensor") {
    o.sensor = SensorOptions::Worn();
    for (auto& k : o.sensor.radiance_to_electrons) k *= kResponseScale;
  }
  ApplySeeds(o);
  return o;
}

void SynthOptions::SetSite(double lat_deg, double lon_deg) {
  if (!std::isfinite(lat_deg) || std::abs(lat_deg) > 90.0) {
    std::ostringstream m;
    m << "--lat " << lat_deg << " is outside -90..90";
    throw InputError(m.str());
  }
  if (!std::isfinite(lon_deg) || std::abs(lon_deg) > 180.0) {
    std::ostringstream m;
    m << "--lon " << lon_deg << " is outside -180..180";
    throw InputError(m.str());
  }
  origin.lat_deg = lat_deg;
  origin.lon_deg = lon_deg;
}

void SynthOptions::Check() const {
  if (!std::isfinite(origin.height_m) || std::abs(origin.height_m) > 9000.0) {
    throw InputError("SynthOptions.origin.height_m is not a height on the Earth");
  }
  street.Check();
  trajectory.Check();
  rig.Check();
  shots.Check();
  lidar.Check();
  given.Check();
  sky.Validate();
  sensor.Check();
  if (samples_per_pixel < 1) throw InputError("SynthOptions.samples_per_pixel must be >= 1");
  if (!(window_normal_reflectance >= 0 && window_normal_reflectance <= 1)) {
    throw InputError("SynthOptions.window_normal_reflectance must be in [0, 1]");
  }
  if (bounces < 0) throw InputError("SynthOptions.bounces must be >= 0");
  if (!(exposure_quantile > 0 && exposure_quantile < 1)) {
    throw InputError("SynthOptions.exposure_quantile must lie in (0, 1)");
  }
  if (!(exposure_target_dn > 0) || !std::isfinite(exposure_target_dn)) {
    throw InputError("SynthOptions.exposure_target_dn must be > 0");
  }
  if (!(gain > 0) || !std::isfinite(gain)) throw InputError("SynthOptions.gain must be > 0");
  // Night has no sky to reconstruct, and auto-exposure of a black sky is meaningless.
  const SolarPosition sun = ComputeSolarPosition(time, origin);
  if (sun.elevation_deg < kMinSunElevation_deg) {
    std::ostringstream m;
    m << "time " << time.ToIso8601() << ": the sun is " << sun.elevation_deg << " deg above the horizon at lat "
      << origin.lat_deg << ", lon " << origin.lon_deg << "; synth needs it at " << kMinSunElevation_deg
      << " deg or more (daylight)";
    throw InputError(m.str());
  }
}

}  // namespace skydome
