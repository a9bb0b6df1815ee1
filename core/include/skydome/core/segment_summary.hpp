#pragma once
// A human-readable summary of a validated segment (what `skydome info` prints).
#include <string>

#include "skydome/core/segment_manifest.hpp"

namespace skydome {

/// Name, origin, time, cameras (model, size, bit depth, flat-field), images per camera, time
/// span, trajectory length and bounding box of the camera centres, geometry sources, warnings.
/// Several lines, each ending in '\n'.
std::string SummariseSegment(const SegmentManifest& manifest);

}  // namespace skydome
