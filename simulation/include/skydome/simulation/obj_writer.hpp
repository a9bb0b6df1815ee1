#pragma once
// Wavefront OBJ output of the given city model and of any triangle mesh, ENU metres (a manifest
// gives them `"crs": "enu"`). One `o <id>` group per building or object; faces 1-based.
#include <string>

#include "skydome/lidar/triangle_mesh.hpp"
#include "skydome/simulation/given_geometry.hpp"

namespace skydome {

/// Each LoD2 polygon as one face. Throws InputError naming the file if it cannot be written.
void WriteCityModelObj(const std::string& path, const GivenCityModel& model);

/// Every triangle, grouped by object id. Throws InputError naming the file if it cannot be written.
void WriteMeshObj(const std::string& path, const TriangleMesh& mesh);

}  // namespace skydome
