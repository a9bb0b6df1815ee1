#pragma once
// Every geometry source into the world (ENU) frame, in double, per its manifest `crs` and
// `height_offset` (CONTRACT.md). The manifest's crs wins over the file's; a disagreement is a
// warning. A source whose data lands far from the origin is an error that says which CRS the
// numbers probably are in.
#include <optional>
#include <string>
#include <vector>

#include "skydome/core/geodesy.hpp"
#include "skydome/lidar/point_cloud.hpp"
#include "skydome/lidar/triangle_mesh.hpp"

namespace skydome {

struct SourceEnuOptions {
  /// A source whose ENU centroid lies farther than this from the origin is an InputError: a
  /// street scene is a few hundred metres across, so this is a wrong crs or origin. Default 5 km.
  double max_centroid_distance_m = 5000.0;
};

/// The contract's CRS for an EPSG code: 4978 ecef; 4326, 4979 wgs84; 32601-32660 and
/// 25828-25838 UTM north (WGS84 / ETRS89), 32701-32760 UTM south; 2154 lambert93. nullopt otherwise.
std::optional<Crs> CrsFromEpsg(int epsg);

/// Reads `path` (ReadPointCloud) and converts it to ENU with EnuFromCrs. Normals are carried
/// through the same conversion (differentiated along the normal); for wgs84 sources, whose x/y are
/// degrees, they are dropped with a warning. Warnings (file CRS differs from `crs`, CRS not
/// known) are appended to `warnings` when given. Throws InputError naming the file, the distance
/// and the CRS that fits the numbers best when the centroid is beyond the options' distance, or
/// when the coordinates are outside `crs`'s domain.
PointCloud LoadPointCloudEnu(const std::string& path, const Crs& crs, double height_offset_m, const EnuFrame& frame,
                             std::vector<std::string>* warnings = nullptr, const SourceEnuOptions& options = {});

/// Reads `path` (ReadMesh) and converts its vertices to ENU, same rules.
TriangleMesh LoadMeshEnu(const std::string& path, const Crs& crs, double height_offset_m, const EnuFrame& frame,
                         std::vector<std::string>* warnings = nullptr, const SourceEnuOptions& options = {});

/// The in-memory step of the two above: converts `xyz` (in place) from `crs` to ENU and checks
/// the centroid. `source` names the data in messages; `file_epsg` (0 if none) is what the file
/// says, for the warning and the suggestion. On an error `xyz` is left as it was.
void ConvertToEnu(const std::string& source, std::vector<Eigen::Vector3d>& xyz, const Crs& crs, double height_offset_m,
                  const EnuFrame& frame, int file_epsg, std::vector<std::string>* warnings,
                  const SourceEnuOptions& options = {});

}  // namespace skydome
