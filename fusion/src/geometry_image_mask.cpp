#include "skydome/fusion/geometry_image_mask.hpp"

#include <utility>

#include "skydome/core/camera.hpp"

namespace skydome {

FusedImageMask FuseWithGeometryLabels(const SkyMask& colour, const LinearImage* radiance, const CameraSpec& camera,
                                      GeometryLabels geometry, const FusionOptions& fusion) {
  FusedImageMask out;
  out.geometry = std::move(geometry);
  FusionOptions with_camera = fusion;
  with_camera.white_balance = camera.white_balance;
  out.mask = FuseSkyMask(colour, out.geometry, &out.changes, radiance, with_camera);
  out.warnings = out.geometry.warnings;
  return out;
}

FusedImageMask ComputeFusedImageMask(const SkyMask& colour, const LinearImage* radiance,
                                     const SegmentGeometry& geometry, const CameraSpec& camera,
                                     const ImageEntry& image, const GeometryLabelOptions& options,
                                     const FusionOptions& fusion, const CameraCentreRays& centre_rays) {
  const Camera cam = Camera::Create(camera.intrinsics, "cameras." + camera.name);
  return FuseWithGeometryLabels(colour, radiance, camera,
                                ComputeGeometryLabels(geometry, cam, centre_rays, image.pose, options, image.file),
                                fusion);
}

}  // namespace skydome
