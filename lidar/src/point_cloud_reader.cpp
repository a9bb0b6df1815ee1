#include "skydome/lidar/point_cloud_reader.hpp"

#include "file_extension.hpp"
#include "pcl_readers.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/las_reader.hpp"

namespace skydome {

PointCloud ReadPointCloud(const std::string& path) {
  const std::string ext = LowerExtension(path);
  if (ext == ".las" || ext == ".laz") return ReadLas(path);
  if (ext == ".ply" || ext == ".pcd") return ReadPclPointCloud(path);
  throw InputError("point cloud '" + path + "': unknown extension '" + ext + "' (supported: .las, .ply, .pcd)");
}

}  // namespace skydome
