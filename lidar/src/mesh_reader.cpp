#include "skydome/lidar/mesh_reader.hpp"

#include "file_extension.hpp"
#include "pcl_readers.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/citygml_reader.hpp"
#include "skydome/lidar/obj_reader.hpp"

namespace skydome {

TriangleMesh ReadMesh(const std::string& path) {
  const std::string ext = LowerExtension(path);
  if (ext == ".gml" || ext == ".citygml" || ext == ".xml") return ReadCityGml(path);
  if (ext == ".obj") return ReadObj(path);
  if (ext == ".ply") return ReadPlyMesh(path);
  throw InputError("mesh '" + path + "': unknown extension '" + ext + "' (supported: .gml, .citygml, .xml, .obj, .ply)");
}

}  // namespace skydome
