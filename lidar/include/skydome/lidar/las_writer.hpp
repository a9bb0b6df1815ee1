#pragma once
// LAS 1.4 writer, point format 6 (the format the synthetic generator and tests need).
#include <Eigen/Core>
#include <optional>
#include <string>

#include "skydome/lidar/point_cloud.hpp"

namespace skydome {

struct LasWriteOptions {
  /// Coordinate resolution per axis, metres. Default 1 mm.
  Eigen::Vector3d scale = Eigen::Vector3d::Constant(0.001);
  /// Offset per axis; default: the cloud's minimum, rounded down to a whole metre (keeps the
  /// stored integers small and the header readable).
  std::optional<Eigen::Vector3d> offset;
  /// OGC WKT text for the CRS; when non-empty an OGC WKT VLR (LASF_Projection, 2112) is written
  /// and the WKT bit of the global encoding is set.
  std::string wkt;
  std::string generating_software = "skydome";
};

/// Writes `cloud` as LAS 1.4 point format 6. Uses the cloud's las_class, intensity, return
/// numbers, GPS time and scan angle where present (class 0, return 1 of 1, zero otherwise).
/// Throws InputError if the file cannot be written, a scale is not positive, a coordinate is not
/// finite or does not fit the 32-bit integer at the scale and offset.
void WriteLas(const std::string& path, const PointCloud& cloud, const LasWriteOptions& options = {});

}  // namespace skydome
