#include "skydome/simulation/materials.hpp"

namespace skydome {

GeometryClass ClassOf(MaterialKind kind) {
  switch (kind) {
    case MaterialKind::kWall:
    case MaterialKind::kWindow:
    case MaterialKind::kRoof:
      return GeometryClass::kBuilding;
    case MaterialKind::kRoad:
    case MaterialKind::kSidewalk:
      return GeometryClass::kGround;
    case MaterialKind::kTrunk:
    case MaterialKind::kLeaf:
      return GeometryClass::kVegetation;
    case MaterialKind::kCar:
    case MaterialKind::kPole:
    case MaterialKind::kCable:
    case MaterialKind::kCrane:
      return GeometryClass::kOther;
  }
  return GeometryClass::kUnknown;
}

std::uint8_t LasCodeOf(MaterialKind kind) {
  switch (ClassOf(kind)) {
    case GeometryClass::kGround:
      return 2;
    case GeometryClass::kVegetation:
      return 5;
    case GeometryClass::kBuilding:
      return 6;
    default:
      return 1;
  }
}

bool ReturnsLidar(MaterialKind kind) { return kind != MaterialKind::kWindow; }

std::string ToString(MaterialKind kind) {
  switch (kind) {
    case MaterialKind::kWall:
      return "wall";
    case MaterialKind::kWindow:
      return "window";
    case MaterialKind::kRoof:
      return "roof";
    case MaterialKind::kRoad:
      return "road";
    case MaterialKind::kSidewalk:
      return "sidewalk";
    case MaterialKind::kCar:
      return "car";
    case MaterialKind::kPole:
      return "pole";
    case MaterialKind::kCable:
      return "cable";
    case MaterialKind::kCrane:
      return "crane";
    case MaterialKind::kTrunk:
      return "trunk";
    case MaterialKind::kLeaf:
      return "leaf";
  }
  return "unknown";
}

}  // namespace skydome
