#pragma once
// `skydome synth`: a complete synthetic segment (CONTRACT.md: segment.json, images, calibration,
// lidar, city model) and its ground truth under truth/. docs/synth.md lists every file.
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>

#include "skydome/simulation/synth_presets.hpp"

namespace skydome {

struct SynthSummary {
  std::size_t images = 0;
  std::size_t lidar_points = 0;
  std::size_t city_buildings = 0;
  std::string crs;  ///< of the lidar and the CityGML model, e.g. "lambert93"
  double sun_zenith_deg = 0, sun_azimuth_deg = 0;
  std::array<double, 3> relative_to_truth{1, 1, 1};  ///< relative radiance -> truth dome units
};

/// Writes the segment into `out_dir` (created if absent). Everything is made in
/// out_dir/.partial-<pid>/ and moved into place when whole; on any error what was made is removed
/// (and out_dir itself when this call created it). Deterministic: the same options give the same
/// bytes, whatever the thread count. Throws InputError for bad options or inputs (an unreadable
/// city model or sky EXR, a city model with no building near the trajectory, a camera inside a
/// wall), ProcessingError when a file cannot be written.
SynthSummary SynthesizeSegment(const SynthOptions& options, const std::filesystem::path& out_dir);

}  // namespace skydome
