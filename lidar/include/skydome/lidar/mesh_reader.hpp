#pragma once
// One entry point for mesh files, by extension.
#include <string>

#include "skydome/lidar/triangle_mesh.hpp"

namespace skydome {

/// .gml, .citygml, .xml (CityGML through libcitygml, see citygml_reader.hpp), .obj (obj_reader.hpp),
/// .ply (through PCL). Case-insensitive extension. Degenerate triangles (zero area or a repeated
/// index) are dropped and counted in `dropped_degenerate`. Throws InputError naming the file.
TriangleMesh ReadMesh(const std::string& path);

}  // namespace skydome
