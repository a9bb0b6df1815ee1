#pragma once
// The segment manifest (segment.json, CONTRACT.md), parsed and validated into typed values once,
// at the boundary: every later stage may trust what it holds.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "skydome/core/camera_intrinsics.hpp"
#include "skydome/core/geodesy.hpp"
#include "skydome/core/pose.hpp"
#include "skydome/core/time.hpp"

namespace skydome {

/// One entry of `cameras`: its calibration and how its files store values.
struct CameraSpec {
  std::string name;
  CameraIntrinsics intrinsics;
  /// Significant bits of integer images (1..16), or 32 for float images; 0 when the key is
  /// absent: the container's own depth (8 for an 8-bit file, 16 for a 16-bit one).
  int bit_depth = 0;
  std::optional<double> saturation;  ///< stored value at or above which a channel clips
  std::filesystem::path flat_field;  ///< resolved against the manifest's folder; empty: none
  std::array<double, 3> white_balance{1.0, 1.0, 1.0};  ///< gains the camera applied, R, G, B
};

/// One entry of `images`.
struct ImageEntry {
  std::string file;            ///< as written, relative to the manifest's folder
  std::filesystem::path path;  ///< resolved against the manifest's folder
  std::string camera;          ///< a key of SegmentManifest::cameras
  UtcTime time;                ///< its own `time`, or the segment's
  bool has_own_time = false;
  Pose pose;  ///< R_world_from_camera and C in ENU metres
  double exposure_s = 0;
  double gain = 1.0;
};

/// One entry of `geometry`.
struct GeometrySource {
  enum class Type { kPointCloud, kMesh };
  Type type = Type::kPointCloud;
  std::string file;            ///< as written
  std::filesystem::path path;  ///< resolved against the manifest's folder
  Crs crs;
  double height_offset_m = 0;
};

/// "point_cloud", "mesh".
std::string ToString(GeometrySource::Type type);

struct SegmentManifest {
  int version = 1;
  std::string name;
  Geodetic origin;
  UtcTime time;
  std::map<std::string, CameraSpec> cameras;
  std::vector<ImageEntry> images;
  std::vector<GeometrySource> geometry;
  std::vector<std::string> warnings;  ///< unknown keys and other things worth a look, never errors
  std::filesystem::path folder;       ///< the manifest's folder, against which paths resolve
};

/// Largest accepted distance of a camera centre from the ENU origin: beyond it a position is
/// taken for georeferenced coordinates given by mistake (positions are ENU metres).
inline constexpr double kMaxDistanceFromOrigin_m = 100e3;

struct LoadOptions {
  /// Check that every image, flat-field and geometry file exists, and that images and flat-fields
  /// have their camera's size and a storage that fits its bit_depth (reads image headers; TIFF
  /// files are decoded). Default: on.
  bool check_files = true;
};

/// Reads and validates a manifest. Every problem throws InputError with one message naming the
/// file and the key path, e.g. "segment.json: images[3].rotation_wxyz: ...". Unknown keys do not
/// throw: each gives an entry of `warnings`.
SegmentManifest LoadSegmentManifest(const std::filesystem::path& json_path,
                                    const LoadOptions& options = {});

}  // namespace skydome
