#pragma once
// One image's fused mask: its geometry labels (geometry_labels.hpp) from the segment's shared
// scene and the camera at the image's given pose, fused with its colour mask
// (geometry_fusion.hpp). The one call the per-image stage of `skydome run --masks fused` makes.
#include <cstddef>
#include <string>
#include <vector>

#include "skydome/core/segment_manifest.hpp"
#include "skydome/fusion/geometry_fusion.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/fusion/geometry_scene.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome {

struct FusedImageMask {
  SkyMask mask;             ///< the fused labels
  GeometryLabels geometry;  ///< what the geometry said
  FusionCounts changes;
  std::vector<std::string> warnings;
};

/// Labels `image` (of `camera`) from `geometry` and fuses them with `colour`. The horizon of the
/// labels is `options.horizon_deg`; give the colour mask's. An empty geometry gives the colour
/// mask unchanged (all unknown). `centre_rays`: the camera's, when made beforehand.
/// Fuses `colour` with `geometry`, labels made before for this image of `camera` (the fusion
/// step of ComputeFusedImageMask alone).
FusedImageMask FuseWithGeometryLabels(const SkyMask& colour, const LinearImage* radiance, const CameraSpec& camera,
                                      GeometryLabels geometry, const FusionOptions& fusion = {});

FusedImageMask ComputeFusedImageMask(const SkyMask& colour, const LinearImage* radiance,
                                     const SegmentGeometry& geometry, const CameraSpec& camera,
                                     const ImageEntry& image, const GeometryLabelOptions& options = {},
                                     const FusionOptions& fusion = {}, const CameraCentreRays& centre_rays = {});

}  // namespace skydome
