#pragma once
// Where the fused masks' rays can go, known before the geometry is loaded: from the cameras'
// centres, at or above the horizon (pixels below it are not cast). The lidar's ground and lower
// floors lie out of that reach, and their discs are never made (docs/performance.md, "Discs no
// ray can reach").
#include <map>
#include <optional>
#include <string>

#include "skydome/core/camera.hpp"
#include "skydome/core/segment_manifest.hpp"
#include "skydome/fusion/image_mask.hpp"
#include "skydome/lidar/point_discs.hpp"

namespace skydome {

/// The widest angle, radians, between a pixel's centre ray and a ray through a point within one
/// pixel of it, sampled over the image (a bound on how far a sub-pixel ray leaves its pixel's).
double MaxPixelAngleRad(const Camera& camera);

/// The reach of every ray the masks cast for the images of `manifest`, each camera processed at
/// `processed_cameras` (its name to the intrinsics the masks use): from each image's centre, at
/// or above `mask.colour.horizon_deg` less the widest sub-ray's offset (MaxPixelAngleRad, when
/// more than one ray per pixel) and the hole probes' tilt (when they are on). nullopt when the
/// pixels below the horizon are cast: then a ray may go anywhere.
std::optional<CastRays> MaskRaysReach(const SegmentManifest& manifest, const MaskSettings& mask,
                                      const std::map<std::string, CameraIntrinsics>& processed_cameras);

}  // namespace skydome
