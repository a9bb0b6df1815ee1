#pragma once
// Dome EXR files (CONTRACT.md, "The dome grid"): float RGB on the lat-long grid, W = 2 H, with
// the `envmap` attribute latlong and the lower hemisphere zero; and model skies rendered to it.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "skydome/core/image_io.hpp"
#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/sky_model.hpp"

namespace skydome {

/// A header attribute of a dome file: the same kinds as core's ExrAttribute except envmap,
/// which WriteDomeExr sets itself.
using DomeAttribute = std::variant<std::string, float, double, int, Eigen::Vector3f,
                                   Eigen::Vector3d, std::vector<float>>;
using DomeAttributes = std::map<std::string, DomeAttribute>;

/// Writes `dome` as a float32 RGB EXR with envmap = latlong and `attributes`, under a temporary
/// name renamed when whole (core's WriteExr). Rows strictly below the horizon are written as zero
/// whatever the dome holds there, as the contract requires. Throws InputError on a bad grid, an
/// rgb of the wrong size, a non-finite value in the upper hemisphere or an attribute named
/// "envmap"; ProcessingError when the file cannot be written. `compression`: core's WriteExr.
void WriteDomeExr(const std::filesystem::path& path, const Dome& dome,
                  const DomeAttributes& attributes = {},
                  ExrCompression compression = ExrCompression::kZip);

/// Reads a dome EXR. Throws InputError naming the file: unreadable, not W = 2 H (the message
/// gives both sizes), an envmap attribute other than latlong, or a non-zero value below the
/// horizon. A file without an envmap attribute is accepted.
Dome ReadDomeExr(const std::filesystem::path& path);

/// The model sky on the dome grid of height `height_px` (width 2 H): RadianceRgb at every pixel
/// centre of the upper hemisphere (the horizon row too, when H is odd), zero below. Throws
/// InputError on a bad height (< 2 or > 16384), sun direction or model.
Dome RenderModelDome(const SkyModel& model, const Eigen::Vector3d& sun_dir_enu, int height_px);

}  // namespace skydome
