#include "skydome/lidar/geometry_summary.hpp"

#include <array>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

#include "skydome/lidar/source_to_enu.hpp"

namespace skydome {
namespace {

std::string FormatBounds(const std::vector<Eigen::Vector3d>& xyz_enu) {
  if (xyz_enu.empty()) return "empty";
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& p : xyz_enu) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  char text[160];
  std::snprintf(text, sizeof text, "east %.2f .. %.2f, north %.2f .. %.2f, up %.2f .. %.2f", lo.x(),
                hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
  return text;
}

template <typename Classes>
std::string FormatClasses(const Classes& classes) {
  std::array<std::size_t, 5> count{};
  for (const auto c : classes) ++count[static_cast<std::size_t>(c)];
  std::ostringstream out;
  const char* separator = "";
  for (std::size_t c = 0; c < count.size(); ++c) {
    if (count[c] == 0) continue;
    out << separator << ToString(static_cast<GeometryClass>(c)) << " " << count[c];
    separator = ", ";
  }
  return out.str();
}

std::string SummarisePointCloud(const GeometrySource& source, const EnuFrame& frame,
                                std::vector<std::string>& warnings) {
  const PointCloud cloud = LoadPointCloudEnu(source.path.string(), source.crs,
                                             source.height_offset_m, frame, &warnings);
  std::vector<GeometryClass> classes;
  classes.reserve(cloud.las_class.size());
  for (const auto code : cloud.las_class) classes.push_back(GeometryClassFromLasCode(code));
  std::ostringstream out;
  out << "    " << cloud.size() << " points, ENU m: " << FormatBounds(cloud.xyz) << "\n";
  out << "    classes: " << (classes.empty() ? "none in the file" : FormatClasses(classes)) << "\n";
  return out.str();
}

std::string SummariseMesh(const GeometrySource& source, const EnuFrame& frame,
                          std::vector<std::string>& warnings) {
  const TriangleMesh mesh = LoadMeshEnu(source.path.string(), source.crs, source.height_offset_m,
                                        frame, &warnings);
  std::ostringstream out;
  out << "    " << mesh.triangle_count() << " triangles, " << mesh.object_ids.size()
      << " objects, ENU m: " << FormatBounds(mesh.vertices) << "\n";
  if (!mesh.geometry_class.empty()) out << "    classes: " << FormatClasses(mesh.geometry_class) << "\n";
  return out.str();
}

}  // namespace

std::string SummariseGeometry(const SegmentManifest& manifest) {
  if (manifest.geometry.empty()) return "";
  const EnuFrame frame(manifest.origin);
  std::ostringstream out;
  out << "geometry read into ENU:\n";
  for (const GeometrySource& source : manifest.geometry) {
    std::vector<std::string> warnings;
    out << "  " << source.file << " (" << ToString(source.type) << ", crs " << source.crs.ToString()
        << ")\n";
    out << (source.type == GeometrySource::Type::kPointCloud
                ? SummarisePointCloud(source, frame, warnings)
                : SummariseMesh(source, frame, warnings));
    for (const auto& w : warnings) out << "    warning: " << w << "\n";
  }
  return out.str();
}

}  // namespace skydome
