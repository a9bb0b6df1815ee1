#include "skydome/lidar/geometry_class.hpp"

namespace skydome {

GeometryClass GeometryClassFromLasCode(std::uint8_t las_code) {
  switch (las_code) {
    case 0:
    case 1: return GeometryClass::kUnknown;
    case 2: return GeometryClass::kGround;
    case 3:
    case 4:
    case 5: return GeometryClass::kVegetation;
    case 6: return GeometryClass::kBuilding;
    default: return GeometryClass::kOther;
  }
}

std::string ToString(GeometryClass c) {
  switch (c) {
    case GeometryClass::kUnknown: return "unknown";
    case GeometryClass::kBuilding: return "building";
    case GeometryClass::kVegetation: return "vegetation";
    case GeometryClass::kGround: return "ground";
    case GeometryClass::kOther: return "other";
  }
  return "unknown";
}

}  // namespace skydome
