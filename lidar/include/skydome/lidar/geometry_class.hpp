#pragma once
#include <cstdint>
#include <string>

namespace skydome {

/// What a piece of geometry is, as masks need it. Stored per primitive in the ray-casting scene.
enum class GeometryClass : std::uint8_t {
  kUnknown = 0,
  kBuilding = 1,
  kVegetation = 2,
  kGround = 3,
  kOther = 4,
};

/// ASPRS LAS classification code to a class: 2 ground, 3-5 vegetation, 6 building, 0/1 unknown,
/// anything else other.
GeometryClass GeometryClassFromLasCode(std::uint8_t las_code);

std::string ToString(GeometryClass c);

}  // namespace skydome
