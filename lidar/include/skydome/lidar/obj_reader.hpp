#pragma once
// Wavefront OBJ meshes, parsed by hand: `v` vertices and `f` faces (polygons fan-triangulated;
// v, v/vt, v//vn, v/vt/vn forms; negative indices count back from the last vertex); `o` and `g`
// names become object ids. Everything else (vt, vn, usemtl, s, l, p...) is ignored.
#include <string>

#include "skydome/lidar/triangle_mesh.hpp"

namespace skydome {

/// Faces before any `o`/`g` line belong to an object named after the file stem. Degenerate
/// triangles are dropped and counted in `dropped_degenerate`; surface and class are kUnknown.
/// Throws InputError naming the file and line on a malformed number, a non-finite coordinate or a
/// face index that is 0 or out of range.
TriangleMesh ReadObj(const std::string& path);

}  // namespace skydome
