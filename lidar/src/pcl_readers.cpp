#include "pcl_readers.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/PolygonMesh.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "file_extension.hpp"
#include "mesh_builder.hpp"
#include "skydome/core/error.hpp"

namespace skydome {
namespace {

/// Reads one named scalar field of a PCLPointCloud2 as double, whatever its stored type.
class FieldReader {
 public:
  static std::optional<FieldReader> Find(const pcl::PCLPointCloud2& cloud, const std::string& name) {
    for (const auto& f : cloud.fields) {
      if (f.name == name) return FieldReader(cloud, f);
    }
    return std::nullopt;
  }

  double operator()(std::size_t point) const {
    const std::uint8_t* p = cloud_->data.data() + point * cloud_->point_step + offset_;
    switch (datatype_) {
      case pcl::PCLPointField::INT8: return Get<std::int8_t>(p);
      case pcl::PCLPointField::UINT8: return Get<std::uint8_t>(p);
      case pcl::PCLPointField::INT16: return Get<std::int16_t>(p);
      case pcl::PCLPointField::UINT16: return Get<std::uint16_t>(p);
      case pcl::PCLPointField::INT32: return Get<std::int32_t>(p);
      case pcl::PCLPointField::UINT32: return Get<std::uint32_t>(p);
      case pcl::PCLPointField::FLOAT32: return Get<float>(p);
      case pcl::PCLPointField::FLOAT64: return Get<double>(p);
      default: return std::numeric_limits<double>::quiet_NaN();
    }
  }

 private:
  FieldReader(const pcl::PCLPointCloud2& cloud, const pcl::PCLPointField& field)
      : cloud_(&cloud), offset_(field.offset), datatype_(field.datatype) {}

  template <typename T>
  static double Get(const std::uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  }

  const pcl::PCLPointCloud2* cloud_;
  std::uint32_t offset_;
  std::uint8_t datatype_;
};

template <typename T>
T ClampTo(double v) {
  if (!std::isfinite(v) || v <= 0) return 0;
  return static_cast<T>(std::min(v, static_cast<double>(std::numeric_limits<T>::max())));
}

struct XyzFields {
  FieldReader x, y, z;
};

XyzFields RequireXyz(const pcl::PCLPointCloud2& cloud, const std::string& path) {
  auto x = FieldReader::Find(cloud, "x");
  auto y = FieldReader::Find(cloud, "y");
  auto z = FieldReader::Find(cloud, "z");
  if (!x || !y || !z) throw InputError("point file '" + path + "': no x, y, z fields");
  return {*x, *y, *z};
}

void CheckLayout(const pcl::PCLPointCloud2& cloud, const std::string& path) {
  const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (cloud.data.size() < n * cloud.point_step) {
    throw InputError("point file '" + path + "': " + std::to_string(n) + " points declared but only " +
                     std::to_string(cloud.data.size()) + " bytes of data read");
  }
}

/// PCL's readers mostly return -1, but some paths throw (pcl::IOException, std::bad_alloc on a
/// header that promises too much): all of it is bad input here.
template <typename F>
int Guarded(const std::string& path, F&& load) {
  try {
    return load();
  } catch (const std::exception& e) {
    throw InputError("'" + path + "': PCL cannot read it (" + e.what() + ")");
  }
}

/// What a PLY or PCD header promises: the point count and the fewest bytes its data can take.
struct DeclaredData {
  std::uint64_t points = 0;
  std::uint64_t min_bytes_per_point = 0;
  std::uint64_t header_bytes = 0;
};

std::uint64_t PlyTypeBytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "double" || type == "float64" || type == "int64" || type == "uint64") return 8;
  return 4;
}

/// Reads the header by hand, so that a header promising 1e8 points that the file cannot hold is
/// refused before PCL allocates (and zeroes) gigabytes for them. ASCII data needs at least two
/// bytes ("0 ") per value.
std::optional<DeclaredData> ReadDeclaredData(const std::string& path, const std::string& ext) {
  std::ifstream in(path, std::ios::binary);
  DeclaredData d;
  std::string line;
  bool binary = false, in_vertex = false;
  std::uint64_t values = 0, bytes = 0;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (ext == ".ply") {
      if (key == "format") { std::string f; words >> f; binary = f != "ascii"; }
      if (key == "element") { std::string name; words >> name; in_vertex = name == "vertex"; if (in_vertex) words >> d.points; }
      if (key == "property" && in_vertex) { std::string type; words >> type; if (type != "list") { ++values; bytes += PlyTypeBytes(type); } }
      if (key == "end_header") break;
    } else {
      if (key == "SIZE") { std::uint64_t b; bytes = 0; while (words >> b) bytes += b; }
      if (key == "COUNT") { std::uint64_t c; values = 0; while (words >> c) values += c; }
      if (key == "POINTS") words >> d.points;
      if (key == "DATA") { std::string f; words >> f; binary = f != "ascii"; break; }
    }
  }
  if (!in) return std::nullopt;  // let PCL report the malformed header
  d.header_bytes = static_cast<std::uint64_t>(in.tellg());
  d.min_bytes_per_point = binary ? bytes : 2 * values;
  return d;
}

