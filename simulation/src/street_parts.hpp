#pragma once
// The parts of BuildStreetScene, each in the street frame (x = across, y = along, z = up).
#include "skydome/simulation/street_scene.hpp"
#include "street_mesh_builder.hpp"
#include "street_random.hpp"

namespace skydome {

/// Street-frame extent of a building: x in [x0, x1], y in [y0, y1].
struct BuildingBox {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};
BuildingBox StreetBox(const Building& b);

/// Walls with their window grid, the roof (flat or gabled), balconies, chimneys, roof boxes.
void AddBuildingMesh(StreetMeshBuilder& builder, const Building& building, const StreetSceneOptions& options,
                     street_random::Rng& rng);

/// Road, sidewalks and the ground around the block (and the cross street).
void AddGround(StreetMeshBuilder& builder, const StreetSceneOptions& options);
/// Street trees (trunks and leaf-quad crowns); fills scene.trees in the street frame.
void AddTrees(StreetMeshBuilder& builder, StreetScene& scene, street_random::Rng& rng);
void AddCars(StreetMeshBuilder& builder, const StreetSceneOptions& options, street_random::Rng& rng);
void AddLampPosts(StreetMeshBuilder& builder, const StreetSceneOptions& options);
void AddCables(StreetMeshBuilder& builder, const StreetSceneOptions& options, street_random::Rng& rng);
void AddCrane(StreetMeshBuilder& builder, const StreetSceneOptions& options);

/// True when along coordinate y lies in the cross street (when there is one), with a margin.
bool InCrossStreet(const StreetSceneOptions& options, double y, double margin_m);

}  // namespace skydome
