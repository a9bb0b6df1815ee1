#pragma once
// Sky pixels of one image as sky samples for skydome/: direction (ENU), radiance, weight (the
// pixel's solid angle), source (the image), reliability (the sun not in front).
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "skydome/core/linear_image.hpp"
#include "skydome/sky/sky_sample.hpp"

namespace skydome {

/// The solid angle (sr) of each pixel, from its unit rays (row-major, W x H): the area of the
/// parallelogram spanned by the central differences of the neighbouring rays, (r(x+1) - r(x-1)) / 2
/// and (r(y+1) - r(y-1)) / 2, one-sided (second order where two rays follow) at the border or
/// beside a pixel without a ray; 0 where the pixel has no ray or no valid neighbour on an axis. For a pinhole camera this is
/// cos^3(theta) / (fx fy) to second order; for an equirectangular one cos(lat) dlat dlon.
std::vector<float> PixelSolidAnglesSr(std::span<const Eigen::Vector3f> rays, int width_px,
                                      int height_px, std::span<const std::uint8_t> valid = {});

/// How the samples of one image are taken.
struct ImageSampling {
  std::uint32_t source_id = 0;
  /// Every stride-th pixel in x and y (from pixel (0, 0)); its weight is the solid angle times
  /// stride^2. >= 1.
  int stride_px = 1;
  Eigen::Vector3d sun_dir_enu = Eigen::Vector3d::UnitZ();
  /// true: reliability per sample, by the angle of its own ray to the sun (> 90 deg: reliable),
  /// for a 360 camera; false: every sample gets `image_reliable`.
  bool per_direction_reliability = false;
  bool image_reliable = true;
  /// Only pixels whose label is this (non-zero); 0: every measured sky label (cloud, blue sky).
  std::uint8_t only_label = 0;
  /// Added to every sample's radiance (the veil correction's -offset); results below 0 are 0.
  Eigen::Vector3f shift = Eigen::Vector3f::Zero();
  /// Per pixel, a factor on the sample's weight (SkyEdgeWeights: less weight at the edge of the
  /// image's sky); a pixel whose factor is 0 gives no sample. Empty: 1 everywhere.
  std::span<const float> weight_scale;
};

/// The samples of the pixels whose label is measured sky (cloud or blue sky: IsMeasuredSky; sky
/// whose radiance is not the sky's, kSkyNotMeasured, is left out) and whose solid angle is > 0, in
/// pixel order. A value below 0 after the shift (a veil offset above the pixel, or noise of an HDR
/// source) is read as 0, as the mask does, and counted in `clamped_values` when it is given (one
/// per channel value). Throws InputError if the sizes disagree (weight_scale too, when given) or the stride is < 1.
std::vector<SkySample> ImageSkySamples(const LinearImage& radiance,
                                       std::span<const std::uint8_t> labels,
                                       std::span<const Eigen::Vector3f> rays_world,
                                       std::span<const float> solid_angle_sr,
                                       const ImageSampling& sampling, long long* clamped_values = nullptr);

}  // namespace skydome
