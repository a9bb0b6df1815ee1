#pragma once
// The materials of the synthetic street world: what each surface is made of, as the renderer
// (albedo, a specular flag for windows that mirror the sky), the lidar (returns or not, LAS code)
// and the masks (GeometryClass) need it.
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "skydome/lidar/geometry_class.hpp"

namespace skydome {

enum class MaterialKind : std::uint8_t {
  kWall,      ///< facades, gable ends, window reveals, balconies
  kWindow,    ///< glass: a specular mirror of the sky; no lidar return
  kRoof,      ///< roof surfaces, chimneys, roof furniture
  kRoad,      ///< asphalt
  kSidewalk,  ///< pavement and the ground around the blocks
  kCar,
  kPole,   ///< lamp posts
  kCable,  ///< overhead cables across the street
  kCrane,  ///< a construction crane behind the block
  kTrunk,  ///< tree trunks
  kLeaf,   ///< the small quads of a tree crown
};

struct MaterialInfo {
  std::string name;
  MaterialKind kind = MaterialKind::kWall;
  Eigen::Vector3f albedo_rgb = Eigen::Vector3f::Constant(0.5f);  ///< diffuse reflectance, linear
  bool specular = false;  ///< a mirror (windows): the renderer reflects the sky along it
};

/// The mask class of a kind: walls, windows and roofs kBuilding; road and sidewalk kGround;
/// trunk and leaves kVegetation; cars, poles, cables and the crane kOther.
GeometryClass ClassOf(MaterialKind kind);

/// The ASPRS LAS code a lidar return from this kind gets: 2 ground, 5 high vegetation,
/// 6 building, 1 unclassified (cars, poles, cables, crane).
std::uint8_t LasCodeOf(MaterialKind kind);

/// False for glass (the pulse passes or is mirrored away: no return), true otherwise.
bool ReturnsLidar(MaterialKind kind);

std::string ToString(MaterialKind kind);

}  // namespace skydome
