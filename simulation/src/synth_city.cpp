// A user's city model in the synthetic world.
#include "synth_city.hpp"

#include "skydome/core/error.hpp"
#include "skydome/lidar/mesh_reader.hpp"
#include "skydome/lidar/source_to_enu.hpp"

namespace skydome::synth {

UserCity LoadUserCity(const std::filesystem::path& file, const EnuFrame& frame) {
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError("--city " + file.string() + ": no such file");
  }
  const TriangleMesh raw = ReadMesh(file.string());
  UserCity city;
  if (raw.crs_epsg != 0) {
    const auto crs = CrsFromEpsg(raw.crs_epsg);
    if (!crs) {
      throw InputError("--city " + file.string() + ": EPSG:" + std::to_string(raw.crs_epsg) +
                       " is not a CRS of the contract (enu, ecef, wgs84, utm, lambert93)");
    }
    city.crs = *crs;
  }
  city.mesh_enu = LoadMeshEnu(file.string(), city.crs, 0.0, frame);
  // An OBJ or PLY carries no classes: a city model's unclassified triangles are its buildings.
  for (auto& c : city.mesh_enu.geometry_class)
    if (c == GeometryClass::kUnknown) c = GeometryClass::kBuilding;
  return city;
}

}  // namespace skydome::synth
