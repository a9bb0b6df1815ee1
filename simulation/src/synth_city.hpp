#pragma once
// Internal to segment_synthesizer.cpp: a user's city model (--city) in place of the procedural
// buildings.
#include <filesystem>
#include <string>

#include "skydome/core/geodesy.hpp"
#include "skydome/lidar/triangle_mesh.hpp"
#include "skydome/simulation/street_scene.hpp"

namespace skydome::synth {

struct UserCity {
  TriangleMesh mesh_enu;  ///< its triangles in the segment's ENU frame
  Crs crs;                ///< what the file is in (from its srsName; enu when it names none)
  std::size_t buildings_near = 0;
};

/// Reads the model (ReadMesh), converts it to ENU (LoadMeshEnu) and counts the buildings with a
/// vertex within `radius_m` (horizontally) of the street's centre line segment [-half, +half] m.
/// Throws InputError naming the file when it is missing or unreadable, or has no building near.
UserCity LoadUserCity(const std::filesystem::path& file, const EnuFrame& frame, const StreetScene& scene,
                      double half_length_m, double radius_m);

/// Removes the procedural buildings (walls, windows, roofs) from `scene` and adds the city's
/// triangles (walls grey, roofs darker). `scene.buildings` becomes empty.
void ReplaceBuildings(StreetScene& scene, const TriangleMesh& city_enu);

}  // namespace skydome::synth
