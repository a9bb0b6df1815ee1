#pragma once
// Thinning of a lidar cloud to one point per cubic voxel, a knob that trades accuracy for speed
// (issue 7, docs/performance.md): fewer points make fewer, larger discs (their radius follows the
// spacing of the thinned cloud, lidar/point_discs.hpp), so the neighbour searches, the BVH build
// and the casting cost less, while thin objects (a post, a cable) and crowns get coarser.
#include <cstddef>
#include <string_view>

#include "skydome/lidar/point_cloud.hpp"

namespace skydome {

/// The largest voxel edge accepted, metres: beyond it a disc (radius capped at
/// PointDiscOptions::max_radius_m, 0.6 m) could no longer close the gap between two voxels.
inline constexpr double kMaxThinVoxelM = 1.0;

/// One point per occupied voxel of edge `voxel_m` metres, the voxels aligned to multiples of
/// voxel_m in the cloud's frame (voxel (i, j, k) holds [i v, (i + 1) v) x ...): the point nearest
/// the voxel's centre (ties: the lower index), with every attribute it has (class, intensity,
/// ...), in cloud order. Deterministic, whatever the threads. voxel_m == 0 returns the cloud
/// unchanged. Throws InputError naming `source` when voxel_m is not finite, negative or above
/// kMaxThinVoxelM, on a non-finite coordinate, or when the cloud spans more than 2^21 voxels
/// along an axis (21 km at 1 cm).
PointCloud ThinToVoxels(const PointCloud& cloud, double voxel_m, std::string_view source = "point cloud");

}  // namespace skydome
