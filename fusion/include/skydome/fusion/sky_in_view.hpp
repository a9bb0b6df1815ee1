#pragma once
// Whether an image can see any sky at all, decided before its geometry rays are cast: an image
// whose every ray points below the horizon, or whose camera sits inside the geometry, needs no
// rays (its mask is then the colour mask, as ComputeGeometryLabels would give it after casting).
// The saving `skydome run --cast-skyless-images` turns off (docs/performance.md).
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string>

#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/fusion/geometry_scene.hpp"

namespace skydome {

struct SkyInView {
  bool possible = true;  ///< false: no sky can be in view
  std::string why;       ///< when not possible: which test said so
  std::size_t probe_rays = 0;
};

/// `rays_world`: the image's unit rays in ENU, row-major, NaN where the camera has none. Sky is
/// impossible when no ray is at or above `horizon_deg`, or when the camera at `c_world` is
/// inside the geometry: the up ray crosses a city mesh an odd number of times, or more than
/// `options.inside_hit_share` of a sparse grid of at most 24 x 18 rays above the horizon hits
/// within `options.inside_distance_m` (the rules of ComputeGeometryLabels, on a probe).
SkyInView ImageSkyInView(const SegmentGeometry& geometry, const Eigen::Vector3d& c_world,
                         std::span<const Eigen::Vector3f> rays_world, int width_px, double horizon_deg,
                         const GeometryLabelOptions& options);

}  // namespace skydome
