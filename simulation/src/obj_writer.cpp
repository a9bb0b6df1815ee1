#include "skydome/simulation/obj_writer.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <vector>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

std::ofstream Open(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError("OBJ file '" + path + "': cannot be written");
  return out;
}

void Vertex(std::ofstream& out, const Eigen::Vector3d& v) {
  char line[128];
  std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", v.x(), v.y(), v.z());
  out << line;
}

void Finish(std::ofstream& out, const std::string& path) {
  out.flush();
  if (!out) throw InputError("OBJ file '" + path + "': write failed");
}

}  // namespace

void WriteCityModelObj(const std::string& path, const GivenCityModel& model) {
  std::ofstream out = Open(path);
  out << "# skydome synthetic LoD2 city model, ENU metres\n";
  std::size_t next = 1;
  for (const Lod2Building& b : model.buildings) {
    out << "o " << b.id << "\n";
    for (const Lod2Polygon& p : b.polygons) {
      for (const auto& v : p.ring_enu) Vertex(out, v);
      out << "f";
      for (std::size_t k = 0; k < p.ring_enu.size(); ++k) out << ' ' << next + k;
      out << "\n";
      next += p.ring_enu.size();
    }
  }
  Finish(out, path);
}

void WriteMeshObj(const std::string& path, const TriangleMesh& mesh) {
  std::ofstream out = Open(path);
  out << "# skydome triangle mesh, ENU metres\n";
  for (const auto& v : mesh.vertices) Vertex(out, v);
  std::map<std::uint32_t, std::vector<std::size_t>> by_object;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    by_object[t < mesh.object_index.size() ? mesh.object_index[t] : 0].push_back(t);
  for (const auto& [object, triangles] : by_object) {
    out << "o " << (object < mesh.object_ids.size() ? mesh.object_ids[object] : "object_" + std::to_string(object))
        << "\n";
    for (auto t : triangles) {
      const auto& tri = mesh.triangles[t];
      out << "f " << tri[0] + 1 << ' ' << tri[1] + 1 << ' ' << tri[2] + 1 << "\n";
    }
  }
  Finish(out, path);
}

}  // namespace skydome
