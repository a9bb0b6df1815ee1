#pragma once
// Internal to geometry_fusion.cpp: how deep inside the geometry's open sky each pixel lies
// (docs/geometry_masks.md, "Switches on 48 development segments"). A wall the lidar's discs
// do not cover is labelled open sky only in a thin band beside what the scan did see; a sunlit
// cloud fills the open sky. The depth tells the two apart where the colour cannot.
#include <vector>

#include "skydome/fusion/geometry_labels.hpp"

namespace skydome::fusion_internal {

/// Chessboard distance, in pixels, from each pixel to the nearest pixel whose label is not open
/// sky: 0 on such a pixel, 1 on an open-sky pixel beside one. The image's border is no edge (the
/// sky goes on beyond it). With no such pixel at all, INT_MAX everywhere (no edge).
std::vector<int> OpenSkyDepthPx(const GeometryLabels& geometry);

}  // namespace skydome::fusion_internal
