#pragma once
// The given geometry of a synthetic segment on disk, as a manifest's `geometry` lists it: the LoD2
// city model as CityGML (georeferenced) and OBJ (ENU), the lidar as LAS 1.4 format 6 and PLY (ENU).
#include <string>
#include <vector>

#include "skydome/core/geodesy.hpp"
#include "skydome/lidar/point_cloud.hpp"
#include "skydome/simulation/given_geometry.hpp"

namespace skydome {

struct GivenGeometryFile {
  std::string type;      ///< "mesh" or "point_cloud" (the manifest's geometry type)
  std::string file;      ///< relative to the output folder
  std::string crs;       ///< the manifest's crs text ("lambert93", "utm:31N", "enu")
  bool primary = false;  ///< the manifest lists the primary ones; the others hold the same data
};

/// Writes city/lod2.gml (in `city_crs`), city/lod2.obj, lidar/segment.las and lidar/segment.ply
/// under `out_dir` (folders created), each to a temporary name renamed when whole. The returned
/// primary entries are the CityGML and the LAS. Throws InputError naming the file on failure.
std::vector<GivenGeometryFile> WriteGivenGeometryFiles(const std::string& out_dir, const GivenCityModel& model,
                                                       const PointCloud& lidar_enu, const EnuFrame& frame,
                                                       const Crs& city_crs = Crs::Parse("lambert93"));

}  // namespace skydome
