#pragma once
// Whether the sun reaches a camera's lens: the veil, glare and halo of lens flare come from the
// sun's light entering the lens, so a sun hidden by a building gives none of them. Shadow rays from
// the camera centre through points of the sun's disk, against the true world's Embree scene.
#include <Eigen/Core>

#include <cstdint>

#include "skydome/core/camera.hpp"
#include "skydome/core/pose.hpp"
#include "skydome/lidar/ray_scene.hpp"
#include "skydome/simulation/render_sky.hpp"
#include "skydome/simulation/sensor_model.hpp"

namespace skydome {

struct SunVisibility {
  bool centre_visible = false;  ///< the shadow ray to the disk's centre escapes (and the sun is up)
  /// Share of the disk's light (limb-darkened, as RenderSky::SunDiskRadiance gives it) whose rays
  /// escape, in [0, 1]: partial behind a roof edge or a tree crown. 0 for a sun below the horizon.
  double fraction = 0.0;
};

/// Casts `rays` (>= 1) shadow rays from `point_enu` through a sunflower pattern of points of equal
/// area on the sun's disk (RenderSky::SunDirection, SunAngularRadiusRad), plus one to its centre,
/// against the committed `scene`; a point's weight is the disk's radiance there (summed over R, G,
/// B). Deterministic. Throws InputError for a non-finite point or rays < 1.
SunVisibility SunVisibleFrom(const RayScene& scene, const Eigen::Vector3d& point_enu, const RenderSky& sky,
                             int rays = 64);

/// The sun as the sensor sees it for one image taken at `pose` (camera to world): its direction in
/// the camera frame, its pixel where it projects, and its irradiance on the lens, the sky's direct
/// irradiance times `visible_fraction` (SunVisibility::fraction; 0 for a sun below the horizon).
/// This is what `skydome synth` gives Expose: a hidden sun adds only the scene's part of the veil.
SensorContext LensSunContext(const RenderSky& sky, const Camera& camera, const Pose& pose, double visible_fraction,
                             std::uint64_t seed, std::uint64_t image_index);

}  // namespace skydome
