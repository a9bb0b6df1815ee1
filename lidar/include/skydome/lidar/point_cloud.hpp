#pragma once
// A lidar point cloud in memory. Coordinates are double: in the source CRS as read, in ENU metres
// once converted (see source_to_enu.hpp).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "skydome/lidar/geometry_class.hpp"

namespace skydome {

struct PointCloud {
  std::vector<Eigen::Vector3d> xyz;           ///< metres (or degrees for wgs84 x/y) per `crs_note`
  std::vector<std::uint8_t> las_class;        ///< ASPRS code per point; empty when the source has none
  std::vector<Eigen::Vector3f> normals;       ///< optional, unit; empty when absent
  std::string crs_note;                       ///< CRS found in the file (GeoKeys/WKT), "" if none

  // Per-point LAS attributes: each is either empty (source has none) or one entry per point.
  std::vector<std::uint16_t> intensity;       ///< LAS intensity, raw
  std::vector<std::uint8_t> return_number;    ///< 1-based LAS return number
  std::vector<std::uint8_t> number_of_returns;
  std::vector<double> gps_time_s;             ///< LAS GPS time (formats 1, 3-10)
  std::vector<float> scan_angle_deg;          ///< LAS scan angle, degrees (rank for 0-5, 0.006 deg steps for 6-10)

  int crs_epsg = 0;                           ///< EPSG code from the file's GeoKeys or WKT, 0 if none
  std::size_t dropped_non_finite = 0;         ///< PLY/PCD points with a NaN coordinate, dropped on reading

  std::size_t size() const { return xyz.size(); }
  bool has_classes() const { return !las_class.empty(); }
};

}  // namespace skydome