void CheckDeclaredSize(const std::string& path, const std::string& ext) {
  const auto declared = ReadDeclaredData(path, ext);
  if (!declared || declared->min_bytes_per_point == 0) return;
  const std::uint64_t file_bytes = std::filesystem::file_size(path);
  const std::uint64_t available = file_bytes - std::min(file_bytes, declared->header_bytes);
  if (declared->points > available / declared->min_bytes_per_point) {
    throw InputError("point file '" + path + "': the header declares " + std::to_string(declared->points) +
                     " points, but the file holds " + std::to_string(available) +
                     " bytes of data, room for at most " +
                     std::to_string(available / declared->min_bytes_per_point));
  }
}

pcl::PCLPointCloud2 LoadCloud(const std::string& path, const std::string& ext) {
  if (!std::filesystem::is_regular_file(path)) throw InputError("point file '" + path + "': cannot be opened");
  CheckDeclaredSize(path, ext);
  pcl::PCLPointCloud2 cloud;
  const int rc = Guarded(path, [&] { return ext == ".pcd" ? pcl::io::loadPCDFile(path, cloud) : pcl::io::loadPLYFile(path, cloud); });
  if (rc < 0) throw InputError("point file '" + path + "': PCL cannot parse it as " + ext.substr(1));
  CheckLayout(cloud, path);
  return cloud;
}

}  // namespace

PointCloud ReadPclPointCloud(const std::string& path) {
  const std::string ext = LowerExtension(path);
  const pcl::PCLPointCloud2 cloud = LoadCloud(path, ext);
  const XyzFields xyz = RequireXyz(cloud, path);
  const auto nx = FieldReader::Find(cloud, "normal_x");
  const auto ny = FieldReader::Find(cloud, "normal_y");
  const auto nz = FieldReader::Find(cloud, "normal_z");
  const bool with_normals = nx && ny && nz;
  // PDAL writes LAS attributes under these names; keep them when present.
  auto classification = FieldReader::Find(cloud, "classification");
  if (!classification) classification = FieldReader::Find(cloud, "Classification");
  auto intensity = FieldReader::Find(cloud, "intensity");
  if (!intensity) intensity = FieldReader::Find(cloud, "Intensity");

  PointCloud out;
  const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
  out.xyz.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p(xyz.x(i), xyz.y(i), xyz.z(i));
    if (!p.allFinite()) {
      ++out.dropped_non_finite;
      continue;
    }
    out.xyz.push_back(p);
    if (classification) out.las_class.push_back(ClampTo<std::uint8_t>((*classification)(i)));
    if (intensity) out.intensity.push_back(ClampTo<std::uint16_t>((*intensity)(i)));
    if (!with_normals) continue;
    Eigen::Vector3f normal(static_cast<float>((*nx)(i)), static_cast<float>((*ny)(i)), static_cast<float>((*nz)(i)));
    const float length = normal.norm();
    // A missing or broken normal becomes zero rather than NaN: the point itself is still valid.
    out.normals.push_back(std::isfinite(length) && length > 0 ? Eigen::Vector3f(normal / length) : Eigen::Vector3f::Zero());
  }
  return out;
}

TriangleMesh ReadPlyMesh(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError("PLY file '" + path + "': cannot be opened");
  pcl::PolygonMesh ply;
  if (Guarded(path, [&] { return pcl::io::loadPLYFile(path, ply); }) < 0) throw InputError("PLY file '" + path + "': PCL cannot parse it");
  CheckLayout(ply.cloud, path);
  const XyzFields xyz = RequireXyz(ply.cloud, path);

  MeshBuilder builder;
  const std::size_t n = static_cast<std::size_t>(ply.cloud.width) * ply.cloud.height;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p(xyz.x(i), xyz.y(i), xyz.z(i));
    if (!p.allFinite()) throw InputError("PLY file '" + path + "': vertex " + std::to_string(i) + " is not finite");
    builder.AddVertex(p);
  }
  const std::uint32_t object = builder.Object(std::filesystem::path(path).stem().string());
  for (std::size_t f = 0; f < ply.polygons.size(); ++f) {
    const auto& face = ply.polygons[f].vertices;
    for (const auto index : face) {
      const auto wide = static_cast<long long>(index);
      if (wide < 0 || static_cast<std::size_t>(wide) >= n) {
        throw InputError("PLY file '" + path + "': face " + std::to_string(f) + " uses vertex " +
                         std::to_string(index) + " of " + std::to_string(n));
      }
    }
    builder.AddPolygon(std::vector<std::uint32_t>(face.begin(), face.end()), object, SurfaceKind::kUnknown,
                       GeometryClass::kUnknown);
  }
  TriangleMesh mesh = builder.Take();
  if (mesh.triangles.empty() && mesh.dropped_degenerate == 0) {
    throw InputError("PLY file '" + path + "': no faces (a point cloud? give it as a point_cloud source)");
  }
  return mesh;
}

}  // namespace skydome
