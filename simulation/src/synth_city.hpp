#pragma once
// Internal to segment_synthesizer.cpp: a user's city model (--city) in place of the procedural
// buildings.
#include <filesystem>
#include <string>

#include "skydome/core/geodesy.hpp"
#include "skydome/lidar/triangle_mesh.hpp"

namespace skydome::synth {

struct UserCity {
  TriangleMesh mesh_enu;  ///< its triangles in the segment's ENU frame
  Crs crs;                ///< what the file is in (from its srsName; enu when it names none)
};

/// Reads the model (ReadMesh) and converts it to ENU (LoadMeshEnu) in the CRS its srsName
/// names (enu when none); unclassified triangles (OBJ, PLY) become buildings. Throws InputError
/// naming the file when it is missing, unreadable, or in a CRS the contract does not know.
UserCity LoadUserCity(const std::filesystem::path& file, const EnuFrame& frame);

}  // namespace skydome::synth
