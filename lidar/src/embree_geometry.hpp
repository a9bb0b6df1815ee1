#pragma once
// Embree geometries built from validated inputs: float(p - local_origin) vertices, index and
// normal buffers. Private to lidar/src.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string_view>

#include "embree_scene.hpp"
#include "skydome/lidar/triangle_mesh.hpp"

namespace skydome {

/// A committed-ready triangle geometry; `degenerate` gets the count of zero-area triangles in the
/// stored floats. Throws ProcessingError if Embree cannot allocate the buffers.
RTCGeometry NewTriangleGeometry(RayScene::Impl& impl, const TriangleMesh& mesh,
                                const Eigen::Vector3d& origin_enu, std::string_view source,
                                std::size_t& degenerate);

/// A disc geometry: view-facing when `normals` is empty, oriented (normals normalised) otherwise.
RTCGeometry NewDiscGeometry(RayScene::Impl& impl, std::span<const Eigen::Vector3d> centres_enu,
                            std::span<const float> radii_m,
                            std::span<const Eigen::Vector3f> normals,
                            const Eigen::Vector3d& origin_enu, std::string_view source);

}  // namespace skydome
