#pragma once
// A triangle mesh in memory (a city model, an OBJ or PLY). Double coordinates, as for PointCloud.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "skydome/lidar/geometry_class.hpp"

namespace skydome {

/// The semantic surface a CityGML triangle came from.
enum class SurfaceKind : std::uint8_t { kUnknown = 0, kWall = 1, kRoof = 2, kGround = 3, kOther = 4 };

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> object_index;   ///< per triangle: index into object_ids
  std::vector<std::string> object_ids;       ///< e.g. CityGML gml:id of the building
  std::vector<SurfaceKind> surface;          ///< per triangle; kUnknown where the source has none
  std::vector<GeometryClass> geometry_class; ///< per triangle
  std::string crs_note;                      ///< CRS found in the file (srsName), "" if none
  int crs_epsg = 0;                          ///< EPSG code parsed from crs_note, 0 if none
  std::size_t dropped_degenerate = 0;        ///< triangles dropped on reading (zero area, repeated index)

  std::size_t triangle_count() const { return triangles.size(); }
};

}  // namespace skydome
