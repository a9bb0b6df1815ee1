#pragma once
// One entry point for point cloud files, by extension.
#include <string>

#include "skydome/lidar/point_cloud.hpp"

namespace skydome {

/// .las (LAS 1.0-1.4, see las_reader.hpp), .laz (refused: compressed LAS is not supported),
/// .ply and .pcd (through PCL; coordinates in the file's precision, normals when present).
/// The extension is matched case-insensitively. Throws InputError naming the file on an unknown
/// extension or any problem of the reader.
PointCloud ReadPointCloud(const std::string& path);

}  // namespace skydome
