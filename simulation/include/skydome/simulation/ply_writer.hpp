#pragma once
// Point clouds as binary little-endian PLY, readable by PCL: x y z (double), intensity (ushort),
// classification (uchar), gps_time (double); the last three only when the cloud has them.
#include <string>

#include "skydome/lidar/point_cloud.hpp"

namespace skydome {

/// Throws InputError naming the file if it cannot be written, or when an attribute array has a
/// size other than the point count (and is not empty).
void WritePly(const std::string& path, const PointCloud& cloud);

}  // namespace skydome
