#pragma once
// The PLY and PCD readers that go through PCL, kept behind this internal header so that only
// pcl_readers.cpp compiles PCL's headers.
#include <string>

#include "skydome/lidar/point_cloud.hpp"
#include "skydome/lidar/triangle_mesh.hpp"

namespace skydome {

/// A PCD or PLY point cloud (by extension). x, y, z are read in the file's own precision
/// (doubles stay doubles); normal_x/y/z become `normals` when all three are present; points with a
/// non-finite coordinate (PCL's marker for "no return") are dropped and counted. A
/// `classification` and an `intensity` field (PDAL's names) fill las_class and intensity.
PointCloud ReadPclPointCloud(const std::string& path);

/// A PLY mesh: vertices and faces (polygons fan-triangulated), one object named after the file
/// stem, degenerate triangles dropped and counted.
TriangleMesh ReadPlyMesh(const std::string& path);

}  // namespace skydome
