#include "skydome/simulation/given_geometry_files.hpp"

#include <filesystem>
#include <functional>

#include "skydome/core/error.hpp"
#include "skydome/lidar/las_writer.hpp"
#include "skydome/simulation/citygml_writer.hpp"
#include "skydome/simulation/obj_writer.hpp"
#include "skydome/simulation/ply_writer.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;

/// Writes through `write` to "<path>.partial", then renames: no half-written file under the name.
void WriteWhole(const fs::path& path, const std::function<void(const std::string&)>& write) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) throw InputError("folder '" + path.parent_path().string() + "': cannot be created (" + ec.message() + ")");
  const fs::path partial = path.string() + ".partial";
  write(partial.string());
  fs::rename(partial, path, ec);
  if (ec) throw InputError("file '" + path.string() + "': cannot be renamed into place (" + ec.message() + ")");
}

}  // namespace

std::vector<GivenGeometryFile> WriteGivenGeometryFiles(const std::string& out_dir, const GivenCityModel& model,
                                                       const PointCloud& lidar_enu, const EnuFrame& frame,
                                                       const Crs& city_crs) {
  const fs::path root(out_dir);
  WriteWhole(root / "city/lod2.gml", [&](const std::string& p) { WriteCityGml(p, model, frame, city_crs); });
  WriteWhole(root / "city/lod2.obj", [&](const std::string& p) { WriteCityModelObj(p, model); });
  WriteWhole(root / "lidar/segment.las", [&](const std::string& p) { WriteLas(p, lidar_enu); });
  WriteWhole(root / "lidar/segment.ply", [&](const std::string& p) { WritePly(p, lidar_enu); });
  return {{"mesh", "city/lod2.gml", city_crs.ToString(), true},
          {"point_cloud", "lidar/segment.las", "enu", true},
          {"mesh", "city/lod2.obj", "enu", false},
          {"point_cloud", "lidar/segment.ply", "enu", false}};
}

}  // namespace skydome
